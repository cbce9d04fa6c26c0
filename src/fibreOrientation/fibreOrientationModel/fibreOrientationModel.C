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

#include "fibreOrientationModel.H"
#include "OStringStream.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fibreOrientationModel, 0);
    defineRunTimeSelectionTable(fibreOrientationModel, dictionary);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Eigen-decomposition of a symmetric 3x3 tensor by cyclic Jacobi
//  rotations: A = sum_i values_i v_i v_i with v_i the columns of vectors
void jacobi
(
    const Foam::symmTensor& A,
    Foam::scalar values[3],
    Foam::scalar vectors[3][3]
)
{
    using namespace Foam;

    scalar a[3][3] =
    {
        {A.xx(), A.xy(), A.xz()},
        {A.xy(), A.yy(), A.yz()},
        {A.xz(), A.yz(), A.zz()}
    };

    for (int i = 0; i < 3; ++i)
    {
        for (int j = 0; j < 3; ++j)
        {
            vectors[i][j] = (i == j ? 1 : 0);
        }
    }

    const scalar normSqr = magSqr(A);

    // Quadratic convergence: a few sweeps reach round-off
    for (int sweep = 0; sweep < 50; ++sweep)
    {
        const scalar off =
            sqr(a[0][1]) + sqr(a[0][2]) + sqr(a[1][2]);

        if (off <= sqr(SMALL)*normSqr || off < VSMALL)
        {
            break;
        }

        for (int p = 0; p < 2; ++p)
        {
            for (int q = p + 1; q < 3; ++q)
            {
                const scalar apq = a[p][q];

                if (apq == 0)
                {
                    continue;
                }

                // Rotation angle zeroing a[p][q]: t = tan(phi), |phi| <= pi/4
                const scalar theta = (a[q][q] - a[p][p])/(2*apq);
                const scalar t =
                    (theta >= 0 ? 1 : -1)
                   /(mag(theta) + Foam::sqrt(sqr(theta) + 1));
                const scalar c = 1/Foam::sqrt(sqr(t) + 1);
                const scalar s = t*c;

                // a = J^T a J, vectors = vectors J
                for (int k = 0; k < 3; ++k)
                {
                    const scalar akp = a[k][p];
                    const scalar akq = a[k][q];
                    a[k][p] = c*akp - s*akq;
                    a[k][q] = s*akp + c*akq;
                }
                for (int k = 0; k < 3; ++k)
                {
                    const scalar apk = a[p][k];
                    const scalar aqk = a[q][k];
                    a[p][k] = c*apk - s*aqk;
                    a[q][k] = s*apk + c*aqk;
                }
                for (int k = 0; k < 3; ++k)
                {
                    const scalar vkp = vectors[k][p];
                    const scalar vkq = vectors[k][q];
                    vectors[k][p] = c*vkp - s*vkq;
                    vectors[k][q] = s*vkp + c*vkq;
                }
            }
        }
    }

    for (int i = 0; i < 3; ++i)
    {
        values[i] = a[i][i];
    }
}


//- Are all principal minors of A non-negative (A positive semi-definite)?
bool positiveSemiDefinite(const Foam::symmTensor& A)
{
    return
        A.xx() >= 0
     && A.yy() >= 0
     && A.zz() >= 0
     && A.xx()*A.yy() - Foam::sqr(A.xy()) >= 0
     && A.xx()*A.zz() - Foam::sqr(A.xz()) >= 0
     && A.yy()*A.zz() - Foam::sqr(A.yz()) >= 0
     && Foam::det(A) >= 0;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fibreOrientationModel::fibreOrientationModel(const dictionary&)
{}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::symmTensor Foam::fibreOrientationModel::realise(const symmTensor& A)
{
    if (positiveSemiDefinite(A))
    {
        const scalar trA = tr(A);

        if (trA > VSMALL)
        {
            return A/trA;
        }

        return symmTensor::I/3;
    }

    scalar values[3];
    scalar vectors[3][3];
    jacobi(A, values, vectors);

    symmTensor result(Zero);
    scalar sum = 0;

    for (int i = 0; i < 3; ++i)
    {
        const scalar value = max(values[i], scalar(0));

        if (value > 0)
        {
            const vector v(vectors[0][i], vectors[1][i], vectors[2][i]);
            result += value*sqr(v);
            sum += value;
        }
    }

    if (sum > VSMALL)
    {
        return result/sum;
    }

    return symmTensor::I/3;
}


const Foam::scalar Foam::fibreOrientationModel::orientationTolerance = 1e-6;

const Foam::scalar Foam::fibreOrientationModel::maxGradientSteps = 1e4;


Foam::string Foam::fibreOrientationModel::orientationDefect
(
    const symmTensor& A,
    const scalar tol
)
{
    for (direction i = 0; i < symmTensor::nComponents; ++i)
    {
        if (!std::isfinite(A[i]))
        {
            return "a component is not finite";
        }
    }

    OStringStream os;

    if (mag(tr(A) - 1) > tol)
    {
        os  << "tr(A) = " << tr(A) << ", not 1 (tolerance " << tol << ")";
        return os.str();
    }

    const scalar minEigen = principalValues(A).x();
    if (minEigen < -tol)
    {
        os  << "eigenvalue " << minEigen << " < 0: not positive"
            << " semi-definite (tolerance " << tol << ")";
        return os.str();
    }

    return string::null;
}


Foam::vector Foam::fibreOrientationModel::principalValues
(
    const symmTensor& A
)
{
    scalar values[3];
    scalar vectors[3][3];
    jacobi(A, values, vectors);

    // Sort the three values
    if (values[0] > values[1])
    {
        std::swap(values[0], values[1]);
    }
    if (values[1] > values[2])
    {
        std::swap(values[1], values[2]);
    }
    if (values[0] > values[1])
    {
        std::swap(values[0], values[1]);
    }

    return vector(values[0], values[1], values[2]);
}


Foam::scalar Foam::fibreOrientationModel::shearRate(const tensor& L)
{
    return Foam::sqrt(2*magSqr(symm(L)));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fibreOrientationModel::active() const
{
    return true;
}


Foam::symmTensor Foam::fibreOrientationModel::advance
(
    const symmTensor& A,
    const tensor& L,
    const scalar deltaT
) const
{
    if (!active())
    {
        return A;
    }

    // RK4 is stable for |lambda| deltaT below 2.8: the step is split where
    // the velocity gradient times the step exceeds 1 (the steps of today's
    // cases do not), so that a steep gradient cannot overflow A
    const scalar LdT = mag(L)*deltaT;
    if (!std::isfinite(LdT) || LdT > maxGradientSteps)
    {
        FatalErrorInFunction
            << "Velocity gradient |L| = " << mag(L) << " 1/s over the step "
            << deltaT << " s: the fibre orientation would need more than "
            << maxGradientSteps << " sub-steps; the flow has diverged"
            << exit(FatalError);
    }
    const label nSub = max(label(1), label(std::ceil(LdT)));
    const scalar dt = deltaT/nSub;

    symmTensor An(A);
    for (label sub = 0; sub < nSub; ++sub)
    {
        const symmTensor k1(DADt(An, L));
        const symmTensor k2(DADt(An + (0.5*dt)*k1, L));
        const symmTensor k3(DADt(An + (0.5*dt)*k2, L));
        const symmTensor k4(DADt(An + dt*k3, L));

        An = realise(An + (dt/6)*(k1 + 2*k2 + 2*k3 + k4));
    }
    return An;
}


// ************************************************************************* //
