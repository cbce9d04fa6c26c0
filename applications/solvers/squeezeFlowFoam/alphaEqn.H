// Melt volume fraction: MULES (bounded explicit) with interface
// compression, on the conservative relative flux of the pressure equation.
//     d(alpha1)/dt + div(alpha1 U) = alpha1 div(U) + dgdt
// dgdt = alpha1 alpha2 (1/rho2 Drho2/Dt - 1/rho1 Drho1/Dt) split into an
// implicit and an explicit part that keep alpha1 in [0, 1]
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

    volScalarField::Internal Sp
    (
        IOobject("Sp", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dgdt.dimensions(), Zero)
    );

    volScalarField::Internal Su
    (
        IOobject("Su", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dgdt.dimensions(), Zero)
    );

    forAll(dgdt, celli)
    {
        if (dgdt[celli] > 0)
        {
            Sp[celli] -= dgdt[celli]/max(1 - alpha1[celli], 1e-4);
            Su[celli] += dgdt[celli]/max(1 - alpha1[celli], 1e-4);
        }
        else if (dgdt[celli] < 0)
        {
            Sp[celli] += dgdt[celli]/max(alpha1[celli], 1e-4);
        }
    }

    // Dilatation of the absolute velocity
    const volScalarField::Internal divU
    (
        mesh.moving()
      ? fvc::div(phi + mesh.phi())()
      : fvc::div(phi)()
    );

    Su += divU*min(alpha1(), scalar(1));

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

    alpha2 = 1.0 - alpha1;

    rhoPhi = alphaPhi1*(fvc::interpolate(rho1) - fvc::interpolate(rho2))
      + phi*fvc::interpolate(rho2);

    rho = alpha1*rho1 + alpha2*rho2;

    Info<< "Phase-1 volume fraction = "
        << alpha1.weightedAverage(mesh.Vsc()).value()
        << "  Min(alpha.melt) = " << gMin(alpha1.primitiveField())
        << "  Max(alpha.melt) = " << gMax(alpha1.primitiveField())
        << endl;
}
