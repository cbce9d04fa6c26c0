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
    Foam::polymerMaterial

Description
    The material card of a case, constant/materialProperties: one
    sub-dictionary per model family, the same file for a forming case and a
    flow case (the unified material description of Doerr et al.).

    \verbatim
    equationOfState  { model Tait;              TaitCoeffs { ... } }
    viscosity        { model CrossWLF;          CrossWLFCoeffs { ... } }
    crystallisation  { model Nakamura;          NakamuraCoeffs { ... } }
    fibreOrientation { model Jeffery;           JefferyCoeffs { ... } }
    solidState       { model StVenantKirchhoff; StVenantKirchhoffCoeffs {..} }
    hyperelastic     { model MooneyRivlin;      MooneyRivlinCoeffs { ... } }
    thermal          { Cp ...; kappa ...; }
    \endverbatim

    Each family is built on first use, so an application pays for (and
    requires in the card) only the families it asks for.  Asking for a
    family the card lacks stops with a FatalIOError naming the file and the
    missing entry.

SourceFiles
    polymerMaterial.C

\*---------------------------------------------------------------------------*/

#ifndef polymerMaterial_H
#define polymerMaterial_H

#include "IOdictionary.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class equationOfState;
class viscosityLaw;
class crystallisationModel;
class thermalProperties;
class fibreOrientationModel;
class solidStateModel;
class hyperelasticLaw;

/*---------------------------------------------------------------------------*\
                       Class polymerMaterial Declaration
\*---------------------------------------------------------------------------*/

class polymerMaterial
:
    public IOdictionary
{
    // Private Data

        mutable autoPtr<equationOfState> eos_;
        mutable autoPtr<viscosityLaw> viscosity_;
        mutable autoPtr<crystallisationModel> crystallisation_;
        mutable autoPtr<thermalProperties> thermal_;
        mutable autoPtr<fibreOrientationModel> fibreOrientation_;
        mutable autoPtr<solidStateModel> solidState_;
        mutable autoPtr<hyperelasticLaw> hyperelastic_;


    // Private Member Functions

        //- The sub-dictionary of a family; FatalIOError when absent
        const dictionary& familyDict(const word& family) const;


public:

    //- Runtime type information
    TypeName("polymerMaterial");


    // Static Data

        //- The name of the card: materialProperties
        static const word dictName;


    // Constructors

        //- Read constant/materialProperties of the registry's time
        explicit polymerMaterial(const objectRegistry& obr);

        //- No copy construct
        polymerMaterial(const polymerMaterial&) = delete;

        //- No copy assignment
        void operator=(const polymerMaterial&) = delete;


    //- Destructor
    virtual ~polymerMaterial();


    // Member Functions

        //- Does the card have this family (a sub-dictionary of that name)?
        bool has(const word& family) const;

        //- Equation of state (family "equationOfState")
        const equationOfState& eos() const;

        //- Generalised Newtonian melt viscosity (family "viscosity")
        const viscosityLaw& viscosity() const;

        //- Crystallisation kinetics (family "crystallisation")
        const crystallisationModel& crystallisation() const;

        //- Heat capacity and conductivity (family "thermal")
        const thermalProperties& thermal() const;

        //- Fibre orientation evolution (family "fibreOrientation")
        const fibreOrientationModel& fibreOrientation() const;

        //- Solid-state stress (family "solidState")
        const solidStateModel& solidState() const;

        //- Hyperelastic sheet law (family "hyperelastic")
        const hyperelasticLaw& hyperelastic() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
