// Material state of the outer iteration: densities, velocity gradient,
// shear rate and the mixture viscosity
mixture.correctThermo();
gradU = fvc::grad(U);
mixture.correctViscosity(gradU);

surfaceScalarField muf("muf", fvc::interpolate(mixture.mu()));
