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

#include "none.H"
#include "nullObject.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fibreOrientationModels
{
    defineTypeNameAndDebug(none, 0);

    addToRunTimeSelectionTable
    (
        fibreOrientationModel,
        none,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fibreOrientationModels::none::none(const dictionary& dict)
:
    fibreOrientationModel(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fibreOrientationModels::none::active() const
{
    return false;
}


Foam::symmTensor Foam::fibreOrientationModels::none::DADt
(
    const symmTensor&,
    const tensor&
) const
{
    return Zero;
}


const Foam::orientationClosure&
Foam::fibreOrientationModels::none::closure() const
{
    FatalErrorInFunction
        << "Fibre orientation model " << typeName
        << " has no orientation closure" << nl
        << exit(FatalError);

    return NullObjectRef<orientationClosure>();
}


Foam::scalar Foam::fibreOrientationModels::none::lambda() const
{
    return 0;
}


Foam::scalar Foam::fibreOrientationModels::none::CI() const
{
    return 0;
}


// ************************************************************************* //
