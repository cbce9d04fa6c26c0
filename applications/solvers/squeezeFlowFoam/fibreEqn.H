// Fibre orientation: A travels with the material (implicit upwind, a
// convex combination of realisable tensors is realisable), then each melt
// cell advances by the card's DA/Dt (Jeffery/Folgar-Tucker with its
// closure) over its melt share of the step and is re-realised
if (fibreOrientation)
{
    volSymmTensorField& A = APtr();

    volScalarField::Internal dVdtByV
    (
        IOobject("dVdtByV", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(inv(dimTime), Zero)
    );
    if (mesh.moving())
    {
        dVdtByV.field() =
            (1.0 - mesh.V0().field()/mesh.V().field())
           /runTime.deltaTValue();
    }

    fv::gaussConvectionScheme<symmTensor> upwindConvection
    (
        mesh,
        phi,
        tmp<surfaceInterpolationScheme<symmTensor>>
        (
            new upwind<symmTensor>(mesh, phi)
        )
    );

    fvSymmTensorMatrix AEqn
    (
        fvm::ddt(A)
      + upwindConvection.fvmDiv(phi, A)
      - fvm::Sp(fvc::div(phi)() + dVdtByV, A)
    );

    AEqn.solve();

    // L_ij = du_i/dx_j is the transpose of OpenFOAM's grad(U)
    const volTensorField gradUNew(fvc::grad(U));
    const scalar deltaT = runTime.deltaTValue();

    forAll(A, celli)
    {
        const scalar a1 = min(max(alpha1[celli], scalar(0)), scalar(1));
        A[celli] =
            fibrePtr->advance(A[celli], gradUNew[celli].T(), a1*deltaT);
    }

    A.correctBoundaryConditions();
}
