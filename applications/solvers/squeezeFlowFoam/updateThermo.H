// Densities and compressibilities of melt and air at (p, T) (the air
// density at no less than pMin: near a moving contact line the discrete
// pressure may dip below zero in a few cells), the mixture
// density, and the thermal properties: point by point, internal and
// boundary values alike
{
    // Keep the previous time step's densities as old-time values before
    // they are overwritten point by point (operator[] does not store them)
    rho1.oldTime();
    rho2.oldTime();

    alpha2 = 1.0 - alpha1;

    // Cell values
    forAll(p, celli)
    {
        const scalar pc = p[celli];
        const scalar Tc = T[celli];

        rho1[celli] = meltEos.rho(pc, Tc);
        psi1[celli] = meltEos.psi(pc, Tc);
        rho2[celli] = max(pc, pMin.value())/(Rair*Tc);
        psi2[celli] = 1.0/(Rair*Tc);

        if (thermal)
        {
            const scalar a1 = min(max(alpha1[celli], scalar(0)), scalar(1));
            Cp1[celli] = meltThermalPtr->Cp(Tc);
            kappa[celli] =
                a1*meltThermalPtr->kappa(Tc) + (1 - a1)*kappaAir;
        }
    }

    // Boundary values
    forAll(p.boundaryField(), patchi)
    {
        const fvPatchScalarField& pp = p.boundaryField()[patchi];
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        const fvPatchScalarField& ap = alpha1.boundaryField()[patchi];

        fvPatchScalarField& rho1p = rho1.boundaryFieldRef()[patchi];
        fvPatchScalarField& psi1p = psi1.boundaryFieldRef()[patchi];
        fvPatchScalarField& rho2p = rho2.boundaryFieldRef()[patchi];
        fvPatchScalarField& psi2p = psi2.boundaryFieldRef()[patchi];
        fvPatchScalarField& Cp1p = Cp1.boundaryFieldRef()[patchi];
        fvPatchScalarField& kappap = kappa.boundaryFieldRef()[patchi];

        forAll(pp, facei)
        {
            const scalar pf = pp[facei];
            const scalar Tf = Tp[facei];

            rho1p[facei] = meltEos.rho(pf, Tf);
            psi1p[facei] = meltEos.psi(pf, Tf);
            rho2p[facei] = max(pf, pMin.value())/(Rair*Tf);
            psi2p[facei] = 1.0/(Rair*Tf);

            if (thermal)
            {
                const scalar a1 = min(max(ap[facei], scalar(0)), scalar(1));
                Cp1p[facei] = meltThermalPtr->Cp(Tf);
                kappap[facei] =
                    a1*meltThermalPtr->kappa(Tf) + (1 - a1)*kappaAir;
            }
        }
    }

    rho = alpha1*rho1 + alpha2*rho2;
}
