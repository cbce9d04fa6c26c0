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

#include "contactLaw.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(contactLaw, 0);
    defineRunTimeSelectionTable(contactLaw, dictionary);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::contactLaw::contact
(
    const vector& v,
    const vector& vTool,
    const vector& n
) const
{
    const vector vRel = v - vTool;
    const scalar vn = vRel & n;

    if (vn < 0)
    {
        const vector vt = vRel - vn*n;
        return slide(vTool, vt, mag(vt), mag(vn));
    }

    // Moving away: free, unless held on the tool
    return stick() ? vTool : v;
}


Foam::vector Foam::contactLaw::squeeze
(
    const vector& v,
    const vector& vMean,
    const vector& nm
) const
{
    // The normal impulse is the change of the normal velocity, either way
    const vector vRel = v - vMean;
    const scalar vn = vRel & nm;
    const vector vt = vRel - vn*nm;
    return slide(vMean, vt, mag(vt), mag(vn));
}


// ************************************************************************* //
