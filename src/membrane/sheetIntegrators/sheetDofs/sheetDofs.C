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

#include "sheetDofs.H"
#include "globalIndex.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetDofs::sheetDofs(const sheetNodes& nodes)
:
    nodes_(nodes),
    dof0_(),
    nFree_(),
    globalDof_(),
    countedDof_(),
    nSystem_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetDofs::number
(
    const labelList& dof0,
    const labelList& nFree,
    const label nDof
)
{
    nSystem_ = nDof;
    if (!sheetNodes::parallel())
    {
        return;
    }
    dof0_ = dof0;
    nFree_ = nFree;

    // The counted copies number their dofs, processor after processor
    label nOwned = 0;
    forAll(dof0, i)
    {
        if (dof0[i] >= 0 && nodes_.counted(i))
        {
            nOwned += nFree[i];
        }
    }
    const globalIndex numbering(nOwned);

    labelList first(dof0.size(), -1);
    label next = numbering.offset(Pstream::myProcNo());
    forAll(dof0, i)
    {
        if (dof0[i] >= 0 && nodes_.counted(i))
        {
            first[i] = next;
            next += nFree[i];
        }
    }
    nodes_.sync(first, maxEqOp<label>(), label(-1));

    globalDof_.setSize(nDof, -1);
    countedDof_.setSize(nDof, false);
    label nBad = 0;
    forAll(dof0, i)
    {
        if ((dof0[i] >= 0) != (first[i] >= 0))
        {
            // The copies of a node disagree on its contact state
            ++nBad;
            continue;
        }
        for (label k = 0; dof0[i] >= 0 && k < nFree[i]; ++k)
        {
            globalDof_[dof0[i] + k] = first[i] + k;
            countedDof_[dof0[i] + k] = nodes_.counted(i);
        }
    }
    if (returnReduce(nBad, sumOp<label>()))
    {
        FatalErrorInFunction
            << "The copies of " << returnReduce(nBad, sumOp<label>())
            << " node(s) on the processor boundaries of the sheet differ "
            << "in their free directions (contact state)" << exit(FatalError);
    }

    nSystem_ = numbering.size();
}


Foam::scalar Foam::sheetDofs::norm(const column& r) const
{
    if (!sheetNodes::parallel())
    {
        return r.norm();
    }
    scalar s = 0;
    for (label k = 0; k < r.size(); ++k)
    {
        if (countedDof_[k])
        {
            s += sqr(r(k));
        }
    }
    return Foam::sqrt(returnReduce(s, sumOp<scalar>()));
}


Foam::scalar Foam::sheetDofs::maxNorm(const column& r) const
{
    const scalar m = r.size() ? r.lpNorm<Eigen::Infinity>() : 0;
    return returnReduce(m, maxOp<scalar>());
}


Foam::sheetDofs::column Foam::sheetDofs::gather(const column& local) const
{
    if (!sheetNodes::parallel())
    {
        return local;
    }
    DynamicList<scalar> mine(local.size());
    for (label k = 0; k < local.size(); ++k)
    {
        if (countedDof_[k])
        {
            mine.append(local(k));
        }
    }
    const scalarList all(sheetNodes::gatherList(mine));
    column system(all.size());
    forAll(all, k)
    {
        system(k) = all[k];
    }
    return system;
}


Foam::sheetDofs::column Foam::sheetDofs::scatter(const column& system) const
{
    if (!sheetNodes::parallel())
    {
        return system;
    }
    scalarList all(system.size());
    forAll(all, k)
    {
        all[k] = system(k);
    }
    Pstream::scatter(all);
    column local(globalDof_.size());
    forAll(globalDof_, k)
    {
        local(k) = all[globalDof_[k]];
    }
    return local;
}


void Foam::sheetDofs::gather(std::vector<triplet>& triplets) const
{
    if (!sheetNodes::parallel())
    {
        return;
    }
    const label n = triplets.size();
    labelList rows(n), cols(n);
    scalarList values(n);
    for (label j = 0; j < n; ++j)
    {
        rows[j] = globalDof_[triplets[j].row()];
        cols[j] = globalDof_[triplets[j].col()];
        values[j] = triplets[j].value();
    }
    const labelList allRows(sheetNodes::gatherList(rows));
    const labelList allCols(sheetNodes::gatherList(cols));
    const scalarList allValues(sheetNodes::gatherList(values));

    triplets.clear();
    triplets.reserve(allRows.size());
    forAll(allRows, j)
    {
        triplets.emplace_back(allRows[j], allCols[j], allValues[j]);
    }
}


void Foam::sheetDofs::sumDiagonal(scalarField& diag) const
{
    if (!sheetNodes::parallel())
    {
        return;
    }
    vectorField d(dof0_.size(), Zero);
    forAll(dof0_, i)
    {
        for (label k = 0; dof0_[i] >= 0 && k < nFree_[i]; ++k)
        {
            d[i][k] = diag[dof0_[i] + k];
        }
    }
    nodes_.sum(d);
    forAll(dof0_, i)
    {
        for (label k = 0; dof0_[i] >= 0 && k < nFree_[i]; ++k)
        {
            diag[dof0_[i] + k] = d[i][k];
        }
    }
}


Foam::label Foam::sheetDofs::combineChanges(const label changed)
{
    if (!Pstream::parRun())
    {
        return changed;
    }
    const bool failed = returnReduce(changed < 0, orOp<bool>());
    return failed ? -1 : returnReduce(changed, maxOp<label>());
}


// ************************************************************************* //
