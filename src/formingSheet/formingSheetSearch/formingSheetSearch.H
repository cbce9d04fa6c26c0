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
    Foam::formingSheetSearch

Description
    Nearest-point queries on a formingSheet, for mapping the thick sheet
    onto a volume mesh.

    The polygons are fan-triangulated (from each polygon's first point, so
    polygons are assumed convex) into a triSurface searched with an
    indexedOctree (triSurfaceSearch).  locate() finds the nearest point q of
    the mid-surface to a point p and the signed thickness coordinate zeta
    of p: zeta = (p - q).n when p - q lies along the triangle normal n, and
    +-|p - q| when q is on an interior edge or point (the outer side of a
    bend).  When q is on the sheet's boundary and p - q is not along the
    normal, p lies beyond the sheet's cut edge: not on the sheet.

    Field values at q are either the face values (interpolation faceValue)
    or linear in each triangle (interpolation linear, the default) from
    point values that are the area-weighted averages of the face values
    around each point; the thickness h is always the face value, so that
    the thick sheet's volume is sum(h*area).  The temperature comes from
    Tlayers at zeta (linear between layers, clamped to the faces) when the
    sheet has them, else from T.

SourceFiles
    formingSheetSearch.C

\*---------------------------------------------------------------------------*/

#ifndef formingSheetSearch_H
#define formingSheetSearch_H

#include "formingSheet.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"
#include "edgeHashes.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class formingSheetSearch Declaration
\*---------------------------------------------------------------------------*/

class formingSheetSearch
{
public:

    //- A located point: where a query point sits relative to the sheet
    struct location
    {
        //- Triangle of the triangulated sheet
        label tri;

        //- Sheet face of that triangle
        label face;

        //- Nearest mid-surface point [m]
        point nearest;

        //- Unit normal of the triangle
        vector normal;

        //- Barycentric weights of nearest in the triangle
        scalar w[3];

        //- Signed thickness coordinate of the query point [m]
        scalar zeta;

        //- Thickness at nearest [m]
        scalar h;
    };


private:

    // Private Data

        //- The sheet
        const formingSheet& sheet_;

        //- Linear interpolation of the fields (else face values)
        const bool linear_;

        //- The triangulated mid-surface
        triSurface surface_;

        //- Sheet face of each triangle
        labelList triToFace_;

        //- Unit normal of each triangle
        vectorField triNormals_;

        //- Polygon edges used by one face only (the sheet's cut edges)
        edgeHashSet boundaryEdges_;

        //- Points on the sheet's cut edges
        boolList boundaryPoints_;

        //- Octree search of surface_
        autoPtr<triSurfaceSearch> searchPtr_;

        //- Largest thickness [m]
        scalar hMax_;

        //- Point values of the fields (linear interpolation)
        scalarField pointT_;
        scalarField pointTheta_;
        symmTensorField pointA_;
        symmTensorField pointEmolten_;
        List<scalarField> pointTlayers_;


    // Private Member Functions

        //- Area-weighted point averages of face values
        template<class Type>
        tmp<Field<Type>> pointAverage(const Field<Type>& faceValues) const;

        //- Interpolate at a location from point or face values
        template<class Type>
        Type interpolate
        (
            const location& loc,
            const Field<Type>& faceValues,
            const Field<Type>& pointValues
        ) const;


public:

    // Constructors

        //- Construct from a sheet (held by reference) and the choice of
        //  linear (true) or face-value (false) field interpolation
        formingSheetSearch(const formingSheet& sheet, const bool linear);

        //- No copy construct
        formingSheetSearch(const formingSheetSearch&) = delete;

        //- No copy assignment
        void operator=(const formingSheetSearch&) = delete;


    // Member Functions

        //- The sheet
        const formingSheet& sheet() const
        {
            return sheet_;
        }

        //- The largest thickness [m]
        scalar hMax() const
        {
            return hMax_;
        }

        //- Is any mid-surface point within distance [m] of p?
        bool near(const point& p, const scalar distance) const;

        //- Locate p: false when no mid-surface point lies within
        //  searchDistance [m] of p, or when p lies beyond a cut edge
        bool locate
        (
            const point& p,
            const scalar searchDistance,
            location& loc
        ) const;

        //- Temperature at the located point [K] (Tlayers at zeta when
        //  present, else T); the sheet must have one of them
        scalar T(const location& loc) const;

        //- Nakamura integral at the located point [-]
        scalar theta(const location& loc) const;

        //- Fibre orientation at the located point [-] (not realised)
        symmTensor A(const location& loc) const;

        //- Molten-state strain at the located point [-]
        symmTensor Emolten(const location& loc) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
