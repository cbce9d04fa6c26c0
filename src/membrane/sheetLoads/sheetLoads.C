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

#include "sheetLoads.H"
#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The restart entries of the loads: the current pressure p (a scalar:
//  unchanged by a refinement)
class sheetLoadsState
:
    public sheetState
{
public:

    TypeName("sheetLoads");

    explicit sheetLoadsState(const dictionary& properties)
    :
        sheetState(properties)
    {}

    virtual wordList keys() const
    {
        return wordList({"p"});
    }

    virtual void map(dictionary& state, const sheetStateMap& m) const
    {}
};

defineTypeNameAndDebug(sheetLoadsState, 0);
addToRunTimeSelectionTable(sheetState, sheetLoadsState, dictionary);

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetLoads::sheetLoads(const dictionary& dict)
:
    g_(dict.lookupOrDefault<vector>("gravity", Zero)),
    pressure_(),
    volume_(),
    clampedStretch_(),
    clampedCentre_(Zero),
    p_(0)
{
    if (dict.found("volume"))
    {
        if (dict.found("pressure"))
        {
            FatalIOErrorInFunction(dict)
                << "Entries pressure and volume are exclusive: give the "
                << "pressure vs time (pressure control) or the enclosed "
                << "volume vs time (volume control)"
                << exit(FatalIOError);
        }
        volume_ = Function1<scalar>::New("volume", dict);
        Info<< "Volume control: the pressure follows the enclosed volume"
            << endl;
    }
    else if (dict.found("pressure"))
    {
        pressure_ = Function1<scalar>::New("pressure", dict);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetLoads::setClamp
(
    const dictionary& dict,
    const pointField& X0,
    const boolList& clamped,
    const bool hasClamp
)
{
    if (!hasClamp && dict.found("clampedStretch"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry clampedStretch of " << dict.name() << " stretches the"
            << " clamped edge, but no node is clamped (entries "
            << "clampedPatches, clampedPointZones)" << exit(FatalIOError);
    }
    if (!hasClamp && volume_.valid())
    {
        FatalIOErrorInFunction(dict)
            << "Entry volume of " << dict.name() << " (volume control) "
            << "needs the enclosed volume, which is swept from the clamped"
            << " edge, but no node is clamped (entries clampedPatches, "
            << "clampedPointZones): use pressure control"
            << exit(FatalIOError);
    }

    if (dict.found("clampedStretch"))
    {
        clampedStretch_ = Function1<scalar>::New("clampedStretch", dict);
        label n = 0;
        forAll(X0, i)
        {
            if (clamped[i])
            {
                clampedCentre_ += X0[i];
                ++n;
            }
        }
        clampedCentre_ /= n;
        Info<< "Clamped edge stretched about " << clampedCentre_ << endl;
    }
}


void Foam::sheetLoads::update(const scalar t)
{
    if (!volume_.valid())
    {
        p_ = pressure_.valid() ? pressure_->value(t) : 0;
    }
}


void Foam::sheetLoads::externalForces
(
    const vectorField& nodeArea,
    const scalarField& mPhys,
    vectorField& fExt
) const
{
    fExt = p_*nodeArea;
    if (mag(g_) > 0)
    {
        // The weight: the physical mass (mass scaling adds inertia only)
        fExt += mPhys*g_;
    }
}


void Foam::sheetLoads::correctPressure
(
    const scalar t,
    const scalar dt,
    const scalar dtn,
    const scalar c,
    const scalar V,
    const boolList& clamped,
    const boolList& counted,
    const vectorField& v,
    const scalarField& m,
    const vectorField& fInt,
    const vectorField& nodeArea,
    vectorField& fExt
)
{
    if (!volume_.valid())
    {
        return;
    }

    // The pressure of this step that brings the enclosed volume to its
    // target at the end of the step, to first order (dV = sum_i A_i . dx_i
    // with A_i the nodal area vectors)
    // (the sums over the nodes of all processors, each node once)
    const scalar Vtarget = volume_->value(t + dt);
    scalar num = Pstream::master() ? Vtarget - V : 0;
    scalar den = 0;
    forAll(v, i)
    {
        if (clamped[i] || !counted[i])
        {
            continue;
        }
        const vector fNoP = fExt[i] - p_*nodeArea[i];
        const vector vFree =
        (
            (1 - 0.5*c*dtn)*v[i] + (dtn/m[i])*(fNoP - fInt[i])
        )/(1 + 0.5*c*dtn);
        num -= dt*(nodeArea[i] & vFree);
        den += dt*dtn*magSqr(nodeArea[i])/(m[i]*(1 + 0.5*c*dtn));
    }
    reduce(num, sumOp<scalar>());
    reduce(den, sumOp<scalar>());
    const scalar pNew = num/max(den, VSMALL);
    fExt += (pNew - p_)*nodeArea;
    p_ = pNew;
}


Foam::scalar Foam::sheetLoads::targetVolume(const scalar t) const
{
    if (!volume_.valid())
    {
        FatalErrorInFunction
            << "No volume control (entry volume): no target volume"
            << abort(FatalError);
    }
    return volume_->value(t);
}


void Foam::sheetLoads::setPressure(const scalar p)
{
    if (!volume_.valid())
    {
        FatalErrorInFunction
            << "The pressure is set by the table of entry pressure under "
            << "pressure control" << abort(FatalError);
    }
    p_ = p;
}


void Foam::sheetLoads::writeState(Ostream& os) const
{
    os.writeEntry("p", p_);
}


void Foam::sheetLoads::readState(const dictionary& state)
{
    p_ = sheetState::get<scalar>(state, "p");
}


// ************************************************************************* //
