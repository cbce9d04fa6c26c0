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
    Foam::functionObjects::formFlowMonitor

Group
    grpFormFlowFunctionObjects

Description
    Base of the formFlowFoam monitors: one line per write of the
    functionObject to postProcessing/<name>/<startTime>/<name>.dat, the
    time and a fixed list of scalar columns, under one commented header
    line naming the columns (optionally preceded by a line describing
    them).

    The values are computed by execute() (every executeControl) and written
    by write() (every writeControl); cumulative quantities are integrated in
    execute() over the time since its last execution and kept in the
    functionObject's state (uniform/functionObjects/functionObjectProperties)
    for a restart.

    Entries common to every monitor (with the stock executeControl,
    writeControl, executeInterval, writeInterval):
    \table
        Property       | Description                        | Default
        writePrecision | digits of the values               | 12
        writeToFile    | write the .dat file                | yes
        log            | the values in the log at each write | no
    \endtable

SourceFiles
    formFlowMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowMonitor_H
#define formFlowMonitor_H

#include "fvMeshFunctionObject.H"
#include "fvMesh.H"
#include "writeFile.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class formFlowMonitor Declaration
\*---------------------------------------------------------------------------*/

class formFlowMonitor
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private Data

        //- The functionObject's dictionary, for the location of errors
        const dictionary dict_;

        //- Names of the columns after time
        const wordList columns_;

        //- Values of the last execution, one per column
        scalarList values_;

        //- Time of the last execution [s]
        scalar lastTime_;


protected:

    // Protected Member Functions

        //- The object of the registry that the monitor needs; stops with a
        //  FatalIOError naming the monitor, the object and who provides it
        //  (an IOerror: the functionObjectList downgrades a FatalError of
        //  a constructor to a warning and runs on without the monitor)
        template<class Type>
        const Type& lookupRequired
        (
            const word& objectName,
            const string& provider
        ) const;

        //- A cumulative sum at the start time: from the state of the
        //  functionObject, else from the uniform/squeezeFlowState of a case
        //  written by an older squeezeFlowFoam (which kept the sums), else 0
        scalar restartSum(const word& key) const;

        //- Compute the columns at the current time; dt is the time since
        //  the last execution (for cumulative sums), 0 at the first
        virtual void sample(scalarList& values, const scalar dt) = 0;

        //- Compute the values now, as execute() does
        void update();

        //- Write the line of the current values (master only)
        void writeLine();


public:

    //- Runtime type information
    TypeName("formFlowMonitor");


    // Constructors

        //- Construct from the name, the time, the dictionary, the column
        //  names after time and an optional line describing them
        formFlowMonitor
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict,
            const wordList& columns,
            const string& description = string::null
        );

        //- No copy construct
        formFlowMonitor(const formFlowMonitor&) = delete;

        //- No copy assignment
        void operator=(const formFlowMonitor&) = delete;


    //- Destructor
    virtual ~formFlowMonitor() = default;


    // Member Functions

        //- Read the entries
        virtual bool read(const dictionary& dict);

        //- Compute the values (and advance the cumulative sums)
        virtual bool execute();

        //- Write the line of the last values
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "formFlowMonitorTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
