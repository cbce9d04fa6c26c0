// Momentum, implicit in the viscosity: the viscous operator is a Laplacian
// in U (fvm), only the transpose part of the stress is explicit
fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  - fvm::Sp(fvc::ddt(rho) + fvc::div(rhoPhi), U)
  - fvm::laplacian(muf, U)
  - fvc::div(muf*(mesh.Sf() & fvc::interpolate(dev2(gradU.T()))))
);

UEqn.relax();

if (pimple.momentumPredictor())
{
    // Face pressure gradients reconstructed to the cells: a cell-centred
    // Gauss gradient would spread the steep melt pressure into the
    // neighbouring air cells
    solve
    (
        UEqn
     ==
        formFlow::reconstruct(-fvc::snGrad(p)*mesh.magSf())
    );
}
