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

#include "airProperties.H"
#include "coefficients.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::airProperties::airProperties(const dictionary& dict)
:
    R_(formFlow::readPositiveCoeff(dict, "R", 287.0)),
    mu_(formFlow::readPositiveCoeff(dict, "mu", 1.8e-5)),
    Cp_(formFlow::readPositiveCoeff(dict, "Cp", 1005.0)),
    kappa_(formFlow::readPositiveCoeff(dict, "kappa", 0.026)),
    viscosityRatioMin_
    (
        formFlow::readBoundedCoeff(dict, "viscosityRatioMin", 0, 1, 1e-4)
    )
{}


// ************************************************************************* //
