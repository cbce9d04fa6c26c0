// Momentum, implicit in the viscosity: the viscous operator is a Laplacian
// in U (fvm), only the transpose part of the stress is explicit
fvVectorMatrix UEqn
(
    fvm::ddt(mixture.rho(), U) + fvm::div(rhoPhi, U)
  - fvm::Sp(fvc::ddt(mixture.rho()) + fvc::div(rhoPhi), U)
  - fvm::laplacian(muf, U)
  - fvc::div(muf*(mesh.Sf() & fvc::interpolate(dev2(gradU.T()))))
);
