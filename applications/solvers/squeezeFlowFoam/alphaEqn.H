// Melt volume fraction: MULES (bounded explicit) with interface
// compression, on the conservative relative flux of the pressure equation.
// Melt mass conservation, d(alpha1 rho1)/dt + div(alpha1 rho1 U) = 0, in
// the form
//     d(alpha1)/dt + div(alpha1 U) = -alpha1/rho1 Drho1/Dt
// (meltDilatation, pEqn.H).  The air's compression is carried by div(U)
// alone: a cell's air share shrinks with its pressure while the melt
// volume is conserved to the pressure solver's tolerance.
{
    const dimensionedScalar deltaN
    (
        "deltaN",
        inv(dimLength),
        1e-8/Foam::cbrt(average(mesh.V()).value())
    );

    // Interface normal flux
    const volVectorField gradAlpha(fvc::grad(alpha1));
    const surfaceVectorField gradAlphaf(fvc::interpolate(gradAlpha));
    const surfaceScalarField nHatf
    (
        (gradAlphaf/(mag(gradAlphaf) + deltaN)) & mesh.Sf()
    );

    // Compression flux
    surfaceScalarField phic(mag(phi/mesh.magSf()));
    phic = min(cAlpha*phic, max(phic));
    const surfaceScalarField phir(phic*nHatf);

    // The melt's compression (meltDilatation > 0) implicit, so that alpha1
    // stays positive; its expansion explicit.  What the pressure equation
    // left of div(U) + mixtureDilatation (its tolerance) moves with the
    // mixture, alpha1 times it, so that a full melt cell stays full.
    const volScalarField::Internal divU
    (
        mesh.moving()
      ? fvc::div(phi + mesh.phi())()
      : fvc::div(phi)()
    );

    volScalarField::Internal Sp
    (
        IOobject("Sp", runTime.timeName(), mesh),
        -pos0(meltDilatation())*meltDilatation()
       /max(alpha1(), dimensionedScalar("alphaMin", dimless, 1e-4))
    );

    volScalarField::Internal Su
    (
        IOobject("Su", runTime.timeName(), mesh),
        -neg(meltDilatation())*meltDilatation()
      + min(alpha1(), scalar(1))*(divU + mixtureDilatation())
    );

    alphaPhi1 =
        fvc::flux(phi, alpha1, "div(phi,alpha)")
      + fvc::flux
        (
            -fvc::flux(-phir, alpha2, "div(phirb,alpha)"),
            alpha1,
            "div(phirb,alpha)"
        );

    MULES::explicitSolve
    (
        geometricOneField(),
        alpha1,
        phi,
        alphaPhi1,
        Sp,
        Su,
        oneField(),
        zeroField()
    );

    mixture.correctAlpha2();

    rhoPhi = mixture.rhoPhi(alphaPhi1, phi);

    mixture.correctRho();

    Info<< "Phase-1 volume fraction = "
        << alpha1.weightedAverage(mesh.Vsc()).value()
        << "  Min(alpha.melt) = " << gMin(alpha1.primitiveField())
        << "  Max(alpha.melt) = " << gMax(alpha1.primitiveField())
        << endl;
}
