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

#include "BiCGSTAB.H"
#include "addToRunTimeSelectionTable.H"

#include "coefficients.H"

#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{
    defineTypeNameAndDebug(BiCGSTAB, 0);
    addToRunTimeSelectionTable(sparseSolver, BiCGSTAB, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseSolvers::BiCGSTAB::BiCGSTAB(const dictionary& dict)
:
    sparseSolver(dict),
    tolerance_(1e-12),
    maxIterations_(0),
    ilut_(true),
    reuse_(1),
    ilu_(),
    diag_(),
    rows_(-1),
    nonZeros_(-1),
    age_(0),
    firstIterations_(0),
    nSolves_(0),
    nFactorisations_(0),
    nAnalyses_(0),
    nIterationsTotal_(0)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);
    tolerance_ = formFlow::readPositiveCoeff(coeffs, "tolerance", 1e-12);
    maxIterations_ = formFlow::readCount(coeffs, "maxIterations", 0, 0);

    const word precond
    (
        formFlow::readEntry<word>(coeffs, "preconditioner", "ILUT")
    );
    if (precond == "ILUT")
    {
        ilut_ = true;
    }
    else if (precond == "diagonal")
    {
        ilut_ = false;
    }
    else
    {
        formFlow::badCoeff
        (
            coeffs, "preconditioner",
            "must be ILUT or diagonal, found " + precond
        );
    }
    if (ilut_)
    {
        // Eigen's defaults
        ilu_.setFillfactor
        (
            formFlow::readCount(coeffs, "fillFactor", 10, 1)
        );
        ilu_.setDroptol
        (
            formFlow::readNonNegativeCoeff(coeffs, "dropTolerance", 1e-12)
        );
        reuse_ = formFlow::readCount(coeffs, "reusePreconditioner", 1, 1);
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::sparseSolvers::BiCGSTAB::~BiCGSTAB()
{
    if (nSolves_)
    {
        Info<< "BiCGSTAB: " << nSolves_ << " solves, " << nIterationsTotal_
            << " iterations, " << nFactorisations_
            << " preconditioner factorisations";
        if (ilut_)
        {
            Info<< " (" << nAnalyses_ << " orderings)";
        }
        Info<< endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sparseSolvers::BiCGSTAB::iterate
(
    const matrix& K,
    const column& b,
    column& x,
    label& iters
) const
{
    Eigen::Index it = (maxIterations_ > 0 ? maxIterations_ : 2*K.cols());
    double err = tolerance_;
    x.setZero(K.cols());
    const bool ok =
        ilut_
      ? Eigen::internal::bicgstab(K, b, x, ilu_, it, err)
      : Eigen::internal::bicgstab(K, b, x, diag_, it, err);
    iters = label(it);
    return ok && err <= tolerance_ && x.allFinite();
}


bool Foam::sparseSolvers::BiCGSTAB::analysedPattern(const matrix& K) const
{
    if
    (
        !K.isCompressed()
     || analysedOuter_.size() != std::size_t(K.cols() + 1)
     || analysedInner_.size() != std::size_t(K.nonZeros())
    )
    {
        return false;
    }
    return
        std::equal
        (
            analysedOuter_.begin(), analysedOuter_.end(), K.outerIndexPtr()
        )
     && std::equal
        (
            analysedInner_.begin(), analysedInner_.end(), K.innerIndexPtr()
        );
}


bool Foam::sparseSolvers::BiCGSTAB::solve
(
    const matrix& K,
    const column& b,
    column& x
)
{
    ++nSolves_;

    // The preconditioner of this tangent, unless the last one is reused
    const bool samePattern =
        (K.rows() == rows_ && K.nonZeros() == nonZeros_);
    bool fresh = false;
    if (!samePattern || age_ >= reuse_)
    {
        rows_ = K.rows();
        nonZeros_ = K.nonZeros();
        if (ilut_)
        {
            // The fill-reducing ordering (AMD on the pattern of K + K^T)
            // again only for a new pattern: the tangent's pattern is
            // fixed while the dofs are (sheetTangentPattern)
            if (!analysedPattern(K))
            {
                ilu_.analyzePattern(K);
                analysedOuter_.assign
                (
                    K.outerIndexPtr(), K.outerIndexPtr() + K.cols() + 1
                );
                analysedInner_.assign
                (
                    K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros()
                );
                ++nAnalyses_;
            }
            ilu_.factorize(K);
            if (ilu_.info() != Eigen::Success)
            {
                rows_ = -1;
                return false;
            }
        }
        else
        {
            diag_.compute(K);
        }
        ++nFactorisations_;
        age_ = 0;
        fresh = true;
    }
    ++age_;

    label iters = 0;
    bool ok = iterate(K, b, x, iters);
    nIterationsTotal_ += iters;

    if (fresh)
    {
        firstIterations_ = iters;
    }
    else if (!ok || iters > 2*max(firstIterations_, label(1)))
    {
        // The reused preconditioner no longer fits this tangent
        age_ = reuse_;
        rows_ = -1;
        if (!ok)
        {
            return solve(K, b, x);
        }
    }

    return ok;
}


// ************************************************************************* //
