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
    Foam::rigidTool

Description
    A rigid forming tool (mould, plug, press die) from a triangulated
    surface constant/triSurface/<file>, fixed or moving with a rigid
    translation d(t) (any Function1<vector>, e.g. a table), with the
    contact law of the sheet on it.

    The surface normals must point out of the tool, towards the sheet (the
    usual outward orientation of a closed STL; for an open surface, the
    side facing the sheet).  A point x within searchDistance of the
    surface is inside the tool when (x - x_s).n < 0, with x_s the nearest
    surface point and n the normal of its triangle.

    The contact law (entry contactLaw: perfectStick, Coulomb,
    frictionless; see contactLaw) is applied by toolContact to a node
    that ends a step inside (or on) a tool.
    The position is then made consistent with the corrected velocity,
    x = x_old + dt v, and put on the tool's tangent plane if still inside.
    On the rim of an open surface (nearest point on a boundary edge) a
    point is beside the tool, not in contact; at interior edges and
    vertices the side comes from triSurfaceTools::surfaceSide and the
    normal is along the line to the nearest point.

    \verbatim
    tools
    {
        mould
        {
            file            mould.stl;      // in constant/triSurface
            contactLaw      Coulomb;        // perfectStick|Coulomb|frictionless
            frictionCoeff   0.3;            // Coulomb only [-]
            searchDistance  0.01;           // [m], default 0.1 x box size
            displacement    table ((0 (0 0 0)) (1 (0 0 0.05)));  // [m]
            heatTransferCoeff 1000;         // [W/(m^2 K)], default 0
            T               423.15;         // tool temperature [K]
        }
    }
    \endverbatim

SourceFiles
    rigidTool.C

\*---------------------------------------------------------------------------*/

#ifndef rigidTool_H
#define rigidTool_H

#include "triSurface.H"
#include "triSurfaceSearch.H"
#include "Function1.H"
#include "contactLaw.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class rigidTool Declaration
\*---------------------------------------------------------------------------*/

class rigidTool
{
    // Private Data

        //- Name of the tool (its sub-dictionary of tools)
        word name_;

        //- The surface, in its initial position
        triSurface surface_;

        //- Search engine on the surface
        triSurfaceSearch search_;

        //- Rigid displacement vs time [m]; null: fixed tool
        autoPtr<Function1<vector>> displacement_;

        //- Contact law of the sheet on the tool
        autoPtr<contactLaw> law_;

        //- Largest distance searched for contact [m]
        scalar searchDistance_;

        //- Heat-transfer coefficient of the contact [W/(m^2 K)]
        scalar heatTransferCoeff_;

        //- Tool temperature [K]
        scalar T_;

        //- Is the surface open (rim edges; one-sided contact)?
        bool open_;


    // Private Member Functions

        //- Check the entries of the tool's sub-dictionary (an unknown
        //  one, a typo such as frictoin, is an error); returns name
        static word checkedName(const word& name, const dictionary& dict);

        //- Check the STL file before it is read: an ASCII file complete
        //  (every facet whole, the closing endsolid), a binary one of the
        //  size its triangle count declares, not empty; returns file
        static fileName checkedFile
        (
            const fileName& file,
            const dictionary& dict
        );

        //- Check the read surface: finite points, no degenerate
        //  triangle, a manifold with consistent normals (every interior
        //  edge used by two triangles in opposite directions); open
        //  (rim edges) unless entry closed is true
        void checkSurface(const dictionary& dict, const fileName& file);


public:

    // Constructors

        //- Construct from the tool's name and sub-dictionary
        rigidTool
        (
            const word& name,
            const dictionary& dict,
            const Time& runTime
        );

        //- No copy construct
        rigidTool(const rigidTool&) = delete;

        //- No copy assignment
        void operator=(const rigidTool&) = delete;


    // Member Functions

        //- Name
        const word& name() const
        {
            return name_;
        }

        //- Contact law of the sheet on the tool
        const contactLaw& law() const
        {
            return *law_;
        }

        //- Heat-transfer coefficient of the contact [W/(m^2 K)]
        scalar heatTransferCoeff() const
        {
            return heatTransferCoeff_;
        }

        //- Tool temperature [K]
        scalar T() const
        {
            return T_;
        }

        //- Rigid displacement at time t [m]
        vector displacement(const scalar t) const;

        //- Largest distance searched for contact [m]
        scalar searchDistance() const
        {
            return searchDistance_;
        }

        //- Nearest surface point xs and its outward unit normal n of the
        //  tool at time t, for x within searchDistance; false otherwise
        bool nearest
        (
            const point& x,
            const scalar t,
            point& xs,
            vector& n
        ) const;

        //- As nearest, and a lower bound of the distance of x outside
        //  the surface [m] (0 inside, searchDistance when not found):
        //  the distance is 1-Lipschitz in x, so that a point moved by
        //  less than it cannot have reached the surface
        bool nearest
        (
            const point& x,
            const scalar t,
            point& xs,
            vector& n,
            scalar& distance
        ) const;

        //- Is x deeper than tol inside the tool at time t (within
        //  searchDistance)?
        bool inside(const point& x, const scalar t, const scalar tol) const;

        //- Is the surface open (rim edges)?  Contact is then one-sided
        bool open() const
        {
            return open_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
