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

#include "sheetIntegration.H"
#include "Tuple2.H"
#include "ITstream.H"
#include "sheetState.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetIntegration::sheetIntegration(const dictionary& dict)
:
    times_(),
    schemes_(),
    current_(-1)
{
    List<Tuple2<scalar, word>> rows;

    const entry* ePtr = dict.findEntry("integration", keyType::LITERAL);
    if (!ePtr)
    {
        rows.append(Tuple2<scalar, word>(-GREAT, "explicit"));
        Info<< "    integration explicit (default)" << endl;
    }
    else if (ePtr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry integration of " << dict.name() << ": a scheme "
            << "(explicit, implicit, quasiStatic) or a list of (time "
            << "scheme) expected, not a dictionary" << exit(FatalIOError);
    }
    else
    {
        ITstream& is = ePtr->stream();
        const token& first = is[0];
        if (first.isWord())
        {
            rows.append
            (
                Tuple2<scalar, word>(-GREAT, dict.get<word>("integration"))
            );
        }
        else
        {
            rows = dict.get<List<Tuple2<scalar, word>>>("integration");
            if (rows.empty())
            {
                FatalIOErrorInFunction(dict)
                    << "Entry integration of " << dict.name()
                    << ": the list of (time scheme) is empty"
                    << exit(FatalIOError);
            }
            for (label i = 1; i < rows.size(); ++i)
            {
                if (!(rows[i].first() > rows[i - 1].first()))
                {
                    FatalIOErrorInFunction(dict)
                        << "Entry integration of " << dict.name()
                        << ": the start times must increase, row " << i
                        << " " << rows[i] << exit(FatalIOError);
                }
            }
        }
        Info<< "    integration " << rows << endl;
    }

    times_.setSize(rows.size());
    schemes_.setSize(rows.size());
    forAll(rows, i)
    {
        times_[i] = rows[i].first();
        schemes_.set(i, sheetIntegrator::New(dict, rows[i].second()));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::sheetIntegrator& Foam::sheetIntegration::at(const scalar t)
{
    // Half a part in 1e9 of the time: a switch at a write time is taken
    // there, not one step later
    label k = 0;
    for (label i = 1; i < times_.size(); ++i)
    {
        if (t >= times_[i] - 1e-9*max(mag(times_[i]), 1))
        {
            k = i;
        }
    }

    if (k != current_)
    {
        if (current_ >= 0)
        {
            Info<< "Time = " << t << ": sheet integration switches to "
                << schemes_[k].type() << endl;
        }
        current_ = k;
    }

    return schemes_[k];
}


// * * * * * * * * * * * * * * * * * Restart * * * * * * * * * * * * * * * * //

void Foam::sheetIntegration::writeState(Ostream& os) const
{
    scalarList dts(schemes_.size());
    forAll(schemes_, i)
    {
        dts[i] = schemes_[i].restartDeltaT();
    }
    os.writeEntry("integrationDeltaT", dts);
}


void Foam::sheetIntegration::readState(const dictionary& state)
{
    if (!state.found("integrationDeltaT", keyType::LITERAL))
    {
        Info<< "    integration: no integrationDeltaT in the restart state "
            << "(an older state): the schemes start at their first deltaT"
            << endl;
        return;
    }

    const scalarList dts
    (
        sheetState::get<scalarList>(state, "integrationDeltaT")
    );
    if (dts.size() != schemes_.size())
    {
        // A schedule edited for the restart: its steps are not the saved
        WarningInFunction
            << "Entry integrationDeltaT of " << state.name() << " holds "
            << dts.size() << " steps for a schedule of " << schemes_.size()
            << " schemes: the schemes start at their first deltaT" << endl;
        return;
    }
    forAll(schemes_, i)
    {
        if (dts[i] > 0)
        {
            schemes_[i].setRestartDeltaT(dts[i]);
        }
    }
}


// ************************************************************************* //
