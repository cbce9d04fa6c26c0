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

#include "membraneSheet.H"
#include <cmath>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::membraneSheet::checkState
(
    const scalar kineticBound
) const
{
    auto finiteVector = [](const vector& a)
    {
        return
            std::isfinite(a.x()) && std::isfinite(a.y())
         && std::isfinite(a.z());
    };

    // The nodes and faces of this processor; the first violation of any
    // processor stops all (the energies below are sums over them)
    auto localCheck = [&]() -> string
    {
        forAll(x_, i)
        {
            if (!finiteVector(x_[i]))
            {
                return "node " + Foam::name(i) + " has a non-finite position";
            }
            if (!finiteVector(v_[i]))
            {
                return "node " + Foam::name(i) + " has a non-finite velocity";
            }
        }

        const scalarField h(faceThickness());
        forAll(h, facei)
        {
            if (!std::isfinite(h[facei]) || !(h[facei] > 0))
            {
                return
                    "face " + Foam::name(facei) + " has the thickness h = "
                  + Foam::name(h[facei]);
            }
        }
        return string();
    };
    const string bad(localCheck());
    if (returnReduce(!bad.empty(), orOp<bool>()))
    {
        if (bad.empty())
        {
            return "a node or face of another processor is not sound";
        }
        if (sheetNodes::parallel())
        {
            return "processor " + Foam::name(Pstream::myProcNo()) + ": " + bad;
        }
        return bad;
    }

    // The kinetic energy of the half-step velocities: the one the counted
    // work has produced (kineticEnergy() adds the half step of the
    // current forces, whose work is counted in the next step)
    scalar K = 0;
    forAll(v_, i)
    {
        if (nodes_.counted(i))
        {
            K += 0.5*m_[i]*magSqr(v_[i]);
        }
    }
    reduce(K, sumOp<scalar>());
    const scalar W = mag(externalWork()) + mag(contactWork());
    if
    (
        !std::isfinite(K) || !std::isfinite(W)
     || !std::isfinite(internalEnergy_)
    )
    {
        return "the energies are not finite";
    }
    // Round-off floor: a millionth of the kinetic energy of the whole
    // sheet moving by its smallest element length every step (a sheet
    // at rest after one step holds about 1e-31 J of round-off)
    scalar M = 0;
    forAll(m_, i)
    {
        if (nodes_.counted(i))
        {
            M += m_[i];
        }
    }
    reduce(M, sumOp<scalar>());
    scalar A0min = GREAT;
    forAll(triA0_, ti)
    {
        A0min = min(A0min, triA0_[ti]);
    }
    reduce(A0min, minOp<scalar>());
    const scalar floorK =
        dtOld_ > 0 ? 1e-6*M*A0min/sqr(dtOld_) : VSMALL;

    if (K > kineticBound*W + floorK)
    {
        return
            "the kinetic energy " + Foam::name(K) + " J exceeds "
          + Foam::name(kineticBound) + " times the work done on the sheet, "
          + Foam::name(W) + " J (energy from nothing: an unstable step)";
    }

    return string();
}


// ************************************************************************* //
