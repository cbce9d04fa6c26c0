// Fibre orientation: A travels with the material (implicit upwind, a
// convex combination of realisable tensors is realisable), then each melt
// cell advances by the card's DA/Dt (Jeffery/Folgar-Tucker with its
// closure) over its melt share of the step and is re-realised
if (fibreOrientation)
{
    volSymmTensorField& A = APtr();

    carryWithMaterial(A, phi, dilatation);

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
