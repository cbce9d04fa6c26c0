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
    Foam::sheetTangentPattern

Description
    The sparsity pattern of the tangent of an implicit step of the sheet
    (sheetIntegrators::newmark, serial runs), filled in place: the tangent
    is assembled into the value array of a compressed sparse matrix at
    positions fixed by the pattern, without triplets or allocations.

    Two levels:
    - the node graph: the pairs of nodes that share an element block of
      membraneSheet::triangleTangents (the triangles, and the bending
      elements' stencils), every node with itself.  Recorded from the
      blocks of one assembly (record, setGraph) and kept while the sheet's
      triangles are the same (refinement builds it again);
    - the dof pattern: for the dof map (the first dof and the number of
      dofs of every node, the free directions numbered in node order), the
      full nFree(a) x nFree(b) blocks of the node pairs; built again when
      the dof map changes (clamps, the tools' active set).

    The pattern is that of Eigen's setFromTriplets on the blocks of an
    assembly, and every entry sums its contributions in the same order, so
    the tangent is the same to the bit.

SourceFiles
    sheetTangentPattern.C

\*---------------------------------------------------------------------------*/

#ifndef sheetTangentPattern_H
#define sheetTangentPattern_H

#include "labelList.H"
#include "FixedList.H"
#include "DynamicList.H"
#include "scalarField.H"
#include "sparseSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sheetTangentPattern Declaration
\*---------------------------------------------------------------------------*/

class sheetTangentPattern
{
    // Private Data

        //- The triangles the node graph was recorded on
        List<FixedList<label, 3>> triangles_;

        //- The node graph: the neighbours of node i (itself included,
        //  ascending) are nbr_[nbrStart_[i] .. nbrStart_[i+1])
        labelList nbrStart_;
        labelList nbr_;

        //- The element blocks of the recording assembly (node lists)
        DynamicList<label> recordNodes_;
        DynamicList<label> recordStart_;

        //- The dof map of the dof pattern
        labelList dof0_;
        labelList nFree_;

        //- Entries in each column of a node's dofs
        labelList colLen_;

        //- For the graph entry e of (b, a): the offset of node a's rows in
        //  the columns of node b (-1: a without dofs)
        labelList rowOff_;

        //- The tangent: the pattern and its values
        sparseSolver::matrix K_;

        //- Whether the dof pattern is built for the current graph
        bool patternValid_;


public:

    // Constructors

        //- Construct empty (no graph)
        sheetTangentPattern();

        //- No copy construct
        sheetTangentPattern(const sheetTangentPattern&) = delete;

        //- No copy assignment
        void operator=(const sheetTangentPattern&) = delete;


    // Member Functions

        //- Whether the node graph is that of these triangles
        bool hasGraph(const List<FixedList<label, 3>>& triangles) const;

        //- Start recording the element blocks of an assembly
        void startRecording();

        //- Record the nodes of one element block
        void record(const labelUList& nodes);

        //- The node graph of n nodes from the recorded blocks, for these
        //  triangles
        void setGraph
        (
            const label n,
            const List<FixedList<label, 3>>& triangles
        );

        //- Build the dof pattern for the dof map unless it is the last
        //  one (nDof the number of dofs); zero the values
        void setDofs
        (
            const labelUList& dof0,
            const labelUList& nFree,
            const label nDof
        );

        //- The graph entry of the pair (b, a): node a in the neighbours
        //  of b (-1 if none)
        inline label entry(const label b, const label a) const
        {
            for (label e = nbrStart_[b]; e < nbrStart_[b + 1]; ++e)
            {
                if (nbr_[e] == a) return e;
            }
            return -1;
        }

        //- The value of dof (dof0 a, dof0 b) of the pair (b, a): the entry
        //  (row k of a, column l of b) at [k + l*columnStride(b)]; null
        //  where the pair is not in the pattern
        inline scalar* block(const label b, const label a)
        {
            const label e = entry(b, a);
            if (e < 0 || rowOff_[e] < 0) return nullptr;
            return
                K_.valuePtr() + K_.outerIndexPtr()[dof0_[b]] + rowOff_[e];
        }

        //- The distance between the columns of node b in the value array
        inline label columnStride(const label b) const
        {
            return colLen_[b];
        }

        //- The tangent
        sparseSolver::matrix& matrix()
        {
            return K_;
        }

        //- Its diagonal
        void diagonal(scalarField& d) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
