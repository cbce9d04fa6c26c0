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

#include "rigidTool.H"
#include "coefficients.H"
#include "triSurfaceTools.H"

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::rigidTool::contactLaw>
Foam::rigidTool::contactLawNames
({
    { contactLaw::perfectStick, "perfectStick" },
    { contactLaw::Coulomb, "Coulomb" },
    { contactLaw::frictionless, "frictionless" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidTool::rigidTool
(
    const word& name,
    const dictionary& dict,
    const Time& runTime
)
:
    name_(name),
    surface_
    (
        runTime.constantPath()/"triSurface"/dict.get<fileName>("file")
    ),
    search_(surface_),
    displacement_(),
    law_(contactLawNames.get("contactLaw", dict)),
    mu_(0),
    searchDistance_(0),
    heatTransferCoeff_(0),
    T_(0)
{
    Info<< "Tool " << name_ << ": " << surface_.size() << " triangles, "
        << "contact law " << contactLawNames[law_] << endl;

    if (surface_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "The surface of tool " << name_ << " (entry file) is empty"
            << exit(FatalIOError);
    }

    if (law_ == contactLaw::Coulomb)
    {
        mu_ = formFlow::readNonNegativeCoeff(dict, "mu");
    }

    const boundBox bb(surface_.points(), false);
    searchDistance_ =
        formFlow::readPositiveCoeff(dict, "searchDistance", 0.1*bb.mag());

    heatTransferCoeff_ =
        formFlow::readNonNegativeCoeff(dict, "heatTransferCoeff", 0);
    T_ = formFlow::readPositiveCoeff(dict, "T", 293.15);

    if (dict.found("displacement"))
    {
        displacement_ = Function1<vector>::New("displacement", dict);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::rigidTool::displacement(const scalar t) const
{
    if (displacement_.valid())
    {
        return displacement_->value(t);
    }
    return Zero;
}


bool Foam::rigidTool::nearest
(
    const point& x,
    const scalar t,
    point& xs,
    vector& n
) const
{
    scalar distance;
    return nearest(x, t, xs, n, distance);
}


bool Foam::rigidTool::nearest
(
    const point& x,
    const scalar t,
    point& xs,
    vector& n,
    scalar& distance
) const
{
    const vector d(displacement(t));

    const pointIndexHit hit =
        search_.tree().findNearest(x - d, sqr(searchDistance_));

    if (!hit.hit())
    {
        distance = searchDistance_;
        return false;
    }

    // Euclidean distance to the surface; 0 when inside (set below)
    distance = mag(x - d - hit.hitPoint());

    const label facei = hit.index();
    const point xLocal = x - d;

    // Where on its triangle is the nearest point?
    label nearType = -1;
    label nearLabel = -1;
    surface_[facei].nearestPointClassify
    (
        xLocal,
        surface_.points(),
        nearType,
        nearLabel
    );

    xs = hit.hitPoint() + d;

    if (nearType == triPointRef::NONE)
    {
        // Interior of the triangle: its normal
        n = surface_.faceNormals()[facei];
        if (((x - xs) & n) < 0)
        {
            distance = 0;
        }
        return true;
    }

    // On an edge or a vertex: on the rim of an open surface the point is
    // beside the tool, not in contact
    bool rim = false;
    if (nearType == triPointRef::EDGE)
    {
        const label edgei = surface_.faceEdges()[facei][nearLabel];
        rim = (surface_.edgeFaces()[edgei].size() < 2);
    }
    else
    {
        const label pointi = surface_.localFaces()[facei][nearLabel];
        for (const label edgei : surface_.pointEdges()[pointi])
        {
            if (surface_.edgeFaces()[edgei].size() < 2)
            {
                rim = true;
            }
        }
    }

    if (rim)
    {
        return false;
    }

    // An interior edge or vertex: the side from the surface's own test,
    // the normal along the line to the nearest point
    const vector r = xLocal - hit.hitPoint();
    const scalar magR = mag(r);
    if (magR < VSMALL)
    {
        n = surface_.faceNormals()[facei];
        distance = 0;
        return true;
    }

    const bool isInside =
        triSurfaceTools::surfaceSide(surface_, xLocal, facei)
     == triSurfaceTools::INSIDE;

    n = (isInside ? -r : r)/magR;
    if (isInside)
    {
        distance = 0;
    }
    return true;
}


bool Foam::rigidTool::inside
(
    const point& x,
    const scalar t,
    const scalar tol
) const
{
    point xs;
    vector n;
    return nearest(x, t, xs, n) && ((x - xs) & n) < -tol;
}


// ************************************************************************* //
