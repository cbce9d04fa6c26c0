// Courant number of the flow relative to the mesh, and interface Courant
// number (cells with 0.01 < alpha.melt < 0.99)
scalar CoNum = 0;
scalar alphaCoNum = 0;
{
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi))().primitiveField()
    );

    const scalarField Co
    (
        0.5*sumPhi/mesh.V().field()*runTime.deltaTValue()
    );

    CoNum = gMax(Co);

    const scalarField interface
    (
        pos0(alpha1.primitiveField() - 0.01)
       *pos0(0.99 - alpha1.primitiveField())
    );

    alphaCoNum = gMax(interface*Co);

    Info<< "Courant Number max: " << CoNum
        << "  Interface Courant Number max: " << alphaCoNum << endl;
}
