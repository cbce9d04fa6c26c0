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

#include "sheetTangentPattern.H"
#include "error.H"

#include <algorithm>
#include <vector>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetTangentPattern::sheetTangentPattern()
:
    triangles_(),
    nbrStart_(),
    nbr_(),
    recordNodes_(),
    recordStart_(),
    dof0_(),
    nFree_(),
    colLen_(),
    rowOff_(),
    K_(),
    patternValid_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sheetTangentPattern::hasGraph
(
    const List<FixedList<label, 3>>& triangles
) const
{
    return nbrStart_.size() && triangles == triangles_;
}


void Foam::sheetTangentPattern::startRecording()
{
    recordNodes_.clear();
    recordStart_.clear();
    recordStart_.append(0);
}


void Foam::sheetTangentPattern::record(const labelUList& nodes)
{
    for (const label i : nodes)
    {
        recordNodes_.append(i);
    }
    recordStart_.append(recordNodes_.size());
}


void Foam::sheetTangentPattern::setGraph
(
    const label n,
    const List<FixedList<label, 3>>& triangles
)
{
    // Every node with itself (its diagonal), then the pairs of the blocks
    std::vector<std::vector<label>> adj(n);
    for (label i = 0; i < n; ++i)
    {
        adj[i].push_back(i);
    }
    for (label el = 0; el + 1 < recordStart_.size(); ++el)
    {
        for (label p = recordStart_[el]; p < recordStart_[el + 1]; ++p)
        {
            for (label q = recordStart_[el]; q < recordStart_[el + 1]; ++q)
            {
                adj[recordNodes_[p]].push_back(recordNodes_[q]);
            }
        }
    }

    nbrStart_.setSize(n + 1);
    nbrStart_[0] = 0;
    DynamicList<label> nbr;
    for (label i = 0; i < n; ++i)
    {
        std::vector<label>& a = adj[i];
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
        for (const label j : a)
        {
            nbr.append(j);
        }
        nbrStart_[i + 1] = nbr.size();
    }
    nbr_.transfer(nbr);

    triangles_ = triangles;
    recordNodes_.clearStorage();
    recordStart_.clearStorage();
    patternValid_ = false;
}


void Foam::sheetTangentPattern::setDofs
(
    const labelUList& dof0,
    const labelUList& nFree,
    const label nDof
)
{
    const label n = nbrStart_.size() - 1;
    if (dof0.size() != n || nFree.size() != n)
    {
        FatalErrorInFunction
            << "the dof map of " << dof0.size() << " nodes on a node graph of "
            << n << " nodes" << exit(FatalError);
    }

    if
    (
        !patternValid_
     || K_.rows() != nDof
     || dof0 != labelUList(dof0_)
     || nFree != labelUList(nFree_)
    )
    {
        // The rows of a column ascend with the neighbours' node labels:
        // the dofs must be numbered in node order
        label last = -1;
        forAll(dof0, i)
        {
            if (dof0[i] < 0) continue;
            if (dof0[i] <= last)
            {
                FatalErrorInFunction
                    << "the dofs are not numbered in node order (node " << i
                    << ')' << abort(FatalError);
            }
            last = dof0[i] + nFree[i] - 1;
        }

        dof0_ = dof0;
        nFree_ = nFree;
        colLen_.setSize(n);
        rowOff_.setSize(nbr_.size());
        label nnz = 0;
        for (label b = 0; b < n; ++b)
        {
            label off = 0;
            for (label e = nbrStart_[b]; e < nbrStart_[b + 1]; ++e)
            {
                const label a = nbr_[e];
                if (dof0[a] < 0 || nFree[a] == 0)
                {
                    rowOff_[e] = -1;
                    continue;
                }
                rowOff_[e] = off;
                off += nFree[a];
            }
            colLen_[b] = off;
            if (dof0[b] >= 0)
            {
                nnz += nFree[b]*off;
            }
        }

        K_.resize(nDof, nDof);
        K_.resizeNonZeros(nnz);
        int* outer = K_.outerIndexPtr();
        int* inner = K_.innerIndexPtr();
        label pos = 0;
        outer[0] = 0;
        for (label b = 0; b < n; ++b)
        {
            if (dof0[b] < 0) continue;
            for (label l = 0; l < nFree[b]; ++l)
            {
                for (label e = nbrStart_[b]; e < nbrStart_[b + 1]; ++e)
                {
                    if (rowOff_[e] < 0) continue;
                    const label a = nbr_[e];
                    for (label k = 0; k < nFree[a]; ++k)
                    {
                        inner[pos++] = dof0[a] + k;
                    }
                }
                outer[dof0[b] + l + 1] = pos;
            }
        }
        patternValid_ = true;
    }

    std::fill(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), 0.0);
}


void Foam::sheetTangentPattern::diagonal(scalarField& d) const
{
    d.setSize(K_.rows());
    d = 0;
    const int* outer = K_.outerIndexPtr();
    for (label c = 0; c < K_.outerSize(); ++c)
    {
        for (label p = outer[c]; p < outer[c + 1]; ++p)
        {
            if (K_.innerIndexPtr()[p] == c)
            {
                d[c] = K_.valuePtr()[p];
            }
        }
    }
}


// ************************************************************************* //
