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

\*---------------------------------------------------------------------------*/

#include "formFlowMonitor.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(formFlowMonitor, 0);
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::formFlowMonitor::restartSum
(
    const word& key
) const
{
    scalar value = 0;
    if (getProperty(key, value))
    {
        return value;
    }

    IOobject legacyIO
    (
        "squeezeFlowState",
        time_.timeName(),
        "uniform",
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (legacyIO.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary legacy(legacyIO);
        if (legacy.readIfPresent(key, value))
        {
            Info<< type() << " " << name() << ": " << key << " from "
                << legacy.objectPath() << endl;
        }
    }

    return value;
}


void Foam::functionObjects::formFlowMonitor::update()
{
    const scalar t = time_.value();
    sample(values_, t - lastTime_);
    lastTime_ = t;
}


void Foam::functionObjects::formFlowMonitor::writeLine()
{
    if (!writeToFile())
    {
        return;
    }

    OFstream& os = file();
    os  << time_.value();
    for (const scalar v : values_)
    {
        os  << tab << v;
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::formFlowMonitor::formFlowMonitor
(
    const word& name,
    const Time& runTime,
    const dictionary& dict,
    const wordList& columns,
    const string& description
)
:
    fvMeshFunctionObject(name, runTime, dict),
    // postProcessing/<name>/<startTime>/<name>.dat, as the solvers wrote
    writeFile(mesh_, name, name, true),
    dict_(dict),
    columns_(columns),
    values_(columns.size(), Zero),
    lastTime_(runTime.value())
{
    read(dict);

    if (writeToFile())
    {
        filePtr_ = createFile(fileName_);

        // The plain number format of the solvers' files, not the stock
        // scientific columns padded to a fixed width
        OFstream& os = file();
        os.stdStream().unsetf(std::ios_base::floatfield);
        os.stdStream().width(0);
        if (!description.empty())
        {
            os  << "# " << description.c_str() << nl;
        }
        os  << "# time";
        for (const word& c : columns_)
        {
            os  << ' ' << c;
        }
        os  << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::formFlowMonitor::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    // The values in the log only on request: the solvers' logs stay at one
    // line per step
    log = dict.getOrDefault<bool>("log", false);

    // More digits than the stock default (6): sums and balances are
    // compared to round-off in the tests
    writePrecision_ = dict.getOrDefault<label>("writePrecision", 12);
    if (filePtr_.valid())
    {
        filePtr_().precision(writePrecision_);
    }

    return true;
}


bool Foam::functionObjects::formFlowMonitor::execute()
{
    update();
    return true;
}


bool Foam::functionObjects::formFlowMonitor::write()
{
    writeLine();

    if (log)
    {
        Info<< name() << ":";
        forAll(columns_, i)
        {
            Info<< "  " << columns_[i] << " = " << values_[i];
        }
        Info<< endl;
    }

    return true;
}


// ************************************************************************* //
