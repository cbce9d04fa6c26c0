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

#include "faceBending.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::faceBending::faceBending
(
    const dictionary& dict,
    const membraneSheet& sheet
)
:
    sheetBending(dict, sheet)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

bool Foam::faceBending::simplySupported
(
    const dictionary& dict,
    const word& model
)
{
    const word clampedEdges
    (
        dict.subOrEmptyDict(model + "Coeffs").getOrDefault<word>
        (
            "clampedEdges",
            "clamped"
        )
    );
    if (clampedEdges != "clamped" && clampedEdges != "simplySupported")
    {
        FatalIOErrorInFunction(dict)
            << "Entry clampedEdges " << clampedEdges << " of "
            << model << "Coeffs in " << dict.name()
            << ": clamped or simplySupported expected"
            << exit(FatalIOError);
    }
    return clampedEdges == "simplySupported";
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::faceBending::addForces
(
    const pointField& x,
    const vectorField& v,
    vectorField& fInt,
    scalar& W,
    scalar& P
) const
{
    List<vector> fe;
    forAll(fNodes_, f)
    {
        faceForces(f, x, v, fe, W, P);
        const labelList& nodes = fNodes_[f];
        forAll(nodes, a)
        {
            fInt[nodes[a]] += fe[a];
        }
    }
}


void Foam::faceBending::tangents
(
    const pointField& x,
    const vectorField& v,
    const scalar dvdx,
    const tangentFunction& Kt
) const
{
    scalar W = 0, P = 0;
    differenceTangents
    (
        fNodes_,
        sqrt(fA_),
        [&](const label f, const pointField& xw, const vectorField& vw,
            List<vector>& fe)
        {
            faceForces(f, xw, vw, fe, W, P);
        },
        x, v, dvdx, Kt
    );
}


Foam::List<Foam::symmTensor2D>
Foam::faceBending::faceCurvature(const pointField& x) const
{
    vectorField f(x.size(), Zero);
    scalar W = 0, P = 0;
    addForces(x, vectorField(x.size(), Zero), f, W, P);
    return fKappa_;
}


// ************************************************************************* //
