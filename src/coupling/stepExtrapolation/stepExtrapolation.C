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

#include "stepExtrapolation.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type, template<class> class PatchField, class GeoMesh>
Foam::List<Foam::Field<Type>> Foam::formFlow::stepExtrapolation::values
(
    const GeometricField<Type, PatchField, GeoMesh>& x
)
{
    List<Field<Type>> v(x.boundaryField().size() + 1);
    v[0] = x.primitiveField();
    forAll(x.boundaryField(), patchi)
    {
        v[patchi + 1] = x.boundaryField()[patchi];
    }
    return v;
}


template<class Type, template<class> class PatchField, class GeoMesh>
void Foam::formFlow::stepExtrapolation::extrapolateField
(
    GeometricField<Type, PatchField, GeoMesh>& x,
    const List<Field<Type>>& x0,
    const scalar f
)
{
    x.primitiveFieldRef() += f*(x.primitiveField() - x0[0]);

    auto& bf = x.boundaryFieldRef();
    forAll(bf, patchi)
    {
        const Field<Type> xb(bf[patchi]);
        bf[patchi] == xb + f*(xb - x0[patchi + 1]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formFlow::stepExtrapolation::stepExtrapolation
(
    const dictionary& pimpleDict
)
:
    extrapolate_(false),
    deltaT0_(0),
    extrapolated_(false),
    nSteps_(0)
{
    const word guess
    (
        pimpleDict.getOrDefault<word>("initialGuess", "previous")
    );
    if (guess != "previous" && guess != "extrapolated")
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Unknown initialGuess " << guess << " in "
            << pimpleDict.name() << "; valid: previous, extrapolated"
            << exit(FatalIOError);
    }
    extrapolate_ = guess == "extrapolated";

    Info<< "Initial guess of a step's outer iterations: " << guess
        << (extrapolate_ ? " (U, p, phi linear in time from the last two"
            " steps)" : " (the last step's solution)")
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formFlow::stepExtrapolation::start
(
    volVectorField& U,
    volScalarField& p,
    surfaceScalarField& phi
)
{
    if (!extrapolate_)
    {
        return;
    }

    const scalar deltaT = U.time().deltaTValue();

    // The last step's solution, kept for the next step
    List<vectorField> U1(values(U));
    List<scalarField> p1(values(p));
    List<scalarField> phi1(values(phi));

    // From the third step: the two solutions of the last two steps
    ++nSteps_;
    extrapolated_ = nSteps_ >= 3 && deltaT0_ > 0;
    if (extrapolated_)
    {
        const scalar f = deltaT/deltaT0_;
        extrapolateField(U, U0_, f);
        extrapolateField(p, p0_, f);
        extrapolateField(phi, phi0_, f);
        U.correctBoundaryConditions();
        p.correctBoundaryConditions();
    }

    U0_.transfer(U1);
    p0_.transfer(p1);
    phi0_.transfer(phi1);
    deltaT0_ = deltaT;
}


// ************************************************************************* //
