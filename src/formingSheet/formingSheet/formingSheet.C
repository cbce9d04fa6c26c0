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
#include "fibreOrientationModel.H"
#include "error.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(formingSheet, 0);
}

const Foam::scalar Foam::formingSheet::tensorTolerance = 1e-3;
const Foam::scalar Foam::formingSheet::Tmin = 200;
const Foam::scalar Foam::formingSheet::Tmax = 1000;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- The first face whose value is not finite, or -1
template<class Type>
static label firstNotFinite(const Field<Type>& fld)
{
    forAll(fld, i)
    {
        for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
        {
            if (!std::isfinite(component(fld[i], d)))
            {
                return i;
            }
        }
    }
    return -1;
}


} // End namespace Foam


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
    {
        const label pointi = firstNotFinite(points_);
        if (pointi >= 0)
        {
            label usedBy = -1;
            forAll(faces_, facei)
            {
                if (faces_[facei].found(pointi))
                {
                    usedBy = facei;
                    break;
                }
            }
            FatalErrorInFunction
                << "Sheet " << name_ << ": POINTS: point " << pointi
                << " = " << points_[pointi] << " is not finite"
                << " (used by face " << usedBy << ')'
                << exit(FatalError);
        }
    }

    auto checkFinite = [&](const char* name, const label facei)
    {
        if (facei >= 0)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": field " << name << " of face "
                << facei << " is not finite (nan or inf)"
                << exit(FatalError);
        }
    };
    checkFinite("h", firstNotFinite(h_));
    checkFinite("T", firstNotFinite(T_));
    checkFinite("theta", firstNotFinite(theta_));
    checkFinite("X", firstNotFinite(X_));
    checkFinite("A", firstNotFinite(A_));
    checkFinite("Emolten", firstNotFinite(Emolten_));
    forAll(Tlayers_, layeri)
    {
        const label facei = firstNotFinite(Tlayers_[layeri]);
        if (facei >= 0)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": field Tlayers (layer " << layeri
                << ") of face " << facei << " is not finite (nan or inf)"
                << exit(FatalError);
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


void Foam::formingSheet::checkRanges() const
{
    // Degenerate faces (no normal): points that coincide or are collinear
    forAll(faces_, facei)
    {
        const face& f = faces_[facei];
        const scalar a = f.mag(points_);
        scalar lengthSqr = 0;
        forAll(f, fp)
        {
            lengthSqr = max
            (
                lengthSqr,
                magSqr(points_[f.nextLabel(fp)] - points_[f[fp]])
            );
        }
        if (!(a > 1e-12*lengthSqr) || lengthSqr <= 0)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": face " << facei << " " << f
                << " is degenerate: area " << a << " (its points coincide"
                << " or are collinear)" << exit(FatalError);
        }
    }

    auto checkT = [&](const scalarField& fld, const string& name)
    {
        forAll(fld, facei)
        {
            const scalar T = fld[facei];
            if (T < Tmin)
            {
                FatalErrorInFunction
                    << "Sheet " << name_ << ": " << name.c_str() << " = "
                    << T << " K of face " << facei << " is below " << Tmin
                    << " K: kelvin expected (a file in degrees Celsius?)"
                    << exit(FatalError);
            }
            if (T > Tmax)
            {
                FatalErrorInFunction
                    << "Sheet " << name_ << ": " << name.c_str() << " = "
                    << T << " K of face " << facei << " is above " << Tmax
                    << " K: not a polymer sheet temperature in kelvin"
                    << exit(FatalError);
            }
        }
    };
    checkT(T_, "T");
    forAll(Tlayers_, layeri)
    {
        checkT(Tlayers_[layeri], "Tlayers (layer " + Foam::name(layeri) + ")");
    }

    forAll(theta_, facei)
    {
        if (theta_[facei] < 0)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": theta = " << theta_[facei]
                << " of face " << facei << " is negative (the Nakamura"
                << " integral is >= 0)" << exit(FatalError);
        }
    }
    forAll(X_, facei)
    {
        if (X_[facei] < 0 || X_[facei] > 1)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": X = " << X_[facei]
                << " of face " << facei << " is outside [0, 1] (relative"
                << " crystallinity)" << exit(FatalError);
        }
    }

    forAll(A_, facei)
    {
        const symmTensor& A = A_[facei];
        const scalar trA = tr(A);
        if (mag(trA - 1) > tensorTolerance)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": fibre orientation A of face "
                << facei << " has trace " << trA << " (1 expected within "
                << tensorTolerance << "): A = " << A << exit(FatalError);
        }
        // Ascending; Foam::eigenValues can fail on repeated ones
        const vector lambda = fibreOrientationModel::principalValues(A);
        if (cmptMin(lambda) < -tensorTolerance)
        {
            FatalErrorInFunction
                << "Sheet " << name_ << ": fibre orientation A of face "
                << facei << " is not positive semi-definite: eigenvalues "
                << lambda << " (>= -" << tensorTolerance << " expected):"
                << " A = " << A << exit(FatalError);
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
