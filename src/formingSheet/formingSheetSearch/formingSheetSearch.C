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

#include "formingSheetSearch.H"
#include "triPointRef.H"
#include "indexedOctree.H"
#include "treeDataTriSurface.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::formingSheetSearch::pointAverage
(
    const Field<Type>& faceValues
) const
{
    const pointField& pts = sheet_.points();
    const faceList& faces = sheet_.faces();
    const scalarField areas(sheet_.faceAreas());

    tmp<Field<Type>> tresult(new Field<Type>(pts.size(), Zero));
    Field<Type>& result = tresult.ref();
    scalarField weights(pts.size(), Zero);

    forAll(faces, facei)
    {
        const face& f = faces[facei];
        forAll(f, fp)
        {
            result[f[fp]] += areas[facei]*faceValues[facei];
            weights[f[fp]] += areas[facei];
        }
    }
    forAll(result, pointi)
    {
        if (weights[pointi] > VSMALL)
        {
            result[pointi] /= weights[pointi];
        }
    }
    return tresult;
}


template<class Type>
Type Foam::formingSheetSearch::interpolate
(
    const location& loc,
    const Field<Type>& faceValues,
    const Field<Type>& pointValues
) const
{
    if (!linear_)
    {
        return faceValues[loc.face];
    }
    const labelledTri& t = surface_[loc.tri];
    return
        loc.w[0]*pointValues[t[0]]
      + loc.w[1]*pointValues[t[1]]
      + loc.w[2]*pointValues[t[2]];
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formingSheetSearch::formingSheetSearch
(
    const formingSheet& sheet,
    const bool linear
)
:
    sheet_(sheet),
    linear_(linear),
    hMax_(max(sheet.h()))
{
    const pointField& pts = sheet_.points();
    const faceList& faces = sheet_.faces();

    // Fan triangulation
    label nTris = 0;
    forAll(faces, facei)
    {
        nTris += faces[facei].size() - 2;
    }
    List<labelledTri> tris(nTris);
    triToFace_.setSize(nTris);
    nTris = 0;
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        for (label fp = 1; fp < f.size() - 1; ++fp)
        {
            tris[nTris] = labelledTri(f[0], f[fp], f[fp + 1], 0);
            triToFace_[nTris] = facei;
            ++nTris;
        }
    }
    surface_ = triSurface(tris, pts);

    triNormals_.setSize(nTris);
    forAll(tris, trii)
    {
        triNormals_[trii] = tris[trii].tri(pts).unitNormal();
    }

    // The cut edges: polygon edges of one face only
    EdgeMap<label> edgeCount(4*faces.size());
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        forAll(f, fp)
        {
            ++edgeCount(edge(f[fp], f.nextLabel(fp)));
        }
    }
    boundaryPoints_.setSize(pts.size(), false);
    forAllConstIters(edgeCount, iter)
    {
        if (iter.val() == 1)
        {
            boundaryEdges_.insert(iter.key());
            boundaryPoints_[iter.key().first()] = true;
            boundaryPoints_[iter.key().second()] = true;
        }
    }

    searchPtr_.reset(new triSurfaceSearch(surface_));

    if (linear_)
    {
        if (sheet_.hasT())
        {
            pointT_ = pointAverage(sheet_.T());
        }
        if (sheet_.hasTheta())
        {
            pointTheta_ = pointAverage(sheet_.theta());
        }
        if (sheet_.hasA())
        {
            pointA_ = pointAverage(sheet_.A());
        }
        if (sheet_.hasEmolten())
        {
            pointEmolten_ = pointAverage(sheet_.Emolten());
        }
        if (sheet_.hasTlayers())
        {
            const List<scalarField>& layers = sheet_.Tlayers();
            pointTlayers_.setSize(layers.size());
            forAll(layers, layeri)
            {
                pointTlayers_[layeri] = pointAverage(layers[layeri]);
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::formingSheetSearch::near
(
    const point& p,
    const scalar distance
) const
{
    return searchPtr_().tree().findNearest(p, sqr(distance)).hit();
}


bool Foam::formingSheetSearch::locate
(
    const point& p,
    const scalar searchDistance,
    location& loc
) const
{
    const pointIndexHit hit =
        searchPtr_().tree().findNearest(p, sqr(searchDistance));

    if (!hit.hit())
    {
        return false;
    }

    const label trii = hit.index();
    const labelledTri& t = surface_[trii];
    const pointField& pts = surface_.points();
    const triPointRef tri(t.tri(pts));

    label nearType = -1;
    label nearLabel = -1;
    const pointHit ph = tri.nearestPointClassify(p, nearType, nearLabel);
    const point& q = ph.rawPoint();

    const vector& n = triNormals_[trii];
    const vector d = p - q;
    const scalar dn = (d & n);
    const scalar lateral = mag(d - dn*n);
    const label facei = triToFace_[trii];
    const scalar h = sheet_.h()[facei];

    // Offset along the normal: p is above q (the triangle interior, or
    // exactly above an edge or point)
    const bool normalOffset =
        nearType == triPointRef::NONE
     || lateral <= 1e-6*max(mag(d), 1e-3*h);

    if (!normalOffset)
    {
        // q on an edge or point: beyond the sheet when that is a cut edge
        bool cut = false;
        if (nearType == triPointRef::POINT)
        {
            cut = boundaryPoints_[t[nearLabel]];
        }
        else
        {
            cut = boundaryEdges_.found
            (
                edge(t[nearLabel], t[(nearLabel + 1) % 3])
            );
        }
        if (cut)
        {
            return false;
        }
    }

    loc.tri = trii;
    loc.face = facei;
    loc.nearest = q;
    loc.normal = n;
    loc.h = h;
    loc.zeta = (normalOffset ? dn : (dn < 0 ? -mag(d) : mag(d)));

    // Barycentric weights of q
    const vector e0 = tri.b() - tri.a();
    const vector e1 = tri.c() - tri.a();
    const vector e2 = q - tri.a();
    const scalar d00 = e0 & e0;
    const scalar d01 = e0 & e1;
    const scalar d11 = e1 & e1;
    const scalar d20 = e2 & e0;
    const scalar d21 = e2 & e1;
    const scalar denom = d00*d11 - d01*d01;
    if (mag(denom) > VSMALL)
    {
        const scalar v = (d11*d20 - d01*d21)/denom;
        const scalar w = (d00*d21 - d01*d20)/denom;
        loc.w[1] = min(max(v, scalar(0)), scalar(1));
        loc.w[2] = min(max(w, scalar(0)), scalar(1) - loc.w[1]);
        loc.w[0] = 1 - loc.w[1] - loc.w[2];
    }
    else
    {
        loc.w[0] = loc.w[1] = loc.w[2] = scalar(1)/3;
    }

    return true;
}


Foam::scalar Foam::formingSheetSearch::T(const location& loc) const
{
    if (sheet_.hasTlayers())
    {
        const List<scalarField>& layers = sheet_.Tlayers();
        const label nLayers = layers.size();
        const scalar s =
            min
            (
                max((loc.zeta/loc.h + 0.5)*(nLayers - 1), scalar(0)),
                scalar(nLayers - 1)
            );
        const label i0 = min(label(s), nLayers - 2);
        const scalar f = s - i0;
        const scalar T0 = interpolate(loc, layers[i0], pointTlayers_[i0]);
        const scalar T1 =
            interpolate(loc, layers[i0 + 1], pointTlayers_[i0 + 1]);
        return (1 - f)*T0 + f*T1;
    }
    return interpolate(loc, sheet_.T(), pointT_);
}


Foam::scalar Foam::formingSheetSearch::theta(const location& loc) const
{
    return interpolate(loc, sheet_.theta(), pointTheta_);
}


Foam::symmTensor Foam::formingSheetSearch::A(const location& loc) const
{
    return interpolate(loc, sheet_.A(), pointA_);
}


Foam::symmTensor Foam::formingSheetSearch::Emolten(const location& loc) const
{
    return interpolate(loc, sheet_.Emolten(), pointEmolten_);
}


// ************************************************************************* //
