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

#include "StVenantKirchhoff.H"
#include "coefficients.H"
#include "transform.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidStateModels
{
    defineTypeNameAndDebug(StVenantKirchhoff, 0);
    addToRunTimeSelectionTable(solidStateModel, StVenantKirchhoff, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- The orthotropic entries
const char* const orthotropicKeys[] =
{
    "E1", "E2", "E3", "nu12", "nu13", "nu23", "G12", "G13", "G23"
};


//- Read an optional vector and echo it like the scalar readers
vector readAxis
(
    const dictionary& dict,
    const word& key,
    const vector& deflt
)
{
    const bool found = dict.found(key);
    const vector value = found ? dict.get<vector>(key) : deflt;

    Info<< "        " << key.c_str() << ' ';
    for (label i = key.size(); i < 14; ++i)
    {
        Info<< ' ';
    }
    Info<< value;
    if (!found)
    {
        Info<< " (default)";
    }
    Info<< endl;

    return value;
}


//- Largest eigenvalue of a symmetric 3x3 tensor (trigonometric form of
//  the roots of the characteristic cubic)
scalar maxEigenValue(const symmTensor& A)
{
    const scalar q = tr(A)/3;
    const scalar p1 = sqr(A.xy()) + sqr(A.xz()) + sqr(A.yz());
    const scalar p2 =
        sqr(A.xx() - q) + sqr(A.yy() - q) + sqr(A.zz() - q) + 2*p1;

    if (p2 <= VSMALL)
    {
        return q;
    }

    const scalar p = Foam::sqrt(p2/6);
    const scalar r = min
    (
        max(0.5*det((A - q*symmTensor::I)/p), scalar(-1)),
        scalar(1)
    );

    return q + 2*p*Foam::cos(Foam::acos(r)/3);
}

} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::solidStateModels::StVenantKirchhoff::readIsotropic
(
    const dictionary& coeffs
)
{
    const scalar E = formFlow::readPositiveCoeff(coeffs, "E");
    const scalar nu = formFlow::readCoeff(coeffs, "nu");

    if (!(nu > -1 && nu < 0.5))
    {
        formFlow::badCoeff
        (
            coeffs,
            "nu",
            "must lie in (-1, 0.5) for a positive-definite stiffness"
            " (0.5 is incompressible), found " + Foam::name(nu)
        );
    }

    const scalar mu = E/(2*(1 + nu));
    const scalar lambda = E*nu/((1 + nu)*(1 - 2*nu));

    isotropic_ = true;
    R_ = tensor::I;
    Cn_ = symmTensor
    (
        lambda + 2*mu, lambda, lambda,
                       lambda + 2*mu, lambda,
                                      lambda + 2*mu
    );
    G12_ = mu;
    G13_ = mu;
    G23_ = mu;
}


void Foam::solidStateModels::StVenantKirchhoff::readOrthotropic
(
    const dictionary& coeffs
)
{
    const scalar E1 = formFlow::readPositiveCoeff(coeffs, "E1");
    const scalar E2 = formFlow::readPositiveCoeff(coeffs, "E2");
    const scalar E3 = formFlow::readPositiveCoeff(coeffs, "E3");
    const scalar nu12 = formFlow::readCoeff(coeffs, "nu12");
    const scalar nu13 = formFlow::readCoeff(coeffs, "nu13");
    const scalar nu23 = formFlow::readCoeff(coeffs, "nu23");
    G12_ = formFlow::readPositiveCoeff(coeffs, "G12");
    G13_ = formFlow::readPositiveCoeff(coeffs, "G13");
    G23_ = formFlow::readPositiveCoeff(coeffs, "G23");

    // Normal block of the compliance, scaled by E1 to be dimensionless
    const symmTensor Sn
    (
        1,    -nu12,    -nu13,
              E1/E2,    -nu23*E1/E2,
                        E1/E3
    );

    // Sylvester's criterion on the leading minors (the first is 1, the
    // shear terms are positive by the reads above)
    const scalar minor2 = Sn.xx()*Sn.yy() - sqr(Sn.xy());
    const scalar minor3 = det(Sn);

    if (!(minor2 > 0 && minor3 > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entries E1, E2, E3, nu12, nu13, nu23 in dictionary "
            << coeffs.name() << ": the orthotropic compliance is not"
            << " positive definite" << nl
            << "    1 - nu12^2 E2/E1 = " << minor2*E2/E1
            << ", det(compliance) E1 E2 E3 = "
            << minor3*E2*E3/sqr(E1) << " (both must be > 0)" << nl
            << exit(FatalIOError);
    }

    Cn_ = inv(Sn)*E1;

    // Material axes, orthonormalised
    vector e1 = readAxis(coeffs, "e1", vector(1, 0, 0));
    vector e2 = readAxis(coeffs, "e2", vector(0, 1, 0));

    if (mag(e1) < SMALL)
    {
        formFlow::badCoeff(coeffs, "e1", "must be a non-zero vector");
    }
    e1 /= mag(e1);

    e2 -= (e2 & e1)*e1;
    if (mag(e2) < SMALL)
    {
        formFlow::badCoeff
        (
            coeffs,
            "e2",
            "must be a non-zero vector not parallel to e1"
        );
    }
    e2 /= mag(e2);

    const vector e3(e1 ^ e2);

    isotropic_ = false;
    R_ = tensor(e1, e2, e3);

    Info<< "        material axes  e1 " << e1 << " e2 " << e2
        << " e3 " << e3 << endl;
}


Foam::scalar Foam::solidStateModels::StVenantKirchhoff::acousticModulus
(
    const vector& n
) const
{
    // Acoustic tensor C_ijkl n_j n_l of the orthotropic stiffness
    const symmTensor A
    (
        Cn_.xx()*sqr(n.x()) + G12_*sqr(n.y()) + G13_*sqr(n.z()),
        (Cn_.xy() + G12_)*n.x()*n.y(),
        (Cn_.xz() + G13_)*n.x()*n.z(),
        G12_*sqr(n.x()) + Cn_.yy()*sqr(n.y()) + G23_*sqr(n.z()),
        (Cn_.yz() + G23_)*n.y()*n.z(),
        G13_*sqr(n.x()) + G23_*sqr(n.y()) + Cn_.zz()*sqr(n.z())
    );

    return maxEigenValue(A);
}


Foam::scalar
Foam::solidStateModels::StVenantKirchhoff::searchMaxWaveModulus() const
{
    // The moduli are even in each component of n: search the first octant,
    // n = (sin(theta) cos(phi), sin(theta) sin(phi), cos(theta)), on a grid
    // and refine the best grid point by a compass search

    const scalar halfPi = 0.5*constant::mathematical::pi;
    const label nGrid = 24;
    const scalar h0 = halfPi/nGrid;

    auto modulus = [this](const scalar theta, const scalar phi)
    {
        return acousticModulus
        (
            vector
            (
                sin(theta)*cos(phi),
                sin(theta)*sin(phi),
                cos(theta)
            )
        );
    };

    scalar best = -GREAT;
    scalar theta = 0;
    scalar phi = 0;

    for (label i = 0; i <= nGrid; ++i)
    {
        for (label j = 0; j <= nGrid; ++j)
        {
            const scalar m = modulus(i*h0, j*h0);
            if (m > best)
            {
                best = m;
                theta = i*h0;
                phi = j*h0;
            }
        }
    }

    for (scalar h = h0; h > 1e-10; )
    {
        const scalar dTheta[4] = {h, -h, 0, 0};
        const scalar dPhi[4] = {0, 0, h, -h};

        bool moved = false;
        for (label k = 0; k < 4; ++k)
        {
            const scalar m = modulus(theta + dTheta[k], phi + dPhi[k]);
            if (m > best)
            {
                best = m;
                theta += dTheta[k];
                phi += dPhi[k];
                moved = true;
                break;
            }
        }

        if (!moved)
        {
            h *= 0.5;
        }
    }

    return best;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidStateModels::StVenantKirchhoff::StVenantKirchhoff
(
    const dictionary& dict
)
:
    solidStateModel(),
    isotropic_(true),
    R_(tensor::I),
    Cn_(Zero),
    G12_(0),
    G13_(0),
    G23_(0),
    maxWaveModulus_(0)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    const bool isotropicForm = coeffs.found("E") || coeffs.found("nu");

    bool orthotropicForm = false;
    for (const char* key : orthotropicKeys)
    {
        orthotropicForm = orthotropicForm || coeffs.found(key);
    }

    if (isotropicForm == orthotropicForm)
    {
        FatalIOErrorInFunction(coeffs)
            << "Dictionary " << coeffs.name() << " must give either the"
            << " isotropic form (E, nu) or the orthotropic form"
            << " (E1, E2, E3, nu12, nu13, nu23, G12, G13, G23), "
            << (isotropicForm ? "not both" : "found neither") << nl
            << exit(FatalIOError);
    }

    if (isotropicForm)
    {
        readIsotropic(coeffs);
        maxWaveModulus_ = Cn_.xx();
    }
    else
    {
        readOrthotropic(coeffs);
        maxWaveModulus_ = searchMaxWaveModulus();
    }

    Info<< "        maxWaveModulus " << maxWaveModulus_ << " Pa" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::symmTensor Foam::solidStateModels::StVenantKirchhoff::S
(
    const symmTensor& E
) const
{
    // Strain in the material axes
    const symmTensor Em(isotropic_ ? E : transform(R_, E));

    const symmTensor Sm
    (
        Cn_.xx()*Em.xx() + Cn_.xy()*Em.yy() + Cn_.xz()*Em.zz(),
        2*G12_*Em.xy(),
        2*G13_*Em.xz(),
        Cn_.xy()*Em.xx() + Cn_.yy()*Em.yy() + Cn_.yz()*Em.zz(),
        2*G23_*Em.yz(),
        Cn_.xz()*Em.xx() + Cn_.yz()*Em.yy() + Cn_.zz()*Em.zz()
    );

    return isotropic_ ? Sm : transform(R_.T(), Sm);
}


Foam::scalar
Foam::solidStateModels::StVenantKirchhoff::maxWaveModulus() const
{
    return maxWaveModulus_;
}


// ************************************************************************* //
