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
    Foam::formFlow::numberScan

Description
    Pre-scan of the text files of a case for numbers beyond the range of a
    double (1e999): OpenFOAM v1912's tokeniser turns the FE_OVERFLOW of
    such a number into a sigFpe crash.  The numbers are parsed with the
    floating-point traps held; the first such number stops the run with

        File "<file>", line N: '1e999' is beyond the range of a double

    checkCase scans, before createTime, the files in system/ and constant/
    (the files #include'd by them too, e.g. the material cards; not
    constant/polyMesh nor constant/triSurface), then the start time's
    field files (startFrom of system/controlDict: startTime, firstTime or
    latestTime; not the time's polyMesh).  Binary files (a NUL byte or
    'format binary' in the first 4 kB) are skipped.

SourceFiles
    numberScan.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowNumberScan_H
#define formFlowNumberScan_H

#include "argList.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                          Class numberScan Declaration
\*---------------------------------------------------------------------------*/

class numberScan
{
    // Private data

        //- Files scanned so far (an #include is scanned once)
        wordHashSet scanned_;


    // Private Member Functions

        //- Scan a directory's regular files (not the named subdirectories)
        void scanDir(const fileName& dir, const bool recursive);


public:

    // Constructors

        //- Construct empty
        numberScan() = default;


    // Member Functions

        //- Scan one text file and the files it #include's; stops at the
        //  first number beyond the range of a double
        void scanFile(const fileName& file);

        //- Scan system/, constant/ and the start time of the case of args
        void scanCase(const argList& args);


    // Static Functions

        //- Scan one file (and its #include's)
        static void checkFile(const fileName& file);

        //- Scan the case of args
        static void checkCase(const argList& args);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
