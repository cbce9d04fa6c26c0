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
    Foam::sheetRefinement

Description
    Adaptive refinement of the membrane sheet (Dong et al. section 2.6): a face
    is split into 4 when the angle between its current normal and the
    normal of a neighbour (a face sharing an edge) exceeds maxAngle and
    its level is below maxLevel.  Sub-dictionary refinement of
    membraneProperties (refinement is off when it is absent):

    \verbatim
        refinement
        {
            maxAngle        7;      // [degree], default 7
            maxLevel        2;      // LEVMAX, default 2
            checkInterval   0.01;   // [s] least time between checks,
                                    // default 0 (membraneFormingFoam
                                    // checks at its write times)
        }
    \endverbatim

    Splitting (the faMesh does not refine in place: the sheet is rebuilt
    by the utility refineSheet at a refinement event, see its
    description): a quad is split into 4 quads through its edge
    mid-points and its centre, a triangle into 4 triangles through its
    edge mid-points.  The new nodes are the mid-points of the reference
    and of the current edges (the centre the mean of the corners), so
    that they lie on the chords of the deformed surface.  A face keeps
    at most one mid-edge node per edge (2:1 balance: a marked face first
    refines its coarser neighbours); an unrefined neighbour of a split
    face keeps the mid-edge node in its vertex list and becomes a
    polygon, ordered from a mid-edge node so that membraneSheet's fan
    from the first point has no degenerate triangle.  A face with three
    or more mid-edge nodes is split as well.  Children keep the parent's
    reference thickness; their reference areas add up to the parent's
    (exactly for a plane parallelogram), so that the sheet volume
    sum(h0 A0) is kept.

    The mapping is linear: every new node is a weighted mean of the nodes
    before refinement (nodeWeights), every new face has a parent face.

SourceFiles
    sheetRefinement.C

\*---------------------------------------------------------------------------*/

#ifndef sheetRefinement_H
#define sheetRefinement_H

#include "dictionary.H"
#include "faceList.H"
#include "DynamicList.H"
#include "pointField.H"
#include "boolList.H"
#include "Tuple2.H"
#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sheetRefinement Declaration
\*---------------------------------------------------------------------------*/

class sheetRefinement
{
public:

    // Public Data Types

        //- Weights of a new node on the old nodes
        typedef List<Tuple2<label, scalar>> nodeWeightList;


private:

    // Private Data

        //- Largest angle between the normals of neighbouring faces [rad]
        scalar maxAngle_;

        //- Largest refinement level
        label maxLevel_;

        //- Time between checks [s]
        scalar checkInterval_;


    // Private Member Functions

        //- Is the vertex k of face f a mid-edge node (its reference
        //  position the mid-point of its two neighbours')?
        static bool isMidNode
        (
            const face& f,
            const label k,
            const pointField& X0
        );

        //- The corners of face f (the vertices that are not mid-edge
        //  nodes on the reference points X0) and, per logical edge
        //  (corner k to corner k + 1), its mid-edge node (-1: none)
        static void faceCorners
        (
            const face& f,
            const pointField& X0,
            DynamicList<label>& corners,
            DynamicList<label>& mids
        );

        //- One pass: split the marked faces of the lowest marked level
        //  (marks of finer faces are carried over to newMarked)
        static void splitLowestLevel
        (
            const pointField& X0,
            const faceList& faces,
            const labelList& level,
            const boolList& marked,
            faceList& newFaces,
            labelList& newLevel,
            boolList& newMarked,
            labelList& faceParent,
            List<nodeWeightList>& nodeWeights
        );


public:

    //- Runtime type information
    ClassName("sheetRefinement");


    // Constructors

        //- Construct from the refinement sub-dictionary
        explicit sheetRefinement(const dictionary& dict);

        //- The refinement of membraneProperties (null when the
        //  sub-dictionary refinement is absent)
        static autoPtr<sheetRefinement> New(const dictionary& properties);


    // Member Functions

        //- Largest angle [rad]
        scalar maxAngle() const
        {
            return maxAngle_;
        }

        //- Largest level
        label maxLevel() const
        {
            return maxLevel_;
        }

        //- Time between checks [s]
        scalar checkInterval() const
        {
            return checkInterval_;
        }

        //- The faces sharing an edge with each face
        static labelListList faceNeighbours(const faceList& faces);

        //- The refinement level of every face of the sheet mesh
        //  (faMesh/faceLevel of its faces instance, written by
        //  refineSheet; all 0 when absent)
        static labelList readFaceLevels(const polyMesh& mesh, label nFaces);

        //- The reference points of the sheet mesh: polyMesh/points0 of
        //  its faces instance (a sheet refined by refineSheet), else the
        //  points of constant/polyMesh
        static tmp<pointField> readReferencePoints(const polyMesh& mesh);

        //- Unit normals of the faces at the positions x
        static tmp<vectorField> faceNormals
        (
            const pointField& x,
            const faceList& faces
        );

        //- Largest angle [rad] between the normal of each face and those
        //  of the faces sharing an edge with it (faceFaces)
        static tmp<scalarField> neighbourAngles
        (
            const pointField& x,
            const faceList& faces,
            const labelListList& faceFaces
        );

        //- Faces to split: angle to a neighbour above maxAngle, level
        //  below maxLevel
        boolList markFaces
        (
            const pointField& x,
            const faceList& faces,
            const labelListList& faceFaces,
            const labelList& level
        ) const;

        //- Split the marked faces (extended by the 2:1 balance and by the
        //  faces left with three or more mid-edge nodes) on the sheet of
        //  reference points X0: the new faces with their level and parent
        //  face, the weights of every new node on the old ones (an old
        //  node keeps itself).  Returns the number of faces split
        label refine
        (
            const pointField& X0,
            const faceList& faces,
            const labelList& level,
            const boolList& marked,
            faceList& newFaces,
            labelList& newLevel,
            labelList& faceParent,
            List<nodeWeightList>& nodeWeights
        ) const;

        //- Map a node field with the weights of refine
        template<class Type>
        static tmp<Field<Type>> mapNodes
        (
            const UList<Type>& values,
            const List<nodeWeightList>& nodeWeights
        );

        //- Map a face list: children inherit their parent's value
        template<class Type>
        static List<Type> mapFaces
        (
            const UList<Type>& values,
            const labelList& faceParent
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sheetRefinementTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
