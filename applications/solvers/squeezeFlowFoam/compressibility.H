// The phase compressibilities of the continuity equation (meltAirMixture):
// the melt's from its equation of state (none for an incompressible melt),
// the air's; each the explicit change of rho_i and the implicit psi_i dp/dt
const dimensionedScalar rDeltaT(1.0/runTime.deltaT());
const volScalarField divPhi(fvc::div(phi));

const tmp<fvScalarMatrix> pEqnComp1
(
    mixture.meltCompressibility(phi, divPhi, rDeltaT)
);
const tmp<fvScalarMatrix> pEqnComp2
(
    coupledUpPtr.valid()
  ? mixture.airCompressibility(phi, divPhi, rDeltaT, phiT)
  : mixture.airCompressibility(phi, divPhi, rDeltaT)
);
