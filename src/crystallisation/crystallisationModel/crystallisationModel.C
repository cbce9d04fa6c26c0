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

#include "crystallisationModel.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(crystallisationModel, 0);
    defineRunTimeSelectionTable(crystallisationModel, dictionary);
}


// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * * //

namespace
{

//- Nodes (positive half) of the 8-point Gauss-Legendre rule on [-1, 1]
const Foam::scalar gaussNodes[4] =
{
    0.183434642495649804939,
    0.525532409916328985818,
    0.796666477413626739592,
    0.960289856497536231684
};

//- Weights of gaussNodes on [-1, 1]
const Foam::scalar gaussWeights[4] =
{
    0.362683783378361982965,
    0.313706645877887287338,
    0.222381034453374470544,
    0.101228536290376259153
};

//- Upper bound of the number of pieces of one step
const Foam::label maxPieces = 100000;

} // End anonymous namespace


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::scalar Foam::crystallisationModel::temperatureWidth
(
    const scalar
) const
{
    return VGREAT;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::crystallisationModel::crystallisationModel(const dictionary&)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::crystallisationModel::active() const
{
    return true;
}


Foam::scalar Foam::crystallisationModel::X(const scalar theta) const
{
    if (!(theta > 0))
    {
        return 0;
    }

    // 1 - exp(-theta^n), accurate also for small theta^n
    return -std::expm1(-std::pow(theta, n()));
}


Foam::scalar Foam::crystallisationModel::dXdt
(
    const scalar theta,
    const scalar T,
    const scalar coolingRate
) const
{
    const scalar nAvrami = n();
    const scalar rate = K(T, coolingRate);

    if (!(theta > 0))
    {
        if (nAvrami > 1)
        {
            return 0;
        }
        else if (nAvrami == 1)
        {
            return rate;
        }
    }

    // theta <= 0 with n < 1: evaluated at SMALL to stay finite
    const scalar th = theta > 0 ? theta : SMALL;
    const scalar thn = std::pow(th, nAvrami);

    return nAvrami*thn/th*rate*std::exp(-thn);
}


Foam::scalar Foam::crystallisationModel::thetaIncrement
(
    const scalar T0,
    const scalar T1,
    const scalar deltaT,
    const scalar coolingRate
) const
{
    if (!(deltaT > 0))
    {
        return 0;
    }

    // Number of pieces: each spans at most a quarter of the width of K(T)
    const scalar span = mag(T1 - T0)/(0.25*temperatureWidth(coolingRate));
    const label nPieces =
        span < maxPieces - 1 ? label(span) + 1 : maxPieces;

    // int_0^1 K(T0 + s (T1 - T0)) ds, piece by piece
    const scalar ds = 1.0/nPieces;
    const scalar dT = T1 - T0;

    scalar sum = 0;

    for (label piece = 0; piece < nPieces; ++piece)
    {
        const scalar sMid = (piece + 0.5)*ds;

        scalar pieceSum = 0;
        for (label i = 0; i < 4; ++i)
        {
            const scalar offset = 0.5*ds*gaussNodes[i];

            pieceSum +=
                gaussWeights[i]
               *(
                    K(T0 + (sMid - offset)*dT, coolingRate)
                  + K(T0 + (sMid + offset)*dT, coolingRate)
                );
        }

        sum += 0.5*ds*pieceSum;
    }

    return sum*deltaT;
}


// ************************************************************************* //
