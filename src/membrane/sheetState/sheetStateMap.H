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
    Foam::sheetStateMap

Description
    The map of a refinement event from the old sheet to the refined one,
    as the owners of the restart state (see sheetState) need it: the
    parent of every new face, the weights of every new node on the old
    nodes (in the numbering of sheetRefinement::refine) and the order of
    the local points of the refined faMesh.

    Node values are weighted and put in the local order of the refined
    faMesh; face values are inherited by the children.

SourceFiles
    sheetStateMapTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef sheetStateMap_H
#define sheetStateMap_H

#include "sheetRefinement.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sheetStateMap Declaration
\*---------------------------------------------------------------------------*/

class sheetStateMap
{
    // Private Data

        //- Number of nodes and faces before the event
        const label nOldNodes_;
        const label nOldFaces_;

        //- Parent (old face) of every new face
        const labelList& faceParent_;

        //- Weights of every new node on the old nodes (refine numbering)
        const List<sheetRefinement::nodeWeightList>& weights_;

        //- Refine numbering of every local point of the refined faMesh
        const labelList& newMeshPoints_;


public:

    // Constructors

        //- Construct from the sizes before the event and the references
        //  to the maps (kept, not copied)
        sheetStateMap
        (
            const label nOldNodes,
            const label nOldFaces,
            const labelList& faceParent,
            const List<sheetRefinement::nodeWeightList>& weights,
            const labelList& newMeshPoints
        )
        :
            nOldNodes_(nOldNodes),
            nOldFaces_(nOldFaces),
            faceParent_(faceParent),
            weights_(weights),
            newMeshPoints_(newMeshPoints)
        {}


    // Member Functions

        label nOldNodes() const
        {
            return nOldNodes_;
        }

        label nOldFaces() const
        {
            return nOldFaces_;
        }

        label nNewNodes() const
        {
            return weights_.size();
        }

        label nNewFaces() const
        {
            return faceParent_.size();
        }

        //- Weights of every new node on the old ones (refine numbering)
        const List<sheetRefinement::nodeWeightList>& weights() const
        {
            return weights_;
        }

        //- Values in the refine numbering put in the local order of the
        //  refined faMesh
        template<class Type>
        List<Type> localOrder(const UList<Type>& values) const;

        //- Node values: weighted by the refinement, in the local order
        template<class Type>
        List<Type> mapNodes(const UList<Type>& old) const;

        //- Face values (blocks of size/nOldFaces entries per face):
        //  children inherit their parent's
        template<class Type>
        List<Type> mapFaces(const UList<Type>& old) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sheetStateMapTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
