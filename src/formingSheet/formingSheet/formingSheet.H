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
    Foam::formingSheet

Description
    A formed sheet in the neutral exchange format of formFlowFoam: the
    deformed mid-surface (points and polygonal faces) and per-face fields.

    Fields (per face, i.e. legacy VTK CELL_DATA):
    - h       [m]  thickness (required, > 0)
    - T       [K]  mid-surface temperature (optional)
    - theta   [-]  Nakamura integral, X = 1 - exp(-theta^n) (optional)
    - X       [-]  relative crystallinity (optional; converted to theta
                   with the card's Avrami n by the user when theta is absent)
    - A       [-]  second-order fibre orientation tensor (optional)
    - Emolten [-]  Green-Lagrange strain in the molten state (optional)
    - Tlayers [K]  N temperatures at N equally spaced points across the
                   thickness, from -h/2 (the -n side) to +h/2 (+n side),
                   n the face normal from the polygon's point order
                   (optional, N >= 2)

    The file is legacy VTK ASCII POLYDATA (versions 4.2 and 5.1 are read,
    4.2 is written); see src/formingSheet/README.md for the format.

SourceFiles
    formingSheet.C
    formingSheetIO.C

\*---------------------------------------------------------------------------*/

#ifndef formingSheet_H
#define formingSheet_H

#include "pointField.H"
#include "faceList.H"
#include "instantList.H"
#include "scalarField.H"
#include "symmTensorField.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class formingSheet Declaration
\*---------------------------------------------------------------------------*/

class formingSheet
{
    // Private Data

        //- The file last read or written (for messages)
        fileName name_;

        //- Mid-surface points [m]
        pointField points_;

        //- Faces (polygons of at least three points)
        faceList faces_;

        //- Thickness per face [m] (empty until set)
        scalarField h_;

        //- Temperature per face [K] (empty when absent)
        scalarField T_;

        //- Nakamura integral per face [-] (empty when absent)
        scalarField theta_;

        //- Relative crystallinity per face [-] (empty when absent)
        scalarField X_;

        //- Fibre orientation per face [-] (empty when absent)
        symmTensorField A_;

        //- Molten-state Green-Lagrange strain per face [-] (empty when absent)
        symmTensorField Emolten_;

        //- Through-thickness temperatures [K]: Tlayers_[layer][face]
        //  (empty when absent)
        List<scalarField> Tlayers_;


    // Private Member Functions

        //- Check a per-face field has one value per face
        void checkSize(const word& name, const label size) const;

        //- Stop unless the sheet has faces, finite points and fields and
        //  a positive thickness
        void check() const;

        //- Stop unless every face has an area (read files) and every
        //  field is in its physical range: theta >= 0, 0 <= X <= 1, T and
        //  Tlayers in [Tmin, Tmax], A unit-trace and positive
        //  semi-definite within tensorTolerance
        void checkRanges() const;


public:

    //- Runtime type information
    ClassName("formingSheet");

    // Static Data

        //- Tolerance of the tensor checks of a read sheet: |tr(A) - 1|,
        //  -(smallest eigenvalue of A), and the asymmetry of 9-component
        //  tensors relative to max(1, |T|) (1e-3)
        static const scalar tensorTolerance;

        //- Plausible sheet temperatures of a read sheet [K] (200, 1000):
        //  below 200 K is most likely a file in degrees Celsius
        static const scalar Tmin;
        static const scalar Tmax;


    // Constructors

        //- Construct empty
        formingSheet();

        //- Construct from the mid-surface, no fields yet
        formingSheet(const pointField& midSurfacePoints, const faceList& faces);

        //- Construct by reading a sheet file
        explicit formingSheet(const fileName& file);


    // Member Functions

        // Access

            //- The file last read or written
            const fileName& name() const
            {
                return name_;
            }

            //- Mid-surface points [m]
            const pointField& points() const
            {
                return points_;
            }

            //- Faces
            const faceList& faces() const
            {
                return faces_;
            }

            //- Number of faces
            label size() const
            {
                return faces_.size();
            }

            //- Thickness [m]
            const scalarField& h() const
            {
                return h_;
            }

            //- Does the sheet have a temperature field?
            bool hasT() const
            {
                return T_.size() && T_.size() == faces_.size();
            }

            //- Does the sheet have a Nakamura integral field?
            bool hasTheta() const
            {
                return theta_.size() && theta_.size() == faces_.size();
            }

            //- Does the sheet have a crystallinity field?
            bool hasX() const
            {
                return X_.size() && X_.size() == faces_.size();
            }

            //- Does the sheet have a fibre orientation field?
            bool hasA() const
            {
                return A_.size() && A_.size() == faces_.size();
            }

            //- Does the sheet have a molten-state strain field?
            bool hasEmolten() const
            {
                return Emolten_.size() && Emolten_.size() == faces_.size();
            }

            //- Does the sheet have through-thickness temperatures (two
            //  layers or more)?
            bool hasTlayers() const
            {
                return Tlayers_.size() >= 2;
            }

            //- Temperature [K]
            const scalarField& T() const
            {
                return T_;
            }

            //- Nakamura integral [-]
            const scalarField& theta() const
            {
                return theta_;
            }

            //- Relative crystallinity [-]
            const scalarField& X() const
            {
                return X_;
            }

            //- Fibre orientation tensor [-]
            const symmTensorField& A() const
            {
                return A_;
            }

            //- Molten-state Green-Lagrange strain [-]
            const symmTensorField& Emolten() const
            {
                return Emolten_;
            }

            //- Through-thickness temperatures [K], [layer][face]
            const List<scalarField>& Tlayers() const
            {
                return Tlayers_;
            }


        // Edit

            //- Set a scalar field by name: h, T, theta or X
            void setField(const word& name, const scalarField& values);

            //- Set a symmetric tensor field by name: A or Emolten
            void setField(const word& name, const symmTensorField& values);

            //- Set the through-thickness temperatures, [layer][face]
            void setTlayers(const List<scalarField>& layers);

            //- Replace theta by the Nakamura integral of X for Avrami
            //  index n: theta = (-ln(1 - X))^(1/n)
            void setThetaFromX(const scalar n);


        // Geometry

            //- Face areas [m2]
            scalarField faceAreas() const;

            //- Unit face normals (from the polygon's point order)
            vectorField faceNormals() const;

            //- Face centres [m]
            pointField faceCentres() const;

            //- Volume of the thick sheet sum(h*area) [m3]
            scalar volume() const;


        // The sheet file of a forming case

            //- Where a forming case keeps the sheet of a time:
            //  <case>/postProcessing/sheet/<time>/sheet.vtk (outside the time
            //  directories, so that field readers such as foamToVTK do not
            //  take it for a field)
            static fileName casePath
            (
                const fileName& caseDir,
                const word& timeName
            );

            //- The sheet file of a time as found: casePath, else the
            //  <case>/<time>/sheet.vtk of earlier versions; null if neither
            static fileName findInCase
            (
                const fileName& caseDir,
                const word& timeName
            );

            //- The times of a forming case that have a sheet file, ascending
            static instantList caseTimes(const fileName& caseDir);


        // Input/output

            //- Read a legacy VTK ASCII POLYDATA sheet file
            void read(const fileName& file);

            //- Write a legacy VTK ASCII POLYDATA sheet file (version 4.2),
            //  making its directory
            void write(const fileName& file) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
