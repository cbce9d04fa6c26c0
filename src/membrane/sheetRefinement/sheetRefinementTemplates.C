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

#include "sheetRefinement.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::sheetRefinement::mapNodes
(
    const UList<Type>& values,
    const List<nodeWeightList>& nodeWeights
)
{
    auto tresult = tmp<Field<Type>>::New(nodeWeights.size(), Zero);
    Field<Type>& result = tresult.ref();
    forAll(nodeWeights, i)
    {
        for (const Tuple2<label, scalar>& w : nodeWeights[i])
        {
            result[i] += w.second()*values[w.first()];
        }
    }
    return tresult;
}


template<class Type>
Foam::List<Type> Foam::sheetRefinement::mapFaces
(
    const UList<Type>& values,
    const labelList& faceParent
)
{
    List<Type> result(faceParent.size());
    forAll(faceParent, facei)
    {
        result[facei] = values[faceParent[facei]];
    }
    return result;
}


// ************************************************************************* //
