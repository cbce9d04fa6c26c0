/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of formFlowFoam.

    formFlowFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See <http://www.gnu.org/licenses/>.

\*---------------------------------------------------------------------------*/

#include "meltAirMixture.H"
#include "polymerMaterial.H"
#include "equationOfState.H"
#include "viscosityLaw.H"
#include "thermalProperties.H"
#include "coefficients.H"
#include "fvc.H"
#include "fvm.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::volScalarField Foam::meltAirMixture::field
(
    const word& name,
    const dimensionSet& dims,
    const scalar v,
    const IOobject::writeOption wr
) const
{
    return volScalarField
    (
        IOobject
        (
            name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            wr
        ),
        mesh_,
        dimensionedScalar(name, dims, v),
        calculatedFvPatchScalarField::typeName
    );
}


const Foam::IOdictionary& Foam::meltAirMixture::announce
(
    const IOdictionary& dict
)
{
    Info<< "Melt/air mixture: entries of " << dict.IOobject::name() << endl;
    return dict;
}


inline void Foam::meltAirMixture::pointThermo
(
    const scalar p,
    const scalar T,
    const scalar alpha1,
    scalar& rho1,
    scalar& psi1,
    scalar& rho2,
    scalar& psi2,
    scalar& Cp1,
    scalar& kappa
) const
{
    rho1 = meltEos_.rho(p, T);
    psi1 = meltEos_.psi(p, T);
    rho2 = air_.rho(p, T, pMin_);
    psi2 = air_.psi(T);

    if (thermal_)
    {
        const scalar a1 = min(max(alpha1, scalar(0)), scalar(1));
        Cp1 = meltThermalPtr_->Cp(T);
        kappa = a1*meltThermalPtr_->kappa(T) + (1 - a1)*air_.kappa();
    }
}


inline Foam::scalar Foam::meltAirMixture::mixtureMu
(
    const scalar alpha1,
    const scalar T,
    const scalar shearRate,
    const scalar p,
    const scalar X
) const
{
    const scalar a1 = min(max(alpha1, scalar(0)), scalar(1));
    const scalar eta = meltViscosity_.eta(T, shearRate, p);
    const scalar muMelt = (1 - X)*eta + X*etaSolid_;

    const scalar muAirEff = air_.muEff(meltViscosity_.eta0(T, p));

    return a1*muMelt + (1 - a1)*muAirEff;
}


inline Foam::scalar Foam::meltAirMixture::mixtureDlnMu
(
    const scalar alpha1,
    const scalar T,
    const scalar shearRate,
    const scalar p,
    const scalar X
) const
{
    const scalar a1 = min(max(alpha1, scalar(0)), scalar(1));
    const scalar eta = meltViscosity_.eta(T, shearRate, p);
    const scalar mu = mixtureMu(alpha1, T, shearRate, p, X);

    return
        a1*(1 - X)*eta*meltViscosity_.dlnEtaDlnShearRate(T, shearRate, p)
       /max(mu, VSMALL);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::meltAirMixture::meltAirMixture
(
    const IOdictionary& squeezeFlowProperties,
    const polymerMaterial& material,
    const volScalarField& p,
    const volScalarField& T,
    const volScalarField& alpha1,
    const volScalarField& X,
    const bool thermal
)
:
    dict_(announce(squeezeFlowProperties)),
    material_(material),
    mesh_(p.mesh()),
    p_(p),
    T_(T),
    alpha1_(alpha1),
    X_(X),
    thermal_(thermal),
    meltEos_(material.eos()),
    meltViscosity_(material.viscosity()),
    meltThermalPtr_(thermal ? &material.thermal() : nullptr),
    etaSolid_
    (
        formFlow::readPositiveCoeff(squeezeFlowProperties, "etaSolid", 1e7)
    ),
    pMin_
    (
        formFlow::readPositiveCoeff(squeezeFlowProperties, "pMin", 1e3)
    ),
    airCompressibilityAlpha_
    (
        formFlow::readBoundedCoeff
        (
            squeezeFlowProperties, "airCompressibilityAlpha", 0, 1, 0.999
        )
    ),
    air_(squeezeFlowProperties.subDict("air")),
    CpAir_("CpAir", dimSpecificHeatCapacity, air_.Cp()),
    alpha2_
    (
        IOobject
        (
            "alpha.air",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        1.0 - alpha1
    ),
    rho1_(field("rho.melt", dimDensity, 1, IOobject::NO_WRITE)),
    psi1_(field("psi.melt", dimDensity/dimPressure, 0, IOobject::NO_WRITE)),
    rho2_(field("rho.air", dimDensity, 1, IOobject::NO_WRITE)),
    psi2_(field("psi.air", dimDensity/dimPressure, 0, IOobject::NO_WRITE)),
    rho_(field("rho", dimDensity, 1, IOobject::AUTO_WRITE)),
    mu_(field("mu", dimDynamicViscosity, 0, IOobject::AUTO_WRITE)),
    shearRate_(field("shearRate", inv(dimTime), 0, IOobject::NO_WRITE)),
    kappa_
    (
        field
        (
            "kappa", dimPower/dimLength/dimTemperature, 0, IOobject::NO_WRITE
        )
    ),
    Cp1_(field("Cp.melt", dimSpecificHeatCapacity, 0, IOobject::NO_WRITE))
{
    if (thermal_)
    {
        Cp2Ptr_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    "Cp.air",
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE
                ),
                mesh_,
                CpAir_,
                calculatedFvPatchScalarField::typeName
            )
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::meltAirMixture::meltIncompressible() const
{
    return meltEos_.incompressible();
}


void Foam::meltAirMixture::correctThermo()
{
    // Keep the previous time step's densities as old-time values before
    // they are overwritten point by point (operator[] does not store them)
    rho1_.oldTime();
    rho2_.oldTime();

    alpha2_ = 1.0 - alpha1_;

    // Cell values
    forAll(p_, celli)
    {
        pointThermo
        (
            p_[celli], T_[celli], alpha1_[celli],
            rho1_[celli], psi1_[celli], rho2_[celli], psi2_[celli],
            Cp1_[celli], kappa_[celli]
        );
    }

    // Boundary values
    forAll(p_.boundaryField(), patchi)
    {
        const fvPatchScalarField& pp = p_.boundaryField()[patchi];
        const fvPatchScalarField& Tp = T_.boundaryField()[patchi];
        const fvPatchScalarField& ap = alpha1_.boundaryField()[patchi];

        fvPatchScalarField& rho1p = rho1_.boundaryFieldRef()[patchi];
        fvPatchScalarField& psi1p = psi1_.boundaryFieldRef()[patchi];
        fvPatchScalarField& rho2p = rho2_.boundaryFieldRef()[patchi];
        fvPatchScalarField& psi2p = psi2_.boundaryFieldRef()[patchi];
        fvPatchScalarField& Cp1p = Cp1_.boundaryFieldRef()[patchi];
        fvPatchScalarField& kappap = kappa_.boundaryFieldRef()[patchi];

        forAll(pp, facei)
        {
            pointThermo
            (
                pp[facei], Tp[facei], ap[facei],
                rho1p[facei], psi1p[facei], rho2p[facei], psi2p[facei],
                Cp1p[facei], kappap[facei]
            );
        }
    }

    correctRho();
}


void Foam::meltAirMixture::correctViscosity(const volTensorField& gradU)
{
    shearRate_ = std::sqrt(2.0)*mag(symm(gradU));

    const scalarField& Xc = X_.primitiveField();

    forAll(mu_, celli)
    {
        mu_[celli] = mixtureMu
        (
            alpha1_[celli], T_[celli], shearRate_[celli], p_[celli], Xc[celli]
        );
    }

    forAll(mu_.boundaryField(), patchi)
    {
        const fvPatchScalarField& pp = p_.boundaryField()[patchi];
        const fvPatchScalarField& Tp = T_.boundaryField()[patchi];
        const fvPatchScalarField& ap = alpha1_.boundaryField()[patchi];
        const fvPatchScalarField& Xp = X_.boundaryField()[patchi];

        // The wall shear rate is the cell's (shearRate is calculated)
        const scalarField gp
        (
            shearRate_.boundaryField()[patchi].patchInternalField()
        );
        fvPatchScalarField& mup = mu_.boundaryFieldRef()[patchi];

        forAll(mup, facei)
        {
            mup[facei] = mixtureMu
            (
                ap[facei], Tp[facei], gp[facei], pp[facei], Xp[facei]
            );
        }
    }
}


Foam::tmp<Foam::surfaceScalarField> Foam::meltAirMixture::faceViscosity
(
    const volVectorField& U,
    const volTensorField& gradU
) const
{
    const surfaceVectorField nf(mesh_.Sf()/mesh_.magSf());

    surfaceTensorField gradUf(fvc::interpolate(gradU));
    gradUf += nf*(fvc::snGrad(U) - (nf & gradUf));

    const surfaceScalarField shearRatef(std::sqrt(2.0)*mag(symm(gradUf)));
    const surfaceScalarField alphaf(fvc::interpolate(alpha1_));
    const surfaceScalarField Tf(fvc::interpolate(T_));
    const surfaceScalarField pf(fvc::interpolate(p_));
    const surfaceScalarField Xf(fvc::interpolate(X_));

    tmp<surfaceScalarField> tmuf
    (
        new surfaceScalarField
        (
            IOobject
            (
                "muf",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimDynamicViscosity, Zero)
        )
    );
    surfaceScalarField& muf = tmuf.ref();

    forAll(muf, facei)
    {
        muf[facei] = mixtureMu
        (
            alphaf[facei], Tf[facei], shearRatef[facei], pf[facei], Xf[facei]
        );
    }

    // Boundary faces: the face fields' boundary values are the patch
    // values (gradU's carry snGrad(U) already, the correction above adds
    // nothing there) and, on coupled patches, the interpolated ones
    forAll(muf.boundaryField(), patchi)
    {
        fvsPatchScalarField& mufp = muf.boundaryFieldRef()[patchi];
        const scalarField& gp = shearRatef.boundaryField()[patchi];
        const scalarField& ap = alphaf.boundaryField()[patchi];
        const scalarField& Tp = Tf.boundaryField()[patchi];
        const scalarField& pp = pf.boundaryField()[patchi];
        const scalarField& Xp = Xf.boundaryField()[patchi];

        forAll(mufp, facei)
        {
            mufp[facei] = mixtureMu
            (
                ap[facei], Tp[facei], gp[facei], pp[facei], Xp[facei]
            );
        }
    }

    return tmuf;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::meltAirMixture::viscosityDerivative(const volTensorField& gradU) const
{
    tmp<volSymmTensorField> tG
    (
        new volSymmTensorField
        (
            IOobject
            (
                "viscosityDerivative",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedSymmTensor(dimDynamicViscosity*dimTime, Zero),
            calculatedFvPatchScalarField::typeName
        )
    );
    volSymmTensorField& G = tG.ref();

    // mu m D/(D:D): dmu = mu m dshearRate/shearRate, and
    // dshearRate/shearRate = D:dD/(D:D) for shearRate = sqrt(2 D:D)
    const auto point = [&]
    (
        const symmTensor& D,
        const scalar mu,
        const scalar alpha1,
        const scalar T,
        const scalar shearRate,
        const scalar p,
        const scalar X
    )
    {
        const scalar DD = D && D;
        if (DD < VSMALL)
        {
            return symmTensor(Zero);
        }
        return symmTensor
        (
            mu*mixtureDlnMu(alpha1, T, shearRate, p, X)*D/DD
        );
    };

    const scalarField& Xc = X_.primitiveField();
    forAll(G, celli)
    {
        G[celli] = point
        (
            symm(gradU[celli]), mu_[celli], alpha1_[celli], T_[celli],
            shearRate_[celli], p_[celli], Xc[celli]
        );
    }

    // A patch value of mu is the law at the cell's shear rate
    // (correctViscosity): its derivative is with respect to the cell's D
    forAll(G.boundaryField(), patchi)
    {
        const labelUList& fc = mesh_.boundary()[patchi].faceCells();
        fvPatchSymmTensorField& Gp = G.boundaryFieldRef()[patchi];
        forAll(Gp, facei)
        {
            const label celli = fc[facei];
            Gp[facei] = point
            (
                symm(gradU[celli]),
                mu_.boundaryField()[patchi][facei],
                alpha1_.boundaryField()[patchi][facei],
                T_.boundaryField()[patchi][facei],
                shearRate_[celli],
                p_.boundaryField()[patchi][facei],
                X_.boundaryField()[patchi][facei]
            );
        }
    }

    return tG;
}


void Foam::meltAirMixture::correctAlpha2()
{
    alpha2_ = 1.0 - alpha1_;
}


void Foam::meltAirMixture::correctRho()
{
    rho_ = alpha1_*rho1_ + alpha2_*rho2_;
}


Foam::tmp<Foam::surfaceScalarField> Foam::meltAirMixture::rhoPhi
(
    const surfaceScalarField& alphaPhi1,
    const surfaceScalarField& phi
) const
{
    return
        alphaPhi1*(fvc::interpolate(rho1_) - fvc::interpolate(rho2_))
      + phi*fvc::interpolate(rho2_);
}


Foam::tmp<Foam::fvScalarMatrix> Foam::meltAirMixture::meltCompressibility
(
    const surfaceScalarField& phi,
    const volScalarField& divPhi,
    const dimensionedScalar& rDeltaT
) const
{
    if (meltIncompressible())
    {
        return tmp<fvScalarMatrix>();
    }

    return
        (
            (alpha1_/rho1_)
           *(
                (rho1_ - rho1_.oldTime())*rDeltaT
              + fvc::div(phi, rho1_, "div(phi,rho)") - divPhi*rho1_
            )
        )
      + (alpha1_*psi1_/rho1_)*correction(fvm::ddt(p_));
}


Foam::tmp<Foam::fvScalarMatrix> Foam::meltAirMixture::airCompressibility
(
    const surfaceScalarField& phi,
    const volScalarField& divPhi,
    const dimensionedScalar& rDeltaT
) const
{
    // The air is compressible up to a melt fraction airCompressibilityAlpha:
    // air trapped in a cell behind the front shrinks with the melt pressure
    // (alphaEqn.H conserves the melt).  The air of a nearly full melt cell
    // (alpha2 < 1 - airCompressibilityAlpha, round-off included) is left
    // out: made compressible, it grew to 1.3 % of air in the vent cells of
    // stefanFilm, where the melt leaves.
    const volScalarField alpha2c
    (
        max(alpha2_, scalar(0))*pos0(airCompressibilityAlpha_ - alpha1_)
    );

    return
        (
            (alpha2c/rho2_)
           *(
                (rho2_ - rho2_.oldTime())*rDeltaT
              + fvc::div(phi, rho2_, "div(phi,rho)") - divPhi*rho2_
            )
        )
      + (alpha2c*psi2_/rho2_)*correction(fvm::ddt(p_));
}


Foam::tmp<Foam::fvScalarMatrix> Foam::meltAirMixture::airCompressibility
(
    const surfaceScalarField& phi,
    const volScalarField& divPhi,
    const dimensionedScalar& rDeltaT,
    const surfaceScalarField& phiT
) const
{
    const volScalarField alpha2c
    (
        max(alpha2_, scalar(0))*pos0(airCompressibilityAlpha_ - alpha1_)
    );

    // Pressure bounded away from zero for the relative rates (a diverging
    // iteration is caught by checkFields)
    const volScalarField pPos
    (
        max(p_, dimensionedScalar("pSmall", dimPressure, SMALL))
    );

    return
        (
            alpha2c
           *(
                (1 - rho2_.oldTime()/rho2_)*rDeltaT
              + (fvc::div(phi, p_, "div(phi,rho)") - divPhi*p_)/pPos
              - (fvc::div(phiT, T_, "div(phi,rho)") - fvc::div(phiT)*T_)/T_
            )
        )
      + (alpha2c*psi2_/rho2_)*correction(fvm::ddt(p_));
}


void Foam::meltAirMixture::addCompressibilityNewton
(
    fvScalarMatrix& comp,
    const fvScalarMatrix& phaseComp,
    const volScalarField& rhoPhase
) const
{
    const scalarField dd
    (
        phaseComp.diag()
       *(rhoPhase.oldTime().primitiveField()/rhoPhase.primitiveField() - 1)
    );
    comp.diag() += dd;
    comp.source() += dd*p_.primitiveField();
}


Foam::tmp<Foam::volScalarField> Foam::meltAirMixture::airPressureWeight() const
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            "beta.air",
            max(alpha2_, scalar(0))*pos0(airCompressibilityAlpha_ - alpha1_)
           /max(p_, dimensionedScalar("pSmall", dimPressure, SMALL))
        )
    );
}


Foam::tmp<Foam::volScalarField> Foam::meltAirMixture::rhoCp() const
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            "rhoCp",
            alpha1_*rho1_*Cp1_ + alpha2_*rho2_*CpAir_
        )
    );
}


Foam::tmp<Foam::surfaceScalarField> Foam::meltAirMixture::rhoCpPhi
(
    const surfaceScalarField& alphaPhi1,
    const surfaceScalarField& phi
) const
{
    return tmp<surfaceScalarField>
    (
        new surfaceScalarField
        (
            "rhoCpPhi",
            alphaPhi1*fvc::interpolate(rho1_*Cp1_)
          + (phi - alphaPhi1)*fvc::interpolate(rho2_)*CpAir_
        )
    );
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::meltAirMixture::viscousDissipation() const
{
    return mu_()*sqr(shearRate_());
}


void Foam::meltAirMixture::checkCard
(
    const scalar Tmin,
    const scalar Tmax,
    const scalar pmin,
    const scalar pmax
) const
{
    const scalarList Tcorners({Tmin, Tmax});
    const scalarList pcorners({pmin, pmax});

    for (const scalar Tc : Tcorners)
    {
        for (const scalar pc : pcorners)
        {
            const scalar rhoc = meltEos_.rho(pc, Tc);
            const scalar psic = meltEos_.psi(pc, Tc);
            if (!std::isfinite(rhoc) || rhoc <= 0)
            {
                FatalIOErrorInFunction
                (
                    material_.subDict("equationOfState")
                )   << "The card's equationOfState (" << meltEos_.type()
                    << ", " << material_.objectPath() << " entry "
                    << "equationOfState) gives the density " << rhoc
                    << " kg/m3 at T = " << Tc << " K, p = " << pc
                    << " Pa (a corner of the case's range of 0/T and 0/p)"
                    << ": a negative or infinite specific volume; check"
                    << " the coefficients" << nl << exit(FatalIOError);
            }
            if (!std::isfinite(psic) || psic < 0)
            {
                FatalIOErrorInFunction
                (
                    material_.subDict("equationOfState")
                )   << "The card's equationOfState (" << meltEos_.type()
                    << ", " << material_.objectPath() << " entry "
                    << "equationOfState) gives the compressibility "
                    << psic << " s2/m2 at T = " << Tc << " K, p = " << pc
                    << " Pa (a corner of the case's range of 0/T and 0/p)"
                    << "; check the coefficients" << nl
                    << exit(FatalIOError);
            }

            for (const scalar gammaDot : {0.0, 1e4})
            {
                const scalar etac = meltViscosity_.eta(Tc, gammaDot, pc);
                if (!std::isfinite(etac) || etac <= 0)
                {
                    FatalIOErrorInFunction
                    (
                        material_.subDict("viscosity")
                    )   << "The card's viscosity (" << meltViscosity_.type()
                        << ", " << material_.objectPath() << " entry "
                        << "viscosity) gives eta = " << etac << " Pa s at"
                        << " T = " << Tc << " K, p = " << pc
                        << " Pa, shear rate " << gammaDot << " 1/s (a"
                        << " corner of the case's range of 0/T and 0/p);"
                        << " check the coefficients" << nl
                        << exit(FatalIOError);
                }
            }
        }
    }
}


void Foam::meltAirMixture::checkMeltFlows
(
    const scalar Thot,
    const scalar pRef
) const
{
    const scalar etaHot = meltViscosity_.eta0(Thot, pRef);

    forAll(T_, celli)
    {
        const scalar etaCell = meltViscosity_.eta0(T_[celli], p_[celli]);
        if
        (
            alpha1_[celli] > 0.5
         && etaCell >= etaSolid_
         && etaCell > etaHot*(1 + 1e-9)
        )
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, T_.objectPath(), -1, -1
            )   << "Field T (file " << T_.objectPath() << "): cell "
                << celli << " at " << mesh_.C()[celli] << " (alpha.melt "
                << alpha1_[celli] << ") has T = " << T_[celli] << " K,"
                << " below the card's no-flow temperature: its"
                << " viscosity (" << meltViscosity_.type() << ", "
                << material_.objectPath() << ") gives eta0 = "
                << etaCell << " Pa s, not below etaSolid " << etaSolid_
                << " Pa s; the melt is frozen at the start.  Kelvin"
                << " expected; Celsius?  (The check is switched off"
                << " by checkTemperatureRange false; in "
                << dict_.objectPath() << ")" << nl
                << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
