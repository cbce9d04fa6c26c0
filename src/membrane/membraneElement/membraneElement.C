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

#include "membraneElement.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneElement::strain
(
    const FixedList<vector, 3>& x,
    const FixedList<vector, 3>& v,
    vector& g1,
    vector& g2,
    symmTensor2D& C,
    symmTensor2D& Edot
) const
{
    const FixedList<vector2D, 3>& G = G_;

    g1 = x[0]*G[0].x() + x[1]*G[1].x() + x[2]*G[2].x();
    g2 = x[0]*G[0].y() + x[1]*G[1].y() + x[2]*G[2].y();
    C = symmTensor2D(g1 & g1, g1 & g2, g2 & g2);

    const vector gd1 = v[0]*G[0].x() + v[1]*G[1].x() + v[2]*G[2].x();
    const vector gd2 = v[0]*G[0].y() + v[1]*G[1].y() + v[2]*G[2].y();
    Edot = symmTensor2D
    (
        g1 & gd1,
        0.5*((g1 & gd2) + (gd1 & g2)),
        g2 & gd2
    );
}


void Foam::membraneElement::force
(
    const membraneLaw::facePoint& fp,
    const FixedList<vector, 3>& x,
    const FixedList<vector, 3>& v,
    FixedList<vector, 3>& f
) const
{
    vector g1, g2;
    symmTensor2D C, Edot;
    strain(x, v, g1, g2, C, Edot);

    membraneLaw::response r;
    law_.stress(C, Edot, fp, V0_, r);
    const symmTensor2D& S = r.S;

    const vector P1 = g1*S.xx() + g2*S.xy();
    const vector P2 = g1*S.xy() + g2*S.yy();

    // The follower pressure p A_vec/3 on each node
    const vector A3 = pw6_*((x[1] - x[0]) ^ (x[2] - x[0]));

    forAll(f, a)
    {
        f[a] = V0_*(P1*G_[a].x() + P2*G_[a].y()) - A3;
    }
}


void Foam::membraneElement::tangent
(
    const membraneLaw::facePoint& fp,
    const FixedList<vector, 3>& x,
    const FixedList<vector, 3>& v,
    const scalar dvdx,
    scalarSquareMatrix& Ke
) const
{
    const FixedList<vector2D, 3>& G = G_;

    vector g1, g2;
    symmTensor2D C, Edot;
    strain(x, v, g1, g2, C, Edot);
    const vector gd1 = v[0]*G[0].x() + v[1]*G[1].x() + v[2]*G[2].x();
    const vector gd2 = v[0]*G[0].y() + v[1]*G[1].y() + v[2]*G[2].y();

    membraneLaw::response r;
    law_.stress(C, Edot, fp, V0_, r);
    const symmTensor2D& S = r.S;

    tensor DC, DE;
    law_.tangents(C, Edot, fp, DC, DE);

    Ke.setSize(9);

    for (label b = 0; b < 3; ++b)
    {
        const scalar Gb1 = G[b].x();
        const scalar Gb2 = G[b].y();

        // dC_m/dx_b and the rate's dEdot_m/dx_b (m = 11, 12, 22)
        const vector dC[3] =
        {
            2*Gb1*g1,
            Gb1*g2 + Gb2*g1,
            2*Gb2*g2
        };
        const vector dEx[3] =
        {
            Gb1*gd1,
            0.5*(Gb1*gd2 + Gb2*gd1),
            Gb2*gd2
        };

        // dS_k/dx_b with v(x): dEdot/dv_b = dC/dx_b/2
        vector dS[3];
        for (direction k = 0; k < 3; ++k)
        {
            dS[k] = Zero;
            for (direction m = 0; m < 3; ++m)
            {
                dS[k] +=
                    DC[3*k + m]*dC[m]
                  + DE[3*k + m]*(dEx[m] + (0.5*dvdx)*dC[m]);
            }
        }

        // The follower pressure: d((x2-x1)^(x3-x1))/dx_b = [x_b+2 - x_b+1]_x
        const vector e(x[(b + 2) % 3] - x[(b + 1) % 3]);
        const tensor Kp
        (
            pw6_
           *tensor
            (
                0, -e.z(), e.y(),
                e.z(), 0, -e.x(),
                -e.y(), e.x(), 0
            )
        );

        for (label a = 0; a < 3; ++a)
        {
            const scalar Ga1 = G[a].x();
            const scalar Ga2 = G[a].y();

            const scalar geo =
                V0_
               *(
                    Ga1*(S.xx()*Gb1 + S.xy()*Gb2)
                  + Ga2*(S.xy()*Gb1 + S.yy()*Gb2)
                );

            const tensor Kab
            (
                geo*tensor::I
              + V0_
               *(
                    Ga1*(g1*dS[0] + g2*dS[1])
                  + Ga2*(g1*dS[1] + g2*dS[2])
                )
              - Kp
            );

            for (direction i = 0; i < 3; ++i)
            {
                for (direction j = 0; j < 3; ++j)
                {
                    Ke(3*a + i, 3*b + j) = Kab(i, j);
                }
            }
        }
    }
}


void Foam::membraneElement::differenceTangent
(
    const membraneLaw::facePoint& fp,
    const FixedList<vector, 3>& x,
    const FixedList<vector, 3>& v,
    const scalar dvdx,
    const scalar eps,
    scalarSquareMatrix& Ke
) const
{
    // O(eps^2) accurate; the step relative to the triangle's size
    FixedList<vector, 3> xe(x);
    FixedList<vector, 3> ve(v);
    FixedList<vector, 3> fp1, fm1;

    const scalar h =
        eps
       *max
        (
            mag(xe[1] - xe[0]),
            max(mag(xe[2] - xe[1]), mag(xe[0] - xe[2]))
        );

    Ke.setSize(9);

    for (label b = 0; b < 3; ++b)
    {
        for (direction j = 0; j < 3; ++j)
        {
            const scalar x0 = xe[b][j];
            const scalar v0 = ve[b][j];

            xe[b][j] = x0 + h;
            ve[b][j] = v0 + dvdx*h;
            force(fp, xe, ve, fp1);

            xe[b][j] = x0 - h;
            ve[b][j] = v0 - dvdx*h;
            force(fp, xe, ve, fm1);

            xe[b][j] = x0;
            ve[b][j] = v0;

            for (label a = 0; a < 3; ++a)
            {
                for (direction i = 0; i < 3; ++i)
                {
                    Ke(3*a + i, 3*b + j) = (fp1[a][i] - fm1[a][i])/(2*h);
                }
            }
        }
    }
}


// ************************************************************************* //
