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
    // Central differences of the element force: O(eps^2) accurate, so that
    // Newton converges quadratically down to about eps^2 relative.  The
    // step is relative to the triangle's size
    const scalar eps = 1e-6;

    scalarSquareMatrix Ke(9, Zero);
    FixedList<vector, 3> xe, ve, fp, fm;
    labelList nodes(3);

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        forAll(tp, a)
        {
            xe[a] = x_[tp[a]];
            ve[a] = v_[tp[a]];
        }
        const scalar h =
            eps
           *max
            (
                mag(xe[1] - xe[0]),
                max(mag(xe[2] - xe[1]), mag(xe[0] - xe[2]))
            );

        for (label b = 0; b < 3; ++b)
        {
            for (direction j = 0; j < 3; ++j)
            {
                const scalar x0 = xe[b][j];
                const scalar v0 = ve[b][j];

                xe[b][j] = x0 + h;
                ve[b][j] = v0 + dvdx*h;
                triangleForce(ti, xe, ve, fp);

                xe[b][j] = x0 - h;
                ve[b][j] = v0 - dvdx*h;
                triangleForce(ti, xe, ve, fm);

                xe[b][j] = x0;
                ve[b][j] = v0;

                for (label a = 0; a < 3; ++a)
                {
                    for (direction i = 0; i < 3; ++i)
                    {
                        Ke(3*a + i, 3*b + j) = (fp[a][i] - fm[a][i])/(2*h);
                    }
                }
            }
        }

        forAll(tp, a)
        {
            nodes[a] = tp[a];
        }
        Kt(nodes, Ke);
    }

    // The bending elements (a triangle and its neighbours' nodes)
    bendingTangents(dvdx, Kt);
}


// ************************************************************************* //
