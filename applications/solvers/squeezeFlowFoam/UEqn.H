// Momentum predictor of the segregated coupling
#include "UEqnMatrix.H"

UEqn.relax();

if (pimple.momentumPredictor())
{
    // Face pressure gradients reconstructed to the cells, each face with
    // the coefficient 1/A_f of the pressure equation (harmonic across the
    // interface, pEqn.H): the predictor's pressure force is then A times
    // the velocity correction of the pressure equation.  A cell-centred
    // gradient over 1/A of the cell would spread the steep melt pressure
    // into the neighbouring air cells; a face gradient over 1/A of the
    // cell still gives an air cell next to the melt 1/A_air times the
    // melt's pressure drop, which the pressure equation (1/A_f of the
    // melt side) does not: at a melt/air viscosity ratio of 1e6 and more
    // that mismatch grows by about ten each outer iteration until the
    // pressure solver overflows
    const volScalarField AU(UEqn.A());

    solve
    (
        UEqn
     ==
        AU
       *formFlow::reconstruct
        (
            -fvc::snGrad(p)*mesh.magSf()/fvc::interpolate(AU)
        )
    );
}
