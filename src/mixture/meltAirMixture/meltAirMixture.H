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

Class
    Foam::meltAirMixture

Description
    The two compressible phases of squeezeFlowFoam, the polymer melt
    (volume fraction alpha.melt) and the air (alpha.air = 1 - alpha.melt),
    and their mixture properties.

    The melt's density and compressibility come from the card's
    equationOfState, its viscosity from the card's viscosity law blended
    with the crystallinity X towards etaSolid, its heat capacity and
    conductivity from the card's thermal block; the air is airProperties
    (a perfect gas).  The mixture density, viscosity and conductivity are
    the alpha-weighted means of the phases' (alpha.melt clipped to [0, 1]
    in the viscosity and conductivity).

    The class owns the property fields (rho.melt, psi.melt, rho.air,
    psi.air, rho, mu, the shear rate, kappa, Cp.melt, and Cp.air with
    thermal on) and alpha.air; the solver owns alpha.melt, p, T and X and
    calls correctThermo() and correctViscosity() when they change.

    Entries of constant/squeezeFlowProperties read here: etaSolid, pMin,
    airCompressibilityAlpha and the sub-dictionary air.

SourceFiles
    meltAirMixture.C

\*---------------------------------------------------------------------------*/

#ifndef meltAirMixture_H
#define meltAirMixture_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatrices.H"
#include "IOdictionary.H"
#include "airProperties.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polymerMaterial;
class equationOfState;
class viscosityLaw;
class thermalProperties;

/*---------------------------------------------------------------------------*\
                       Class meltAirMixture Declaration
\*---------------------------------------------------------------------------*/

class meltAirMixture
{
    // Private Data

        //- constant/squeezeFlowProperties, named in messages
        const IOdictionary& dict_;

        //- The material card
        const polymerMaterial& material_;

        const fvMesh& mesh_;

        //- Absolute pressure, temperature, melt fraction, crystallinity
        const volScalarField& p_;
        const volScalarField& T_;
        const volScalarField& alpha1_;
        const volScalarField& X_;

        //- Thermal properties evaluated (energy equation on)?
        const bool thermal_;

        const equationOfState& meltEos_;
        const viscosityLaw& meltViscosity_;

        //- The card's thermal properties, null with thermal off
        const thermalProperties* meltThermalPtr_;

        //- Viscosity of fully crystallised material [Pa s]: the solid part
        //  of the charge is an Eulerian very viscous fluid,
        //  mu = (1 - X) eta + X etaSolid
        const scalar etaSolid_;

        //- Lower bound of the absolute pressure in the air density [Pa]
        const scalar pMin_;

        //- Largest melt fraction of a cell whose air is compressible [-]
        const scalar airCompressibilityAlpha_;

        //- The air
        const airProperties air_;

        //- Heat capacity of the air as a dimensioned constant
        const dimensionedScalar CpAir_;

        // Fields

            volScalarField alpha2_;
            volScalarField rho1_;
            volScalarField psi1_;
            volScalarField rho2_;
            volScalarField psi2_;
            volScalarField rho_;
            volScalarField mu_;
            volScalarField shearRate_;
            volScalarField kappa_;
            volScalarField Cp1_;

            //- Cp.air, registered with thermal on only (for the energy
            //  monitor, functionObject energyBalance)
            autoPtr<volScalarField> Cp2Ptr_;


    // Private Member Functions

        //- Head the log echo of the entries read here; returns dict
        static const IOdictionary& announce(const IOdictionary& dict);

        //- A calculated field of value v
        volScalarField field
        (
            const word& name,
            const dimensionSet& dims,
            const scalar v,
            const IOobject::writeOption wr
        ) const;

        //- Melt and air densities and compressibilities, and with thermal
        //  on the melt heat capacity and mixture conductivity, at one
        //  point (a cell or a boundary face)
        inline void pointThermo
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
        ) const;

        //- The melt viscosity blended with the crystallinity and the
        //  effective air viscosity mixed by the clipped melt fraction
        inline scalar mixtureMu
        (
            const scalar alpha1,
            const scalar T,
            const scalar shearRate,
            const scalar p,
            const scalar X
        ) const;

        //- dln(mu)/dln(shearRate) of that mixture viscosity: the melt's
        //  law slope weighted by its share (1 - X) alpha1 eta/mu of mu
        //  (etaSolid and the air are Newtonian)
        inline scalar mixtureDlnMu
        (
            const scalar alpha1,
            const scalar T,
            const scalar shearRate,
            const scalar p,
            const scalar X
        ) const;


public:

    // Constructors

        //- From the case's squeezeFlowProperties, the card and the
        //  solver's fields; thermal: the energy equation is solved
        meltAirMixture
        (
            const IOdictionary& squeezeFlowProperties,
            const polymerMaterial& material,
            const volScalarField& p,
            const volScalarField& T,
            const volScalarField& alpha1,
            const volScalarField& X,
            const bool thermal
        );

        //- No copy construct
        meltAirMixture(const meltAirMixture&) = delete;

        //- No copy assignment
        void operator=(const meltAirMixture&) = delete;


    // Member Functions

        // Models and coefficients

            const equationOfState& meltEos() const
            {
                return meltEos_;
            }

            const viscosityLaw& meltViscosity() const
            {
                return meltViscosity_;
            }

            const airProperties& air() const
            {
                return air_;
            }

            scalar etaSolid() const
            {
                return etaSolid_;
            }

            //- Is the melt incompressible (the card's equationOfState)?
            bool meltIncompressible() const;


        // Fields

            const volScalarField& alpha2() const
            {
                return alpha2_;
            }

            //- Melt and air densities and compressibilities
            const volScalarField& rho1() const
            {
                return rho1_;
            }
            const volScalarField& psi1() const
            {
                return psi1_;
            }
            const volScalarField& rho2() const
            {
                return rho2_;
            }
            const volScalarField& psi2() const
            {
                return psi2_;
            }

            //- Mixture density, viscosity and conductivity
            const volScalarField& rho() const
            {
                return rho_;
            }
            const volScalarField& mu() const
            {
                return mu_;
            }
            const volScalarField& kappa() const
            {
                return kappa_;
            }

            //- Shear rate sqrt(2 D:D) [1/s]
            const volScalarField& shearRate() const
            {
                return shearRate_;
            }

            //- Melt heat capacity (thermal on)
            const volScalarField& Cp1() const
            {
                return Cp1_;
            }

            //- Air heat capacity
            const dimensionedScalar& CpAir() const
            {
                return CpAir_;
            }


        // Update

            //- Densities and compressibilities of melt and air at (p, T),
            //  alpha.air, the thermal properties and the mixture density,
            //  point by point, internal and boundary values alike; keeps
            //  the previous densities as old-time values
            void correctThermo();

            //- Shear rate from the velocity gradient and the mixture
            //  viscosity
            void correctViscosity(const volTensorField& gradU);

            //- The mixture viscosity on the faces from the face shear
            //  rate: the face velocity gradient is the interpolated cell
            //  gradient with its normal part replaced by snGrad(U) (on
            //  boundary faces the boundary value of gradU, which the
            //  Gauss gradient corrects the same way); alpha.melt, T, p
            //  and X linearly interpolated.  The viscous flux of a face
            //  is then the law applied to the face's own gradient, where
            //  interpolating the cell viscosities puts the wall cell's
            //  shear rate, half a cell away, on the tool face (first
            //  order in a shear-thinning wall layer)
            tmp<surfaceScalarField> faceViscosity
            (
                const volVectorField& U,
                const volTensorField& gradU
            ) const;

            //- The derivative of the viscosity mu (of correctViscosity,
            //  the cells' and the patch values) with respect to the
            //  strain rate D = symm(gradU) of its cell:
            //  dmu = G : dD, G = mu m D/(D:D), m = dln(mu)/dln(shearRate)
            //  of the mixture (the viscosity law's slope weighted by the
            //  melt's share of mu; air and etaSolid Newtonian), zero at
            //  rest.  For the Newton linearisation of the momentum
            //  (squeezeFlowFoam PIMPLE viscosityLinearisation Newton)
            tmp<volSymmTensorField> viscosityDerivative
            (
                const volTensorField& gradU
            ) const;

            //- alpha.air = 1 - alpha.melt
            void correctAlpha2();

            //- Mixture density from the current phase densities
            void correctRho();


        // Terms of the equations

            //- Mass flux of the mixture for the melt flux alphaPhi1 and
            //  the volumetric flux phi
            tmp<surfaceScalarField> rhoPhi
            (
                const surfaceScalarField& alphaPhi1,
                const surfaceScalarField& phi
            ) const;

            //- alpha1/rho1 Drho1/Dt with the implicit part psi1 dp/dt of
            //  the pressure update; invalid for an incompressible melt
            tmp<fvScalarMatrix> meltCompressibility
            (
                const surfaceScalarField& phi,
                const volScalarField& divPhi,
                const dimensionedScalar& rDeltaT
            ) const;

            //- alpha2/rho2 Drho2/Dt likewise, the air of the cells of
            //  alpha.melt up to airCompressibilityAlpha only
            tmp<fvScalarMatrix> airCompressibility
            (
                const surfaceScalarField& phi,
                const volScalarField& divPhi,
                const dimensionedScalar& rDeltaT
            ) const;

            //- The air's alpha2/rho2 Drho2/Dt as above with the convective
            //  part split by the gas law, (1/rho) u.grad(rho) =
            //  (1/p) u.grad(p) - (1/T) u.grad(T): the pressure part on the
            //  flux phi, the thermal part on phiT, the flux that carried T
            //  in the energy equation (solved after the outer iterations).
            //  The time change of rho2 holds the T of that equation, and
            //  its convective part on another flux leaves the difference
            //  (phi - phiT).grad(T)/T as a spurious dilatation: where the
            //  tools cool the air within a step it grew with the air
            //  inflow at the vent from step to step (coupling coupled)
            tmp<fvScalarMatrix> airCompressibility
            (
                const surfaceScalarField& phi,
                const volScalarField& divPhi,
                const dimensionedScalar& rDeltaT,
                const surfaceScalarField& phiT
            ) const;

            //- Newton for the factor 1/rho_i of a phase's compressibility
            //  phaseComp = (alpha_i/rho_i)(rho_i - rho_i^0)/dt + ...: its
            //  derivative alpha_i psi_i rho_i^0/(rho_i^2 dt) is the
            //  matrix's implicit part times rho_i^0/rho_i; the difference
            //  into comp as a deferred correction (zero at convergence):
            //  the air of a cell the front passes doubles its pressure
            //  within a step, and the lagged factor alone halves the
            //  convergence rate there (coupling coupled)
            void addCompressibilityNewton
            (
                fvScalarMatrix& comp,
                const fvScalarMatrix& phaseComp,
                const volScalarField& rhoPhase
            ) const;

            //- The weight alpha2c/p of the air's pressure part
            //  alpha2c (1/p) u.grad(p) of the split compressibility
            //  (airCompressibility with phiT), alpha2c the compressible
            //  air of a cell
            tmp<volScalarField> airPressureWeight() const;

            //- Heat capacity per volume of the mixture
            tmp<volScalarField> rhoCp() const;

            //- Its flux for the melt flux alphaPhi1 and the flux phi
            tmp<surfaceScalarField> rhoCpPhi
            (
                const surfaceScalarField& alphaPhi1,
                const surfaceScalarField& phi
            ) const;

            //- Viscous dissipation mu shearRate^2 [W/m3]
            tmp<volScalarField::Internal> viscousDissipation() const;


        // Checks

            //- Stop unless the card's density, compressibility and
            //  viscosity are finite and positive at the corners of the
            //  case's range of T and p
            void checkCard
            (
                const scalar Tmin,
                const scalar Tmax,
                const scalar pmin,
                const scalar pmax
            ) const;

            //- Stop if a melt cell (alpha.melt > 0.5) is frozen at the
            //  start: zero-shear viscosity not below etaSolid, where the
            //  card's viscosity still falls towards Thot (at pRef)
            void checkMeltFlows(const scalar Thot, const scalar pRef) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
