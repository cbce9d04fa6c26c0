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
    Foam::sheetDofs

Description
    The unknowns (dofs) of an implicit step of the sheet across the
    processors of a decomposed case (issue 16): a global numbering over
    the dofs of the nodes each processor counts (sheetNodes), the copies
    of a shared node taking the numbers of its counted copy.

    Each processor assembles the tangent of its own elements; the
    triplets, relabelled to the global dofs, and the residual of the
    counted dofs are gathered on the master, which solves the whole
    system with the scheme's sparse solver (a serial linear solve); the
    correction is sent back to every copy.  Norms are sums over the
    counted dofs of all processors.

    Serial: the local numbering, and every operation a copy (no
    arithmetic: a serial run is unchanged).

SourceFiles
    sheetDofs.C

\*---------------------------------------------------------------------------*/

#ifndef sheetDofs_H
#define sheetDofs_H

#include "sheetNodes.H"
#include "sparseSolver.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sheetDofs Declaration
\*---------------------------------------------------------------------------*/

class sheetDofs
{
    // Private Data

        //- The nodes across the processors
        const sheetNodes& nodes_;

        //- First local dof and number of dofs of every node
        labelList dof0_;
        labelList nFree_;

        //- Global dof of each local dof
        labelList globalDof_;

        //- Is each local dof counted here (its node's counted copy)?
        boolList countedDof_;

        //- Number of dofs of the system that is solved
        label nSystem_;


public:

    //- The sparse matrix and vector types of the solvers
    typedef sparseSolver::matrix matrix;
    typedef sparseSolver::column column;
    typedef Eigen::Triplet<double> triplet;


    // Constructors

        //- From the nodes of the sheet
        explicit sheetDofs(const sheetNodes& nodes);


    // Member Functions

        //- Number the dofs: dof0 the first local dof of every node (-1:
        //  none), nFree its number of dofs, nDof the local total
        void number
        (
            const labelList& dof0,
            const labelList& nFree,
            const label nDof
        );

        //- Size of the system that is solved (serial: the local dofs)
        label size() const
        {
            return nSystem_;
        }

        //- Does this processor solve the system (the master)?
        static bool solving()
        {
            return Pstream::master();
        }

        //- The 2-norm of a vector on the local dofs over all the dofs
        scalar norm(const column& r) const;

        //- The largest magnitude of a vector on the local dofs over all
        //  the dofs
        scalar maxNorm(const column& r) const;

        //- A vector on the local dofs as one on the system's dofs on the
        //  master (from the counted copies; empty elsewhere)
        column gather(const column& local) const;

        //- A vector on the system's dofs (master) on the local dofs of
        //  every processor
        column scatter(const column& system) const;

        //- The triplets of this processor's elements relabelled to the
        //  system's dofs and gathered on the master (empty elsewhere)
        void gather(std::vector<triplet>& triplets) const;

        //- Sum the processors' parts of a diagonal on the local dofs
        //  (e.g. the diagonal of the tangent from the triplets)
        void sumDiagonal(scalarField& diag) const;

        //- The master's value on every processor
        template<class T>
        static void broadcast(T& value)
        {
            if (Pstream::parRun())
            {
                Pstream::scatter(value);
            }
        }

        //- A change count of every processor's contact (-1: failed, else
        //  the number of changes) combined: -1 if any failed, else the
        //  largest
        static label combineChanges(const label changed);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
