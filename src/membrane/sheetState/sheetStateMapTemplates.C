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

#include "sheetStateMap.H"
#include "error.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::List<Type> Foam::sheetStateMap::localOrder
(
    const UList<Type>& values
) const
{
    List<Type> result(newMeshPoints_.size());
    forAll(newMeshPoints_, i)
    {
        result[i] = values[newMeshPoints_[i]];
    }
    return result;
}


template<class Type>
Foam::List<Type> Foam::sheetStateMap::mapNodes(const UList<Type>& old) const
{
    if (old.size() != nOldNodes_)
    {
        FatalErrorInFunction
            << "A node entry of the sheet state has " << old.size()
            << " values for the " << nOldNodes_ << " nodes of the sheet"
            << exit(FatalError);
    }
    return localOrder(sheetRefinement::mapNodes(old, weights_)());
}


template<class Type>
Foam::List<Type> Foam::sheetStateMap::mapFaces(const UList<Type>& old) const
{
    const label nFaces = max(nOldFaces_, 1);
    if (old.size() % nFaces)
    {
        FatalErrorInFunction
            << "A face entry of the sheet state has " << old.size()
            << " values, not a multiple of the " << nOldFaces_ << " faces"
            << exit(FatalError);
    }
    const label n = old.size()/nFaces;
    List<Type> mapped(n*faceParent_.size());
    forAll(faceParent_, facei)
    {
        for (label j = 0; j < n; ++j)
        {
            mapped[n*facei + j] = old[n*faceParent_[facei] + j];
        }
    }
    return mapped;
}


// ************************************************************************* //
