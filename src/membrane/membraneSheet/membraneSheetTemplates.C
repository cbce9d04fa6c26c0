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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class BlockFunction>
void Foam::membraneSheet::triangleTangents
(
    const scalar dvdx,
    BlockFunction Kt
) const
{
    // The analytic element tangent (membraneElement) where the law's
    // tangents are exact: one stress and one tangents() call of the law a
    // triangle, where the central difference of the element force (kept
    // for the other laws) takes 18
    scalarSquareMatrix Ke(9, Zero);
    FixedList<vector, 3> xe, ve;
    labelList nodes(3);
    const scalar p = loads_.pressure();

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        forAll(tp, a)
        {
            xe[a] = x_[tp[a]];
            ve[a] = v_[tp[a]];
            nodes[a] = tp[a];
        }

        const scalar w = triWeight_[ti];
        const membraneElement element
        (
            *law_, triGrad_[ti], w*triA0_[ti]*triH0_[ti], p*w/6
        );
        const membraneLaw::facePoint fp(lawPoint(triFace_[ti]));
        if (law_->analyticTangents(fp))
        {
            element.tangent(fp, xe, ve, dvdx, Ke);
        }
        else
        {
            element.differenceTangent(fp, xe, ve, dvdx, 1e-6, Ke);
        }

        Kt(nodes, Ke);
    }

    // The bending elements (a triangle and its neighbours' nodes)
    bendingTangents(dvdx, Kt);
}


// ************************************************************************* //
