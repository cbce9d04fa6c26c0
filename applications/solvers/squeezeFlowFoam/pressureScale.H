// The pressure scale of the outer iterations' convergence measure: the
// viscous stress of the squeeze, mu V/h with the mean melt viscosity, the
// press velocity and the gap.  The pressure range alone is tiny where the
// pressure is nearly uniform (full slip, a power law of small n) and the
// measure max|dp|/range never falls below the tolerance there
scalar pScale = 0;
{
    const scalarField& V = mesh.V().field();
    const scalarField& a1 = alpha1.primitiveField();
    const scalar meltVolume = gSum(a1*V);
    const scalar muMelt =
        gSum(a1*mixture.mu().primitiveField()*V)/max(meltVolume, VSMALL);
    pScale = muMelt*mag(thePress.velocity())/max(thePress.gap(), VSMALL);
}
