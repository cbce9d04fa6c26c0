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

#include "formingSheet.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(formingSheet, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::formingSheet::checkSize(const word& name, const label size) const
{
    if (size != faces_.size())
    {
        FatalErrorInFunction
            << "Sheet " << name_ << ": field " << name << " has " << size
            << " values for " << faces_.size() << " faces"
            << exit(FatalError);
    }
}


void Foam::formingSheet::check() const
{
    if (faces_.empty())
    {
        FatalErrorInFunction
            << "Sheet " << name_ << " has no faces (POLYGONS)"
            << exit(FatalError);
    }
    forAll(faces_, facei)
    {
        const face& f = faces_[facei];
        if (f.size() < 3)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": face " << facei << " has "
                << f.size() << " points (POLYGONS need at least 3)"
                << exit(FatalError);
        }
        forAll(f, fp)
        {
            if (f[fp] < 0 || f[fp] >= points_.size())
            {
                FatalErrorInFunction
                    << "Sheet " << name_ << ": face " << facei
                    << " refers to point " << f[fp] << " of "
                    << points_.size() << " POINTS"
                    << exit(FatalError);
            }
        }
    }
    if (h_.size() != faces_.size())
    {
        FatalErrorInFunction
            << "Sheet " << name_ << ": no thickness field h"
            << " (CELL_DATA array h, one value per face)"
            << exit(FatalError);
    }
    forAll(h_, facei)
    {
        if (!(h_[facei] > 0))
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": thickness h = " << h_[facei]
                << " of face " << facei << " is not positive"
                << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formingSheet::formingSheet()
:
    name_("formingSheet")
{}


Foam::formingSheet::formingSheet
(
    const pointField& midSurfacePoints,
    const faceList& faces
)
:
    name_("formingSheet"),
    points_(midSurfacePoints),
    faces_(faces)
{}


Foam::formingSheet::formingSheet(const fileName& file)
:
    name_(file)
{
    read(file);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formingSheet::setField(const word& name, const scalarField& values)
{
    checkSize(name, values.size());

    if (name == "h")
    {
        h_ = values;
    }
    else if (name == "T")
    {
        T_ = values;
    }
    else if (name == "theta")
    {
        theta_ = values;
    }
    else if (name == "X")
    {
        X_ = values;
    }
    else
    {
        FatalErrorInFunction
            << "Unknown scalar sheet field " << name
            << " (known: h T theta X)" << exit(FatalError);
    }
}


void Foam::formingSheet::setField
(
    const word& name,
    const symmTensorField& values
)
{
    checkSize(name, values.size());

    if (name == "A")
    {
        A_ = values;
    }
    else if (name == "Emolten")
    {
        Emolten_ = values;
    }
    else
    {
        FatalErrorInFunction
            << "Unknown tensor sheet field " << name
            << " (known: A Emolten)" << exit(FatalError);
    }
}


void Foam::formingSheet::setTlayers(const List<scalarField>& layers)
{
    if (layers.size() == 1)
    {
        FatalErrorInFunction
            << "Sheet " << name_ << ": Tlayers needs at least 2 layers"
            << exit(FatalError);
    }
    forAll(layers, layeri)
    {
        checkSize("Tlayers", layers[layeri].size());
    }
    Tlayers_ = layers;
}


void Foam::formingSheet::setThetaFromX(const scalar n)
{
    if (!hasX())
    {
        FatalErrorInFunction
            << "Sheet " << name_ << " has no crystallinity X"
            << exit(FatalError);
    }
    theta_.setSize(X_.size());
    forAll(X_, facei)
    {
        // X = 1 has theta = infinity: clip just below
        const scalar X = min(max(X_[facei], scalar(0)), 1 - 1e-12);
        theta_[facei] = pow(-Foam::log(1 - X), 1/n);
    }
}


Foam::scalarField Foam::formingSheet::faceAreas() const
{
    scalarField areas(faces_.size());
    forAll(faces_, facei)
    {
        areas[facei] = faces_[facei].mag(points_);
    }
    return areas;
}


Foam::vectorField Foam::formingSheet::faceNormals() const
{
    vectorField normals(faces_.size());
    forAll(faces_, facei)
    {
        normals[facei] = faces_[facei].unitNormal(points_);
    }
    return normals;
}


Foam::pointField Foam::formingSheet::faceCentres() const
{
    pointField centres(faces_.size());
    forAll(faces_, facei)
    {
        centres[facei] = faces_[facei].centre(points_);
    }
    return centres;
}


Foam::scalar Foam::formingSheet::volume() const
{
    return sum(h_*faceAreas());
}


// ************************************************************************* //
