// Material state of the outer iteration: densities, velocity gradient,
// shear rate and the mixture viscosity
mixture.correctThermo();
gradU = fvc::grad(U);
mixture.correctViscosity(gradU);

// The viscous face coefficients (faceShearRate: the law at each face's own
// shear rate, else the interpolated cell viscosities)
surfaceScalarField muf
(
    "muf",
    faceShearRate
  ? mixture.faceViscosity(U, gradU)
  : fvc::interpolate(mixture.mu())
);
