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


Application
    membraneElementTangent

Description
    Check of the implicit membrane element (membraneElement) for every
    membrane law (the membraneLaw run-time table, and both solid parts of
    the blend): at random states (a random reference triangle, stretched
    in tension by 1.1 to 1.6, sheared, rotated in space, random node
    velocities at rates 1e-2 to 1e1 1/s, a follower pressure, the Newmark
    dv/dx = 2/dt at dt = 1e-3 s) the analytic element tangent against the
    central difference of the element force (Richardson-extrapolated from
    two steps).  Reads
    constant/materialProperties and constant/membraneProperties (entry T)
    of the case; prints one line per law and exits non-zero when a law
    fails.

Usage
    membraneElementTangent [-tolerance 1e-6] [-states 20]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "Random.H"
#include "polymerMaterial.H"
#include "membraneLaw.H"
#include "membraneElement.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Largest |entry| of a matrix
scalar maxEntry(const scalarSquareMatrix& K)
{
    scalar m = 0;
    for (label i = 0; i < K.m(); ++i)
    {
        for (label j = 0; j < K.n(); ++j)
        {
            m = max(m, mag(K(i, j)));
        }
    }
    return m;
}


//- A random unit vector
vector randomDirection(Random& rnd)
{
    vector d(Zero);
    while (mag(d) < 0.1)
    {
        d = vector
        (
            rnd.position<scalar>(-1, 1),
            rnd.position<scalar>(-1, 1),
            rnd.position<scalar>(-1, 1)
        );
    }
    return d/mag(d);
}


int main(int argc, char *argv[])
{
    argList::addNote("Check the implicit membrane element's tangent");
    argList::noParallel();
    argList::addOption("tolerance", "value", "Relative tolerance (1e-6)");
    argList::addOption("states", "n", "Random states per law (20)");
    argList::addBoolOption("debug", "Print the law's tangents");

    #include "setRootCase.H"
    #include "createTime.H"

    const scalar tol = args.getOrDefault<scalar>("tolerance", 1e-6);
    const label nStates = args.getOrDefault<label>("states", 20);
    const bool debug = args.found("debug");

    const polymerMaterial material(runTime);
    const IOdictionary properties
    (
        IOobject
        (
            "membraneProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    const scalar T = properties.get<scalar>("T");

    // The laws: every entry of the table; the blend with each solid part
    // the card supports
    DynamicList<word> sheetModels;
    DynamicList<word> solidLaws;
    const wordList names
    (
        membraneLaw::dictionaryConstructorTablePtr_->sortedToc()
    );
    for (const word& name : names)
    {
        if (name == "blend")
        {
            sheetModels.append(name);
            solidLaws.append("hyperelastic");
            if (material.has("solidState"))
            {
                sheetModels.append(name);
                solidLaws.append("solidState");
            }
        }
        else
        {
            sheetModels.append(name);
            solidLaws.append("");
        }
    }

    // Element: 5 mm reference triangle, 2 mm thick, 1e4 Pa follower
    // pressure, Newmark average acceleration at dt = 1e-3 s
    const scalar L = 5e-3;
    const scalar h0 = 2e-3;
    const scalar p = 1e4;
    const scalar dvdx = 2/1e-3;

    label nFailed = 0;
    forAll(sheetModels, lawi)
    {
        dictionary dict(properties);
        dict.set("sheetModel", sheetModels[lawi]);
        if (solidLaws[lawi].size())
        {
            dict.set("solidLaw", solidLaws[lawi]);
        }
        const word name
        (
            sheetModels[lawi]
          + (solidLaws[lawi].size() ? "(" + solidLaws[lawi] + ")" : "")
        );

        autoPtr<membraneLaw> law(membraneLaw::New(dict, material, 1e5, 1));

        // A half-crystallised face whose molten state is frozen at a
        // small biaxial stretch (the solid strain of the blend)
        law->setCrystallinity
        (
            scalarField(1, 1),
            tensorField(1, tensor(1.05, 0, 0, 0, 1.02, 0, 0, 0, 0.93))
        );
        const membraneLaw::facePoint f
        {
            0, T, 0.5, 1.1,
            vector(1, 0, 0), vector(0, 1, 0), vector(0, 0, 1)
        };

        Random rnd(1234 + lawi);
        scalar err = 0;
        scalar rateShare = 0;
        for (label s = 0; s < nStates; ++s)
        {
            // Reference triangle (2D) and its shape-function gradients
            const vector2D X0(0, 0);
            const vector2D X1
            (
                L*rnd.position<scalar>(0.8, 1.2),
                L*rnd.position<scalar>(-0.2, 0.2)
            );
            const vector2D X2
            (
                L*rnd.position<scalar>(-0.2, 0.5),
                L*rnd.position<scalar>(0.8, 1.2)
            );
            const vector2D e1(X1 - X0);
            const vector2D e2(X2 - X0);
            const scalar det = e1.x()*e2.y() - e1.y()*e2.x();
            FixedList<vector2D, 3> G;
            G[1] = vector2D(e2.y(), -e2.x())/det;
            G[2] = vector2D(-e1.y(), e1.x())/det;
            G[0] = -G[1] - G[2];
            const scalar A0 = 0.5*mag(det);

            // Tensile stretch U (principal values above 1.1: no wrinkle)
            const scalar l1 = rnd.position<scalar>(1.1, 1.6);
            const scalar l2 = rnd.position<scalar>(1.1, 1.6);
            const scalar th = rnd.position<scalar>(0, 3.14159);
            const scalar c = Foam::cos(th);
            const scalar sn = Foam::sin(th);
            const scalar U11 = l1*c*c + l2*sn*sn;
            const scalar U12 = (l1 - l2)*c*sn;
            const scalar U22 = l1*sn*sn + l2*c*c;

            // Rotation into space
            const vector a1(randomDirection(rnd));
            vector a2(randomDirection(rnd));
            a2 -= (a2 & a1)*a1;
            a2 /= mag(a2);
            const vector origin(L*randomDirection(rnd));

            const FixedList<vector2D, 3> Xr({X0, X1, X2});
            FixedList<vector, 3> x, v;
            const scalar rate = Foam::pow(10, rnd.position<scalar>(-2, 1));
            forAll(x, a)
            {
                const vector2D& Xa = Xr[a];
                x[a] =
                    origin
                  + (U11*Xa.x() + U12*Xa.y())*a1
                  + (U12*Xa.x() + U22*Xa.y())*a2;
                v[a] = rate*L*randomDirection(rnd);
            }

            const membraneElement element(law(), G, A0*h0, p/6);

            if (debug)
            {
                vector g1, g2;
                symmTensor2D C, Edot;
                element.strain(x, v, g1, g2, C, Edot);
                tensor DC, DE;
                law->tangents(C, Edot, f, DC, DE);
                Info<< "DC " << DC << nl
                    << "   " << law->differenceTangent(C, Edot, f, 1e-5) << nl
                    << "DE " << DE << nl
                    << "   " << law->differenceRateTangent(C, Edot, f, 1e-5)
                    << endl;
            }

            scalarSquareMatrix K(9, Zero);
            scalarSquareMatrix Kref(9, Zero);
            element.tangent(f, x, v, dvdx, K);

            // The reference: Richardson extrapolation of two central
            // differences (truncation O(h^4)) with a step whose velocity
            // part dvdx h stays below 1 % of the node velocities (the
            // melt's viscosity is far from linear in the rate)
            const scalar eps = min(1e-5, 1e-2*rate/dvdx);
            scalarSquareMatrix Kh(9, Zero);
            element.differenceTangent(f, x, v, dvdx, eps, Kh);
            element.differenceTangent(f, x, v, dvdx, 0.5*eps, Kref);
            Kref *= 4.0/3.0;
            Kh *= 1.0/3.0;
            Kref -= Kh;

            // and the share of the rate part (dv/dx): the check sees it
            scalarSquareMatrix K0(9, Zero);
            element.differenceTangent(f, x, v, 0, 1e-5, K0);

            const scalar scale = max(maxEntry(Kref), VSMALL);
            scalarSquareMatrix dK(K);
            dK -= Kref;
            err = max(err, maxEntry(dK)/scale);
            scalarSquareMatrix dR(Kref);
            dR -= K0;
            rateShare = max(rateShare, maxEntry(dR)/scale);
        }

        const bool ok = err < tol;
        Info<< "membraneElement " << name << ": tangent error " << err
            << ", rate share " << rateShare
            << (ok ? "  ok" : "  FAILED") << endl;
        if (!ok)
        {
            ++nFailed;
        }
    }

    Info<< nl << sheetModels.size() - nFailed << " passed, " << nFailed
        << " failed" << endl;

    return nFailed ? 1 : 0;
}


// ************************************************************************* //
