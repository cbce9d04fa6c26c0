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
    Foam::solidStateModel

Description
    Abstract base class of the solid-state (crystallised) stress of a
    semi-crystalline polymer (Doerr et al., eqs. 4 and 9).

    The solid state is hyperelastic from the configuration in which the
    material crystallised: with F the deformation gradient and Fmolten the
    deformation gradient at the onset of crystallisation,

    \verbatim
        E_solid     = (F^T F - Fmolten^T Fmolten)/2
        S_solid     = S(E_solid)
        sigma_solid = (1/J) F S_solid F^T,    J = det(F)
    \endverbatim

    and the total stress blends the solid and molten states with the
    relative crystallinity X:

    \verbatim
        sigma = X sigma_solid + (1 - X) sigma_molten
    \endverbatim

    Card block (constant/materialProperties):
    \verbatim
    solidState
    {
        model       StVenantKirchhoff;
        StVenantKirchhoffCoeffs { E 2e9; nu 0.35; }
    }
    \endverbatim

    The models are point-wise: tensors in, tensors out, no fields.

    Objectivity: the stress depends on F and Fmolten only through
    F^T F and Fmolten^T Fmolten.  A rigid rotation Q superposed after the
    deformation therefore gives sigma(Q F, Fmolten) = Q sigma(F, Fmolten) Q^T
    whether or not the past (molten) configuration is rotated as well, i.e.
    also sigma(Q F, Q Fmolten) = Q sigma(F, Fmolten) Q^T.

SourceFiles
    solidStateModel.C
    solidStateModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef solidStateModel_H
#define solidStateModel_H

#include "dictionary.H"
#include "wordList.H"
#include "tensor.H"
#include "symmTensor.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class solidStateModel Declaration
\*---------------------------------------------------------------------------*/

class solidStateModel
{
public:

    //- Runtime type information
    TypeName("solidStateModel");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline), for the check of the card's entries
    virtual wordList coeffNames() const = 0;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solidStateModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Selectors

        //- Select the model named by "model" in dict, the solidState
        //  sub-dictionary of constant/materialProperties
        static autoPtr<solidStateModel> New(const dictionary& dict);


    // Constructors

        //- Construct null
        solidStateModel() = default;

        //- No copy construct
        solidStateModel(const solidStateModel&) = delete;

        //- No copy assignment
        void operator=(const solidStateModel&) = delete;


    //- Destructor
    virtual ~solidStateModel() = default;


    // Member Functions

        //- Second Piola-Kirchhoff stress [Pa] from the Green-Lagrange
        //  strain E [-], both in global axes
        virtual symmTensor S(const symmTensor& E) const = 0;

        //- Largest P-wave (longitudinal) modulus over all directions [Pa],
        //  rho c^2 of the fastest wave, for the explicit stable time step
        //  with c = sqrt(maxWaveModulus/rho)
        virtual scalar maxWaveModulus() const = 0;

        //- Cauchy stress of the solid state [Pa], (1/J) F S F^T, with the
        //  strain E_solid = (F^T F - Fmolten^T Fmolten)/2 measured from the
        //  configuration Fmolten [-] at the onset of crystallisation;
        //  F [-] the current deformation gradient
        symmTensor sigma(const tensor& F, const tensor& Fmolten) const;

        //- Blend of the solid and molten Cauchy stresses [Pa] with the
        //  relative crystallinity X [-], clipped to [0, 1]:
        //  X sigmaSolid + (1 - X) sigmaMolten
        static symmTensor blend
        (
            const scalar X,
            const symmTensor& sigmaSolid,
            const symmTensor& sigmaMolten
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
