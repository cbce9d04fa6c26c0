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
    Foam::sheetNodes

Description
    The nodes of the sheet (the points of the faMesh patch) across the
    processors of a decomposed case (issue 16).

    A node on a processor boundary has a copy on every processor whose
    faces touch it; the faMesh points are polyMesh points, so that the
    copies are the coupled points of the volume mesh (globalMeshData).
    Each node has one global number (globalMeshData::mergePoints: the
    nodes counted by this processor first, numbered in their local
    order, processor after processor) and one counting copy, so that
    sums over the nodes (energies, norms) count a shared node once.

    - sync: combine the copies of each node (e.g. plusEqOp on the nodal
      forces of the elements of each processor), so that every copy holds
      the same value;
    - counted: the copy of each node that sums count;
    - gather: the values of the counted copies on the master, in the
      global order (the whole sheet);
    - globalFaces: the faces with the global node labels.

    Serial: every node is counted, its global number is its local one and
    the operations are the identity (no arithmetic: a serial run is
    unchanged).

SourceFiles
    sheetNodes.C
    sheetNodesTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef sheetNodes_H
#define sheetNodes_H

#include "polyMesh.H"
#include "globalIndex.H"
#include "faceList.H"
#include "Field.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sheetNodes Declaration
\*---------------------------------------------------------------------------*/

class sheetNodes
{
    // Private Data

        //- The volume mesh
        const polyMesh& mesh_;

        //- Mesh point of each node
        const labelList meshPoints_;

        //- Global numbering of the nodes (each counted once)
        autoPtr<globalIndex> globalNumbering_;

        //- Global number of each local node
        labelList globalNode_;

        //- Is the local copy of each node the counted one?
        boolList counted_;

        //- Local labels of the counted nodes, in their global order
        labelList countedNodes_;


public:

    // Constructors

        //- From the volume mesh and the mesh points of the faMesh patch
        //  (with its map from mesh points to nodes)
        sheetNodes
        (
            const polyMesh& mesh,
            const labelList& meshPoints,
            const Map<label>& meshPointMap
        );

        //- No copy
        sheetNodes(const sheetNodes&) = delete;
        void operator=(const sheetNodes&) = delete;


    // Member Functions

        //- Is the run decomposed?
        static bool parallel()
        {
            return Pstream::parRun();
        }

        //- Number of local nodes (copies included)
        label size() const
        {
            return meshPoints_.size();
        }

        //- Number of nodes of the whole sheet
        label nGlobal() const
        {
            return globalNumbering_->size();
        }

        //- Global number of each local node
        const labelList& globalNode() const
        {
            return globalNode_;
        }

        //- Is this copy of node i the counted one?
        bool counted(const label i) const
        {
            return counted_[i];
        }

        //- The counted copies
        const boolList& counted() const
        {
            return counted_;
        }

        //- Combine the copies of every node with cop (plusEqOp: the sum of
        //  the processors' parts; all copies then hold the same value)
        template<class T, class CombineOp>
        void sync
        (
            UList<T>& values,
            const CombineOp& cop,
            const T& nullValue
        ) const;

        //- The sum of the processors' parts of each node
        template<class T>
        void sum(UList<T>& values) const;

        //- The node values of the whole sheet on the master, in the global
        //  order (from the counted copies); empty elsewhere
        template<class T>
        List<T> gather(const UList<T>& values) const;

        //- The values of the counted copies of the whole sheet on every
        //  processor, in the global order
        template<class T>
        List<T> allGather(const UList<T>& values) const;

        //- Faces of the local nodes relabelled to global nodes
        faceList globalFaces(const faceList& localFaces) const;

        //- The local lists of every processor concatenated on the master,
        //  in processor order (e.g. face values with globalFaces); empty
        //  elsewhere
        template<class T>
        static List<T> gatherList(const UList<T>& values);

        //- gatherList of a field
        template<class T>
        static Field<T> gatherField(const UList<T>& values)
        {
            return Field<T>(gatherList(values));
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sheetNodesTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
