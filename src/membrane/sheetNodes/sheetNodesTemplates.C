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

#include "syncTools.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class T, class CombineOp>
void Foam::sheetNodes::sync
(
    UList<T>& values,
    const CombineOp& cop,
    const T& nullValue
) const
{
    if (!parallel())
    {
        return;
    }

    // syncPointList combines the copies at their master and sends the
    // result back: every copy gets the same bits
    List<T> l(values);
    syncTools::syncPointList(mesh_, meshPoints_, l, cop, nullValue);
    values.deepCopy(l);
}


template<class T>
void Foam::sheetNodes::sum(UList<T>& values) const
{
    sync(values, plusEqOp<T>(), pTraits<T>::zero);
}


template<class T>
Foam::List<T> Foam::sheetNodes::gather(const UList<T>& values) const
{
    if (!parallel())
    {
        return List<T>(values);
    }
    return gatherList(List<T>(UIndirectList<T>(values, countedNodes_)));
}


template<class T>
Foam::List<T> Foam::sheetNodes::allGather(const UList<T>& values) const
{
    if (!parallel())
    {
        return List<T>(values);
    }
    List<T> all(gather(values));
    Pstream::scatter(all);
    return all;
}


template<class T>
Foam::List<T> Foam::sheetNodes::gatherList(const UList<T>& values)
{
    if (!parallel())
    {
        return List<T>(values);
    }
    List<List<T>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = values;
    Pstream::gatherList(all);
    if (!Pstream::master())
    {
        return List<T>();
    }
    return ListListOps::combine<List<T>>(all, accessOp<List<T>>());
}


// ************************************************************************* //
