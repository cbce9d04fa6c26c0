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

Namespace
    Foam::formFlow

Description
    Apply a point-wise material law to whole geometric fields (volume or
    area), internal and boundary values alike.  The material libraries are
    written point-wise (scalar in, scalar out) so that the same law serves
    the finite-volume flow solver, the finite-area sheet solver and the
    materialCurves utility; these helpers lift them to fields.

\*---------------------------------------------------------------------------*/

#ifndef formFlowFieldFunctions_H
#define formFlowFieldFunctions_H

#include "tmp.H"
#include "dimensionedType.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

//- A new field named name with dimensions dims, shaped like a
template<class GeoField>
tmp<GeoField> newFieldLike
(
    const word& name,
    const dimensionSet& dims,
    const GeoField& a
)
{
    return tmp<GeoField>
    (
        new GeoField
        (
            IOobject
            (
                name,
                a.instance(),
                a.db(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            a.mesh(),
            dimensioned<typename GeoField::value_type>(dims, Zero),
            a.boundaryField().types()
        )
    );
}


//- result = op(a, b), point by point, internal and boundary values
template<class GeoField, class Op>
tmp<GeoField> pointwise
(
    const word& name,
    const dimensionSet& dims,
    const GeoField& a,
    const GeoField& b,
    const Op& op
)
{
    tmp<GeoField> tresult(newFieldLike(name, dims, a));
    GeoField& result = tresult.ref();

    forAll(result.primitiveField(), i)
    {
        result.primitiveFieldRef()[i] =
            op(a.primitiveField()[i], b.primitiveField()[i]);
    }

    auto& bResult = result.boundaryFieldRef();
    forAll(bResult, patchi)
    {
        forAll(bResult[patchi], facei)
        {
            bResult[patchi][facei] =
                op
                (
                    a.boundaryField()[patchi][facei],
                    b.boundaryField()[patchi][facei]
                );
        }
    }

    return tresult;
}


//- result = op(a, b, c), point by point, internal and boundary values
template<class GeoField, class Op>
tmp<GeoField> pointwise
(
    const word& name,
    const dimensionSet& dims,
    const GeoField& a,
    const GeoField& b,
    const GeoField& c,
    const Op& op
)
{
    tmp<GeoField> tresult(newFieldLike(name, dims, a));
    GeoField& result = tresult.ref();

    forAll(result.primitiveField(), i)
    {
        result.primitiveFieldRef()[i] =
            op
            (
                a.primitiveField()[i],
                b.primitiveField()[i],
                c.primitiveField()[i]
            );
    }

    auto& bResult = result.boundaryFieldRef();
    forAll(bResult, patchi)
    {
        forAll(bResult[patchi], facei)
        {
            bResult[patchi][facei] =
                op
                (
                    a.boundaryField()[patchi][facei],
                    b.boundaryField()[patchi][facei],
                    c.boundaryField()[patchi][facei]
                );
        }
    }

    return tresult;
}


} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
