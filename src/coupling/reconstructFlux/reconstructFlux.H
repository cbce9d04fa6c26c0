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

Function
    Foam::formFlow::reconstruct

Description
    Cell vectors from face fluxes, the operation of fvc::reconstruct:
    inv(sum_f n_f S_f) & sum_f n_f phi_f, with the two sums held in named
    fields.

    fvc::reconstruct of the OpenFOAM v1912 binaries writes the inner
    product into the storage of its temporary second operand (tmp reuse),
    and the compiled loop stores the x component before it reads the
    others: on a non-orthogonal cell (off-diagonal inverse) the y and z
    components come out wrong, by up to a thousand times the velocity
    (measured: a flat channel with one skewed block line of 0.7 deg;
    the outer iterations of squeezeFlowFoam then diverge).  Orthogonal
    meshes are not affected (diagonal inverse).

SourceFiles
    reconstructFlux.H

\*---------------------------------------------------------------------------*/

#ifndef formFlowReconstructFlux_H
#define formFlowReconstructFlux_H

#include "fvCFD.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

inline tmp<volVectorField> reconstruct(const surfaceScalarField& ssf)
{
    const fvMesh& mesh = ssf.mesh();

    const surfaceVectorField SfHat(mesh.Sf()/mesh.magSf());
    const volTensorField invT(inv(fvc::surfaceSum(SfHat*mesh.Sf())));
    const volVectorField sumPhi(fvc::surfaceSum(SfHat*ssf));

    // Both operands named: the product gets storage of its own
    tmp<volVectorField> tresult
    (
        new volVectorField
        (
            IOobject
            (
                "reconstruct(" + ssf.name() + ')',
                ssf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            invT & sumPhi,
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    tresult.ref().correctBoundaryConditions();

    return tresult;
}


inline tmp<volVectorField> reconstruct(const tmp<surfaceScalarField>& tssf)
{
    tmp<volVectorField> tresult(reconstruct(tssf()));
    tssf.clear();
    return tresult;
}

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
