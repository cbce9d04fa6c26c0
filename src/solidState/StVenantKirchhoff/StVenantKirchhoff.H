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
    Foam::solidStateModels::StVenantKirchhoff

Description
    St. Venant-Kirchhoff solid state (Doerr et al., eq. 9): the second
    Piola-Kirchhoff stress is linear in the Green-Lagrange strain,
    S = C : E, with an orthotropic stiffness C in the material axes
    (e1, e2, e3 = e1 ^ e2).

    In the material axes, with the engineering shear strains
    gamma_ij = 2 E_ij, the compliance is

    \verbatim
        E11     =  S11/E1      - nu12 S22/E1 - nu13 S33/E1
        E22     = -nu12 S11/E1 + S22/E2      - nu23 S33/E2
        E33     = -nu13 S11/E1 - nu23 S22/E2 + S33/E3
        gamma12 = S12/G12,  gamma13 = S13/G13,  gamma23 = S23/G23
    \endverbatim

    (nu_ij the Poisson ratio of the contraction along j under a stress
    along i, so that nu_ij/E_i = nu_ji/E_j).  The compliance must be
    positive definite; otherwise the card is rejected.

    The isotropic law is the special case given by E and nu only:
    S = lambda tr(E) I + 2 mu E, lambda = E nu/((1 + nu)(1 - 2 nu)),
    mu = E/(2 (1 + nu)), with -1 < nu < 0.5.

    Exactly one of the two forms must be given.

    Orthotropic:
    \verbatim
    solidState
    {
        model       StVenantKirchhoff;
        StVenantKirchhoffCoeffs
        {
            E1      20e9;       // [Pa]
            E2      10e9;       // [Pa]
            E3      4e9;        // [Pa]
            nu12    0.3;        // [-]
            nu13    0.35;       // [-]
            nu23    0.35;       // [-]
            G12     3e9;        // [Pa]
            G13     1.5e9;      // [Pa]
            G23     1.5e9;      // [Pa]
            e1      (1 0 0);    // material axis 1, global (default)
            e2      (0 1 0);    // material axis 2, global (default)
        }
    }
    \endverbatim

    Isotropic:
    \verbatim
    StVenantKirchhoffCoeffs { E 3e9; nu 0.35; }
    \endverbatim

    The axes e1 and e2 are orthonormalised (e2 loses its component along
    e1); e3 = e1 ^ e2.

SourceFiles
    StVenantKirchhoff.C

\*---------------------------------------------------------------------------*/

#ifndef solidStateModels_StVenantKirchhoff_H
#define solidStateModels_StVenantKirchhoff_H

#include "solidStateModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidStateModels
{

/*---------------------------------------------------------------------------*\
                      Class StVenantKirchhoff Declaration
\*---------------------------------------------------------------------------*/

class StVenantKirchhoff
:
    public solidStateModel
{
    // Private Data

        //- Isotropic form (E, nu): the material axes are irrelevant
        bool isotropic_;

        //- Rotation to the material axes [-]: rows e1, e2, e3
        tensor R_;

        //- Normal block of the stiffness in the material axes [Pa]:
        //  (C1111 C1122 C1133 C2222 C2233 C3333)
        symmTensor Cn_;

        //- Shear moduli in the material axes [Pa]
        scalar G12_;
        scalar G13_;
        scalar G23_;

        //- Largest P-wave modulus over all directions [Pa]
        scalar maxWaveModulus_;


    // Private Member Functions

        //- Read the isotropic form
        void readIsotropic(const dictionary& coeffs);

        //- Read the orthotropic form and the material axes
        void readOrthotropic(const dictionary& coeffs);

        //- Largest eigenvalue of the acoustic tensor for the propagation
        //  direction n [-] (material axes) [Pa]
        scalar acousticModulus(const vector& n) const;

        //- Largest acoustic modulus over all directions [Pa]
        scalar searchMaxWaveModulus() const;


public:

    //- Runtime type information
    TypeName("StVenantKirchhoff");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"E", "nu", "E1", "E2", "E3", "nu12", "nu13", "nu23", "G12",
            "G13", "G23", "e1", "e2"};
    }


    // Constructors

        //- Construct from the solidState dictionary
        explicit StVenantKirchhoff(const dictionary& dict);


    //- Destructor
    virtual ~StVenantKirchhoff() = default;


    // Member Functions

        //- Second Piola-Kirchhoff stress [Pa] from the Green-Lagrange
        //  strain E [-], both in global axes
        virtual symmTensor S(const symmTensor& E) const;

        //- Largest P-wave modulus over all directions [Pa]: lambda + 2 mu
        //  when isotropic, else the largest eigenvalue of the acoustic
        //  tensor C_ijkl n_j n_l over all unit n (found at construction)
        virtual scalar maxWaveModulus() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidStateModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
