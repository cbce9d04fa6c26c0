/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of formFlowFoam.

    formFlowFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See <http://www.gnu.org/licenses/>.

Class
    Foam::formFlow::keptNames

Description
    Names that keep what is there: nothing a user or an earlier run wrote
    is overwritten or deleted.

    freeName(path) is path if nothing of that name exists, else the first
    free path.1, path.2, ... (the incomplete times <time>.incomplete,
    <time>.incomplete.1, ...).

    writeLastGood(runTime) writes the objects of runTime (writeNow) at its
    time, except at the start time (a stop in the first step): the start
    time is the user's input, so the state goes to <startTime>.failedStart
    (or the next free name), not a time directory (the name is not a
    number).  It returns the directory written.

SourceFiles
    keptNames.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowKeptNames_H
#define formFlowKeptNames_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                          Class keptNames Declaration
\*---------------------------------------------------------------------------*/

class keptNames
{
public:

    // Static Functions

        //- path, or path.1, path.2, ...: the first that does not exist
        static fileName freeName(const fileName& path);

        //- Move dir aside to the first free dir + suffix (numbered);
        //  returns the new name
        static fileName moveAside(const fileName& dir, const word& suffix);

        //- Write the last good state (writeNow), at the start time into
        //  <startTime>.failedStart instead; returns the directory
        static fileName writeLastGood(Time& runTime);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
