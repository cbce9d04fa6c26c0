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
    membraneLawTangent

Description
    Check of every membrane law (the membraneLaw run-time table, and both
    solid parts of the blend): at a set of stretch states, the tangent
    dS/dC against a central difference of the stress with another step,
    and for the elastic laws the physical properties S = 2 dW/dC (the
    energy is the potential of the stress) and the major symmetry of the
    tangent that follows.  Reads constant/materialProperties and
    constant/membraneProperties (entry T) of the case; prints one line
    per law and check, and exits non-zero when a check fails.

Usage
    membraneLawTangent [-tolerance 1e-5]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "polymerMaterial.H"
#include "membraneLaw.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Largest |entry| of a tangent
scalar maxEntry(const tensor& D)
{
    scalar m = 0;
    for (direction i = 0; i < 9; ++i)
    {
        m = max(m, mag(D[i]));
    }
    return m;
}


int main(int argc, char *argv[])
{
    argList::addNote("Check the tangent of every membrane law");
    argList::noParallel();
    argList::addOption("tolerance", "value", "Relative tolerance (1e-5)");

    #include "setRootCase.H"
    #include "createTime.H"

    const scalar tol = args.getOrDefault<scalar>("tolerance", 1e-5);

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

    // Stretch states in the reference basis: equibiaxial, uniaxial,
    // sheared, rotated biaxial (all tensile, away from the tension-field
    // switch of the wrinkling)
    const List<symmTensor2D> states
    ({
        symmTensor2D(1.21, 0, 1.21),
        symmTensor2D(1.69, 0, 1.1),
        symmTensor2D(1.3, 0.15, 1.2),
        symmTensor2D(2.1, -0.3, 1.4)
    });
    const symmTensor2D Edot(0.4, 0.05, 0.25);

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

        // Is the law elastic (no viscosity at rest)?
        const bool elastic = !(law->restViscosity(f) > 0);

        scalar errTangent = 0;
        scalar errSymm = 0;
        scalar errEnergy = 0;
        for (const symmTensor2D& C : states)
        {
            const tensor D(law->tangent(C, Edot, f));
            const tensor Dref(law->differenceTangent(C, Edot, f, 1e-4));
            const scalar scale = max(maxEntry(Dref), VSMALL);
            errTangent = max(errTangent, maxEntry(D - Dref)/scale);

            if (elastic)
            {
                // S = 2 dW/dC with C12 = C21 varied together:
                // S11 = 2 dW/dC11, S12 = dW/dC12, S22 = 2 dW/dC22
                membraneLaw::response r;
                law->stress(C, Edot, f, 1, r);
                const scalar h = 1e-5;
                const scalar wts[3] = {2, 1, 2};
                scalar Smax = VSMALL;
                scalar errW = 0;
                for (direction j = 0; j < 3; ++j)
                {
                    symmTensor2D dC(Zero);
                    dC[j] = h;
                    membraneLaw::response rp, rm;
                    law->stress(C + dC, Edot, f, 1, rp);
                    law->stress(C - dC, Edot, f, 1, rm);
                    const scalar Sj = wts[j]*(rp.W - rm.W)/(2*h);
                    errW = max(errW, mag(Sj - r.S[j]));
                    Smax = max(Smax, mag(r.S[j]));
                }
                errEnergy = max(errEnergy, errW/Smax);

                // Major symmetry of d2W/dC2 in these components
                errSymm = max
                (
                    errSymm,
                    max
                    (
                        mag(D.xz() - D.zx()),
                        max(mag(D.xy() - 2*D.yx()), mag(D.zy() - 2*D.yz()))
                    )/scale
                );
            }
        }

        const bool ok =
            errTangent < tol && errSymm < 100*tol && errEnergy < 100*tol;
        Info<< "membraneLaw " << name << ": tangent error " << errTangent;
        if (elastic)
        {
            Info<< ", symmetry error " << errSymm
                << ", energy error " << errEnergy;
        }
        Info<< (ok ? "  ok" : "  FAILED") << endl;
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
