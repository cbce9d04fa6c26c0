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
    Foam::formFlow::caseLock

Description
    A lock file <case>/.formFlowFoam.lock ("pid host application") that
    refuses a second formFlowFoam run writing into the same case:

        case <case> is in use by squeezeFlowFoam (pid 1234 on host h) ...

    A lock whose process is not alive (same host) is stale: it is taken
    over with a warning.  The lock is removed when the object goes out of
    scope (normal exit), at exit() (a FatalError exit) and on SIGINT and
    SIGTERM.  In a parallel run only the master takes it.

SourceFiles
    caseLock.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowCaseLock_H
#define formFlowCaseLock_H

#include "argList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                           Class caseLock Declaration
\*---------------------------------------------------------------------------*/

class caseLock
{
    // Private data

        //- The lock file, empty if not held
        fileName file_;


public:

    //- The lock file's name in a case
    static const char* const lockName;


    // Constructors

        //- Take the lock of the case of args (master only)
        explicit caseLock(const argList& args);

        //- Take the lock of a case directory for the application app
        caseLock(const fileName& casePath, const word& app);

        //- No copy
        caseLock(const caseLock&) = delete;
        void operator=(const caseLock&) = delete;


    //- Destructor: release the lock
    ~caseLock();


    // Member Functions

        //- Take the lock of casePath, stop if another live run holds it
        void take(const fileName& casePath, const word& app);

        //- Release the lock
        void release();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
