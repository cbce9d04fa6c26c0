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

#include "polymerMaterial.H"
#include "keywordCheck.H"
#include "Time.H"
#include "equationOfState.H"
#include "viscosityLaw.H"
#include "crystallisationModel.H"
#include "thermalProperties.H"
#include "fibreOrientationModel.H"
#include "solidStateModel.H"
#include "hyperelasticLaw.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(polymerMaterial, 0);
}

const Foam::word Foam::polymerMaterial::dictName("materialProperties");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary& Foam::polymerMaterial::familyDict
(
    const word& family
) const
{
    if (!has(family))
    {
        FatalIOErrorInFunction(*this)
            << "Entry '" << family << "' not found in " << objectPath()
            << nl << "    The application needs the " << family
            << " sub-dictionary of the material card." << nl
            << "    Families present: " << toc() << nl
            << exit(FatalIOError);
    }

    Info<< nl << "Material " << family << ':' << endl;
    return subDict(family);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::polymerMaterial::polymerMaterial(const objectRegistry& obr)
:
    IOdictionary
    (
        IOobject
        (
            dictName,
            obr.time().constant(),
            obr,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    )
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::polymerMaterial::~polymerMaterial()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace
{

//- An unknown entry of a family or of its <model>Coeffs (a typo) is an
//  error naming the nearest coefficient of the model
template<class Model>
void checkModelEntries(const Foam::dictionary& dict, const Model& model)
{
    Foam::formFlow::keywordCheck::checkModel
    (
        dict,
        model.type(),
        model.coeffNames()
    );
}

} // End anonymous namespace


bool Foam::polymerMaterial::has(const word& family) const
{
    return isDict(family);
}


const Foam::equationOfState& Foam::polymerMaterial::eos() const
{
    if (!eos_.valid())
    {
        eos_ = equationOfState::New(familyDict("equationOfState"));
        checkModelEntries(familyDict("equationOfState"), *eos_);
    }
    return *eos_;
}


const Foam::viscosityLaw& Foam::polymerMaterial::viscosity() const
{
    if (!viscosity_.valid())
    {
        viscosity_ = viscosityLaw::New(familyDict("viscosity"));
        checkModelEntries(familyDict("viscosity"), *viscosity_);
    }
    return *viscosity_;
}


const Foam::crystallisationModel&
Foam::polymerMaterial::crystallisation() const
{
    if (!crystallisation_.valid())
    {
        crystallisation_ =
            crystallisationModel::New(familyDict("crystallisation"));
        checkModelEntries(familyDict("crystallisation"), *crystallisation_);
    }
    return *crystallisation_;
}


const Foam::thermalProperties& Foam::polymerMaterial::thermal() const
{
    if (!thermal_.valid())
    {
        formFlow::keywordCheck::check
        (
            familyDict("thermal"),
            {"Cp", "kappa", "kappaThickness", "emissivity"}
        );
        thermal_.reset(new thermalProperties(familyDict("thermal")));
    }
    return *thermal_;
}


const Foam::fibreOrientationModel&
Foam::polymerMaterial::fibreOrientation() const
{
    if (!fibreOrientation_.valid())
    {
        fibreOrientation_ =
            fibreOrientationModel::New(familyDict("fibreOrientation"));
        checkModelEntries(familyDict("fibreOrientation"), *fibreOrientation_);
    }
    return *fibreOrientation_;
}


const Foam::solidStateModel& Foam::polymerMaterial::solidState() const
{
    if (!solidState_.valid())
    {
        solidState_ = solidStateModel::New(familyDict("solidState"));
        checkModelEntries(familyDict("solidState"), *solidState_);
    }
    return *solidState_;
}


const Foam::hyperelasticLaw& Foam::polymerMaterial::hyperelastic() const
{
    if (!hyperelastic_.valid())
    {
        hyperelastic_ = hyperelasticLaw::New(familyDict("hyperelastic"));
        checkModelEntries(familyDict("hyperelastic"), *hyperelastic_);
    }
    return *hyperelastic_;
}


// ************************************************************************* //
