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
    Foam::equationsOfState::Tait

Description
    Two-domain modified Tait p-v-T equation of state (the Moldflow form):

    \f[
        v(p, T) = v_0(T) [1 - C \ln(1 + p/B(T))] + v_t(p, T),
        \qquad \rho = 1/v
    \f]

    with the transition temperature \f$ T_t(p) = b_5 + b_6 p \f$ and

    - melt branch, \f$ T > T_t(p) \f$:
      \f$ v_0 = b_{1m} + b_{2m}(T - b_5) \f$,
      \f$ B = b_{3m} \exp(-b_{4m}(T - b_5)) \f$, \f$ v_t = 0 \f$;
    - solid branch, \f$ T \le T_t(p) \f$:
      \f$ v_0 = b_{1s} + b_{2s}(T - b_5) \f$,
      \f$ B = b_{3s} \exp(-b_{4s}(T - b_5)) \f$,
      \f$ v_t = b_7 \exp(b_8 (T - b_5) - b_9 p) \f$.

    psi = d(rho)/dp = -(dv/dp)/v^2 with
    dv/dp = -v0 C/(B + p) + dvt/dp and dvt/dp = -b9 vt on the solid branch.

    Molten form (the exact inverse of the melt branch), with the volume
    ratio J = v/v0(T) to the melt volume at p = 0:
    \f[
        p = B(T) [\exp((1 - J)/C) - 1]
    \f]

    The melt is assumed at T > Tt(p) only; the molten form itself is an
    explicit function of J and T and may be evaluated anywhere (it is the
    melt branch extrapolated).  All functions need p > -B(T).

    Dictionary (equationOfState, or its TaitCoeffs sub-dictionary):
    \verbatim
    b1m   9.8e-4;   // [m^3/kg]     > 0
    b2m   6.0e-7;   // [m^3/(kg K)] >= 0
    b3m   1.5e8;    // [Pa]         > 0
    b4m   4.5e-3;   // [1/K]        >= 0
    b1s   9.3e-4;   // [m^3/kg]     > 0
    b2s   3.0e-7;   // [m^3/(kg K)] >= 0
    b3s   2.5e8;    // [Pa]         > 0
    b4s   3.5e-3;   // [1/K]        >= 0
    b5    488;      // [K]          > 0
    b6    1.5e-7;   // [K/Pa]       >= 0
    b7    5.0e-5;   // [m^3/kg]     >= 0
    b8    0.1;      // [1/K]
    b9    2.0e-8;   // [1/Pa]       >= 0
    C     0.0894;   // [-]          in (0, 1), default 0.0894
    \endverbatim

SourceFiles
    Tait.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowEquationsOfStateTait_H
#define formFlowEquationsOfStateTait_H

#include "equationOfState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{

/*---------------------------------------------------------------------------*\
                            Class Tait Declaration
\*---------------------------------------------------------------------------*/

class Tait
:
    public equationOfState
{
    // Private Data

        //- Melt specific volume at T = b5, p = 0 [m^3/kg]
        scalar b1m_;

        //- Melt thermal expansion of v0 [m^3/(kg K)]
        scalar b2m_;

        //- Melt Tait B at T = b5 [Pa]
        scalar b3m_;

        //- Melt temperature sensitivity of B [1/K]
        scalar b4m_;

        //- Solid specific volume at T = b5, p = 0 [m^3/kg]
        scalar b1s_;

        //- Solid thermal expansion of v0 [m^3/(kg K)]
        scalar b2s_;

        //- Solid Tait B at T = b5 [Pa]
        scalar b3s_;

        //- Solid temperature sensitivity of B [1/K]
        scalar b4s_;

        //- Transition temperature at p = 0 [K]
        scalar b5_;

        //- Pressure sensitivity of the transition temperature [K/Pa]
        scalar b6_;

        //- Crystalline volume step at T = b5, p = 0 [m^3/kg]
        scalar b7_;

        //- Temperature sensitivity of the volume step [1/K]
        scalar b8_;

        //- Pressure sensitivity of the volume step [1/Pa]
        scalar b9_;

        //- Universal Tait constant [-]
        scalar C_;


    // Private Member Functions

        //- Specific volume v [m^3/kg] and dv/dp [m^3/(kg Pa)] at (p, T)
        inline void volume
        (
            const scalar p,
            const scalar T,
            scalar& v,
            scalar& dvdp
        ) const;


public:

    //- Runtime type information
    TypeName("Tait");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"C", "b1m", "b2m", "b3m", "b4m", "b1s", "b2s", "b3s",
            "b4s", "b5", "b6", "b7", "b8", "b9"};
    }


    // Constructors

        //- Construct from the equationOfState dictionary
        explicit Tait(const dictionary& dict);


    //- Destructor
    virtual ~Tait() = default;


    // Member Functions

        //- Transition temperature Tt(p) = b5 + b6 p [K], p [Pa]
        scalar Tt(const scalar p) const
        {
            return b5_ + b6_*p;
        }

        //- Specific volume [m^3/kg] at p [Pa], T [K]
        scalar v(const scalar p, const scalar T) const;

        //- Melt specific volume at p = 0, v0(T) [m^3/kg], T [K]
        scalar v0Melt(const scalar T) const;

        //- Melt Tait parameter B(T) [Pa], T [K]
        scalar BMelt(const scalar T) const;

        //- Density [kg/m^3] at p [Pa], T [K]
        virtual scalar rho(const scalar p, const scalar T) const;

        //- d(rho)/dp at constant T [s^2/m^2]
        virtual scalar psi(const scalar p, const scalar T) const;

        //- Isothermal bulk modulus -v/(dv/dp) = rho/psi [Pa]
        virtual scalar bulkModulus(const scalar p, const scalar T) const;

        //- True: Tait has the molten form
        virtual bool hasMoltenForm() const;

        //- Is T > Tt(p)?
        virtual bool isMelt(const scalar p, const scalar T) const;

        //- Pressure [Pa] from J = v/v0(T) [-] and T [K]:
        //  B(T) [exp((1 - J)/C) - 1] with the melt coefficients
        virtual scalar pMolten(const scalar J, const scalar T) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace equationsOfState
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
