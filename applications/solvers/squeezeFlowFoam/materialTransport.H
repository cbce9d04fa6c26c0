/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    Transport of the quantities a material point carries (the Nakamura
    integral theta, the fibre orientation A): implicit upwind with the
    mesh's space-conservation term, so that each new value is a convex
    combination of old neighbour values at any Courant number and the
    bounds (theta >= 0, A realisable) survive the transport.

\*---------------------------------------------------------------------------*/

namespace Foam
{

//- Dilatation rate of the moving mesh over the step, (V - V0)/(V dt)
//  [1/s]; zero on a static mesh
tmp<volScalarField::Internal> meshDilatationRate(const fvMesh& mesh)
{
    tmp<volScalarField::Internal> tdilatation
    (
        new volScalarField::Internal
        (
            IOobject("meshDilatationRate", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(inv(dimTime), Zero)
        )
    );

    if (mesh.moving())
    {
        tdilatation.ref().field() =
            (1.0 - mesh.V0().field()/mesh.V().field())
           /mesh.time().deltaTValue();
    }

    return tdilatation;
}


//- Carry field with the volumetric flux phi (implicit upwind)
template<class Type>
void carryWithMaterial
(
    GeometricField<Type, fvPatchField, volMesh>& field,
    const surfaceScalarField& phi,
    const volScalarField::Internal& dilatation
)
{
    const fvMesh& mesh = field.mesh();

    fv::gaussConvectionScheme<Type> upwindConvection
    (
        mesh,
        phi,
        tmp<surfaceInterpolationScheme<Type>>(new upwind<Type>(mesh, phi))
    );

    fvMatrix<Type> eqn
    (
        fvm::ddt(field)
      + upwindConvection.fvmDiv(phi, field)
      - fvm::Sp(fvc::div(phi)() + dilatation, field)
    );

    eqn.solve();
}

} // End namespace Foam

// ************************************************************************* //
