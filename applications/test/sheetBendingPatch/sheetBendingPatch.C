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
    sheetBendingPatch

Description
    Pure-bending patch test of the sheet's bending model (entry bending of
    constant/membraneProperties): the flat reference sheet of the case
    (any mesh, e.g. with perturbed interior nodes) is put onto the
    cylinder of curvature kappa about an axis along y through the
    reference plane (imposed positions, arc length kept along x, no
    motion), and the model is evaluated there: its bending energy, the
    curvature of every face (trace and determinant of the face's
    tensor: kappa and 0 for the exact state) and the bending forces on
    the interior and the boundary nodes.  Prints one line per quantity
    and writes the curvature of every face to the file faceCurvature of
    the case (its columns in its first line); no time loop.

Usage
    sheetBendingPatch -kappa 10

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "faCFD.H"
#include "polymerMaterial.H"
#include "equationOfState.H"
#include "coefficients.H"
#include "membraneSheet.H"
#include "sheetBending.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("Pure-bending patch test of the sheet's bending model");
    argList::noParallel();
    argList::addOption("kappa", "value", "Curvature of the cylinder [1/m]");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFaMesh.H"

    const scalar kappa = args.get<scalar>("kappa");

    IOdictionary membraneProperties
    (
        IOobject
        (
            "membraneProperties", runTime.constant(), mesh,
            IOobject::MUST_READ
        )
    );
    polymerMaterial material(mesh);
    const scalar T = formFlow::readPositiveCoeff(membraneProperties, "T");
    const scalar p =
        formFlow::readPositiveCoeff(membraneProperties, "pRef", 1e5);
    areaScalarField h
    (
        IOobject("h", runTime.timeName(), mesh, IOobject::MUST_READ),
        aMesh
    );

    membraneSheet sheet
    (
        mesh, aMesh, membraneProperties, material,
        material.eos().rho(p, T), T, p, h
    );
    if (!sheet.bendingActive())
    {
        FatalIOErrorInFunction(membraneProperties)
            << "Entry bending of " << membraneProperties.name()
            << ": none; the patch test needs a bending model"
            << exit(FatalIOError);
    }

    // The cylinder: X along the arc from the reference's x minimum, the
    // sheet bending towards +z
    const pointField& X0 = sheet.referencePoints();
    const scalar xMin = min(X0.component(vector::X));
    pointField x(X0);
    forAll(x, i)
    {
        const scalar s = X0[i].x() - xMin;
        x[i].x() = xMin + Foam::sin(kappa*s)/kappa;
        x[i].z() = X0[i].z() + (1 - Foam::cos(kappa*s))/kappa;
    }
    const vectorField v(x.size(), Zero);
    sheet.setTrialState(x, v, runTime.value());

    vectorField f(x.size(), Zero);
    scalar W = 0, P = 0;
    sheet.bending().addForces(x, v, f, W, P);
    const List<symmTensor2D> k(sheet.bending().faceCurvature(x));

    scalar A = 0;
    forAll(aMesh.S(), facei)
    {
        A += aMesh.S()[facei];
    }

    scalar trMin = GREAT, trMax = -GREAT, detMax = 0;
    forAll(k, facei)
    {
        const scalar tr = k[facei].xx() + k[facei].yy();
        const scalar det =
            k[facei].xx()*k[facei].yy() - sqr(k[facei].xy());
        trMin = min(trMin, tr);
        trMax = max(trMax, tr);
        detMax = max(detMax, mag(det));
    }

    boolList boundary(x.size(), false);
    for (const label pointi : aMesh.patch().boundaryPoints())
    {
        boundary[pointi] = true;
    }
    scalar fInterior = 0, fBoundary = 0;
    forAll(f, i)
    {
        (boundary[i] ? fBoundary : fInterior) =
            max(boundary[i] ? fBoundary : fInterior, mag(f[i]));
    }

    // Per face (file faceCurvature of the case): on a boundary edge?
    // (its curvature misses that edge's hinge: free), reference area,
    // curvature xx xy yy in the face's reference basis
    boolList edgeFace(aMesh.nFaces(), false);
    for
    (
        label edgei = aMesh.nInternalEdges();
        edgei < aMesh.nEdges();
        ++edgei
    )
    {
        edgeFace[aMesh.edgeOwner()[edgei]] = true;
    }
    OFstream os(runTime.path()/"faceCurvature");
    os  << "# boundaryEdge area kxx kxy kyy" << nl;
    forAll(k, facei)
    {
        os  << label(edgeFace[facei]) << ' ' << aMesh.S()[facei] << ' '
            << k[facei].xx() << ' ' << k[facei].xy() << ' '
            << k[facei].yy() << nl;
    }

    Info<< nl << "kappa " << kappa << nl
        << "reference area " << A << nl
        << "bending energy " << W << nl
        << "face curvature trace min " << trMin << nl
        << "face curvature trace max " << trMax << nl
        << "face curvature determinant max " << detMax << nl
        << "bending force interior max " << fInterior << nl
        << "bending force boundary max " << fBoundary << nl
        << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
