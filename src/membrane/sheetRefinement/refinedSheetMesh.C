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

#include "refinedSheetMesh.H"
#include "membraneSheet.H"
#include "areaFields.H"
#include "IOobjectList.H"
#include "OFstream.H"
#include "pointIOField.H"
#include "labelIOList.H"
#include "edgeHashes.H"
#include "HashSet.H"
#include "mathematicalConstants.H"

#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
void Foam::refinedSheetMesh::mapAreaFields(const IOobjectList& objects) const
{
    typedef GeometricField<Type, faPatchField, areaMesh> fieldType;

    const wordList names(objects.sortedNames(fieldType::typeName));
    for (const word& name : names)
    {
        const fieldType oldField
        (
            IOobject
            (
                name,
                mesh_.time().timeName(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            ),
            aMesh_
        );

        fieldType newField
        (
            IOobject
            (
                name,
                mesh_.time().timeName(),
                newMeshPtr_(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            newAMeshPtr_(),
            dimensioned<Type>("zero", oldField.dimensions(), Zero),
            oldField.boundaryField().types()
        );
        newField.primitiveFieldRef() =
            sheetRefinement::mapFaces(oldField.primitiveField(), faceParent_);
        newField.correctBoundaryConditions();
        forAll(newField.boundaryField(), patchi)
        {
            faPatchField<Type>& pf = newField.boundaryFieldRef()[patchi];
            if (pf.type() == "calculated")
            {
                pf == pf.patchInternalField();
            }
        }
        newField.write();
        Info<< "    mapped " << fieldType::typeName << ' ' << name << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::refinedSheetMesh::refinedSheetMesh
(
    const fvMesh& mesh,
    const faMesh& aMesh,
    const sheetRefinement& refinement,
    const pointField& X0,
    const pointField& x
)
:
    mesh_(mesh),
    aMesh_(aMesh),
    X0_(X0),
    x_(x),
    nMarked_(0),
    nSplit_(0),
    V0Before_(0),
    V0After_(0),
    VBefore_(0),
    VAfter_(0)
{
    const faceList& faces = aMesh_.patch().localFaces();
    const label nNodes = aMesh_.patch().meshPoints().size();
    const label nFaces = faces.size();

    if (X0_.size() != nNodes || x_.size() != nNodes)
    {
        FatalErrorInFunction
            << "The sheet state has " << x_.size()
            << " nodes, the faMesh " << nNodes << exit(FatalError);
    }

    level_ = sheetRefinement::readFaceLevels(mesh_, nFaces);

    marked_ = refinement.markFaces
    (
        x_,
        faces,
        sheetRefinement::faceNeighbours(faces),
        level_
    );
    nMarked_ = std::count(marked_.begin(), marked_.end(), true);

    Info<< "Faces: " << nFaces << ", marked above "
        << refinement.maxAngle()*180/constant::mathematical::pi
        << " degrees below level " << refinement.maxLevel() << ": "
        << nMarked_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::refinedSheetMesh::refine
(
    const sheetRefinement& refinement,
    const scalarField& h0
)
{
    const faceList& faces = aMesh_.patch().localFaces();
    const label nNodes = aMesh_.patch().meshPoints().size();
    const label nFaces = faces.size();
    const word timeName(mesh_.time().timeName());
    const pointField& X0 = X0_;
    const pointField& x = x_;

    nSplit_ = refinement.refine
    (
        X0, faces, level_, marked_,
        newFaces_, newLevel_, faceParent_, weights_
    );
    const label nNew = weights_.size();
    X0n_ = sheetRefinement::mapNodes(X0, weights_);
    xn_ = sheetRefinement::mapNodes(x, weights_);

    Info<< "Split " << nSplit_ << " faces: " << nFaces << " -> "
        << newFaces_.size() << " faces, " << nNodes << " -> " << nNew
        << " nodes" << endl;

    // The sheet volume: the material sum(h0 A0) on the reference, sum(h A)
    // with the current areas and the written thickness (children keep
    // their parent's)
    const faceList& newFaces = newFaces_;
    const labelList& faceParent = faceParent_;
    const pointField& X0n = X0n_;
    const pointField& xn = xn_;
    scalar& V0Before = V0Before_;
    scalar& V0After = V0After_;
    scalar& VBefore = VBefore_;
    scalar& VAfter = VAfter_;
    const fvMesh& mesh = mesh_;
    const faMesh& aMesh = aMesh_;
    {
        const areaScalarField hOld
        (
            IOobject
            (
                "h",
                timeName,
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            ),
            aMesh
        );
        forAll(faces, facei)
        {
            V0Before += h0[facei]*faces[facei].mag(X0);
            VBefore += hOld[facei]*faces[facei].mag(x);
        }
        forAll(newFaces, facei)
        {
            V0After += h0[faceParent[facei]]*newFaces[facei].mag(X0n);
            VAfter += hOld[faceParent[facei]]*newFaces[facei].mag(xn);
        }
    }

    Info<< "Sheet volume sum(h0 A0): " << V0Before << " -> " << V0After
        << " m3 (change " << (V0After - V0Before)/V0Before << ")" << nl
        << "Sheet volume sum(h A):   " << VBefore << " -> " << VAfter
        << " m3 (change " << (VAfter - VBefore)/VBefore << ")" << endl;
}


void Foam::refinedSheetMesh::write()
{
    const fvMesh& mesh = mesh_;
    const faMesh& aMesh = aMesh_;
    const Time& runTime = mesh_.time();
    const word timeName(runTime.timeName());
    const faceList& faces = aMesh.patch().localFaces();
    const labelList& meshPoints = aMesh.patch().meshPoints();
    const label nNodes = meshPoints.size();
    const label nFaces = faces.size();
    const pointField& X0 = X0_;
    const pointField& x = x_;
    const faceList& newFaces = newFaces_;
    const labelList& faceParent = faceParent_;
    const List<sheetRefinement::nodeWeightList>& weights = weights_;
    const label nNew = weights.size();
    const pointField& X0n = X0n_;
    const pointField& xn = xn_;

    // The old volume mesh: the point across the sheet of every node, its
    // offset in the current and the reference configuration, the patch
    // of every side (boundary edge) and of the back of every face

    boolList onSheet(mesh.nPoints(), false);
    for (const label pointi : meshPoints)
    {
        onSheet[pointi] = true;
    }
    const labelList opposite(membraneSheet::oppositePoints(mesh, meshPoints));

    const pointField refPoints
    (
        sheetRefinement::readReferencePoints(mesh)
    );

    vectorField dCur(nNodes);
    vectorField dRef(nNodes);
    forAll(meshPoints, i)
    {
        dCur[i] = mesh.points()[opposite[i]] - x[i];
        dRef[i] = refPoints[opposite[i]] - X0[i];
    }

    const labelList& sheetFaces = aMesh.faceLabels();
    const polyBoundaryMesh& oldPatches = mesh.boundaryMesh();
    const label sheetPatch = oldPatches.whichPatch(sheetFaces[0]);

    EdgeMap<label> edgePatch(4*nFaces);
    {
        const edgeList& pe = aMesh.patch().edges();
        for (label e = aMesh.patch().nInternalEdges(); e < pe.size(); ++e)
        {
            const label a = meshPoints[pe[e][0]];
            const label b = meshPoints[pe[e][1]];
            label patchi = -1;
            for (const label facei : mesh.pointFaces()[a])
            {
                const label pi = oldPatches.whichPatch(facei);
                if
                (
                    pi >= 0 && pi != sheetPatch
                 && mesh.faces()[facei].which(b) >= 0
                )
                {
                    patchi = pi;
                }
            }
            edgePatch.insert(pe[e], patchi);
        }
    }

    labelList backPatch(nFaces, -1);
    forAll(sheetFaces, fi)
    {
        const cell& c = mesh.cells()[mesh.faceOwner()[sheetFaces[fi]]];
        for (const label facei : c)
        {
            const label pi = oldPatches.whichPatch(facei);
            if (pi < 0 || pi == sheetPatch)
            {
                continue;
            }
            bool bottom = true;
            for (const label pointi : mesh.faces()[facei])
            {
                bottom = bottom && !onSheet[pointi];
            }
            if (bottom)
            {
                backPatch[fi] = pi;
            }
        }
    }


    // The refined nodes (numbered as by refine)
    const vectorField dCurN(sheetRefinement::mapNodes(dCur, weights));
    const vectorField dRefN(sheetRefinement::mapNodes(dRef, weights));


    // The refined volume mesh: top points 0..nNew-1, bottom nNew..
    pointField newPoints(2*nNew);
    pointField newPoints0(2*nNew);
    forAll(xn, i)
    {
        newPoints[i] = xn[i];
        newPoints[nNew + i] = xn[i] + dCurN[i];
        newPoints0[i] = X0n[i];
        newPoints0[nNew + i] = X0n[i] + dRefN[i];
    }

    EdgeMap<DynamicList<label>> edgeFaces(4*newFaces.size());
    forAll(newFaces, facei)
    {
        const face& f = newFaces[facei];
        forAll(f, k)
        {
            edgeFaces(edge(f[k], f.nextLabel(k))).append(facei);
        }
    }

    // Internal faces (upper-triangular order) and side faces
    DynamicList<FixedList<label, 3>> internal;  // owner, neighbour, edge
    DynamicList<face> internalFaces;
    List<DynamicList<face>> patchFaces(oldPatches.size());
    List<DynamicList<label>> patchOwner(oldPatches.size());

    forAll(newFaces, facei)
    {
        const face& f = newFaces[facei];
        forAll(f, k)
        {
            const label a = f[k];
            const label b = f.nextLabel(k);
            const DynamicList<label>& ef = edgeFaces[edge(a, b)];
            const face side({b, a, nNew + a, nNew + b});

            if (ef.size() == 1)
            {
                // The old boundary edge that holds this one
                labelHashSet parents;
                for (const label n : {a, b})
                {
                    for (const auto& w : weights[n])
                    {
                        if (w.second() > 1e-12)
                        {
                            parents.insert(w.first());
                        }
                    }
                }
                const labelList p(parents.sortedToc());
                auto iter =
                    p.size() == 2
                  ? edgePatch.cfind(edge(p[0], p[1])) : edgePatch.cend();
                if (!iter.found() || *iter < 0)
                {
                    FatalErrorInFunction
                        << "No patch for the boundary edge " << a << ' '
                        << b << " of face " << facei << exit(FatalError);
                }
                patchFaces[*iter].append(side);
                patchOwner[*iter].append(facei);
            }
            else if (ef.size() == 2)
            {
                const label other = (ef[0] == facei ? ef[1] : ef[0]);
                if (facei < other)
                {
                    FixedList<label, 3> o;
                    o[0] = facei;
                    o[1] = other;
                    o[2] = internalFaces.size();
                    internal.append(o);
                    internalFaces.append(side);
                }
            }
            else
            {
                FatalErrorInFunction
                    << "Edge " << a << ' ' << b << " of the refined sheet "
                    << "has " << ef.size() << " faces" << exit(FatalError);
            }
        }
    }

    std::sort
    (
        internal.begin(),
        internal.end(),
        [](const FixedList<label, 3>& p, const FixedList<label, 3>& q)
        {
            return p[0] < q[0] || (p[0] == q[0] && p[1] < q[1]);
        }
    );

    forAll(newFaces, facei)
    {
        patchFaces[sheetPatch].append(newFaces[facei]);
        patchOwner[sheetPatch].append(facei);

        const face& f = newFaces[facei];
        face back(f.size());
        forAll(f, k)
        {
            back[k] = nNew + f[f.size() - 1 - k];
        }
        const label pi = backPatch[faceParent[facei]];
        patchFaces[pi].append(back);
        patchOwner[pi].append(facei);
    }

    label nAll = internal.size();
    forAll(patchFaces, pi)
    {
        nAll += patchFaces[pi].size();
    }
    faceList allFaces(nAll);
    labelList owner(nAll);
    labelList neighbour(internal.size());
    label n = 0;
    for (const FixedList<label, 3>& o : internal)
    {
        allFaces[n] = internalFaces[o[2]];
        owner[n] = o[0];
        neighbour[n] = o[1];
        ++n;
    }
    labelList patchStart(oldPatches.size());
    labelList patchSize(oldPatches.size());
    forAll(patchFaces, pi)
    {
        patchStart[pi] = n;
        patchSize[pi] = patchFaces[pi].size();
        forAll(patchFaces[pi], j)
        {
            allFaces[n] = patchFaces[pi][j];
            owner[n] = patchOwner[pi][j];
            ++n;
        }
    }

    newMeshPtr_.reset
    (
        new polyMesh
        (
            IOobject
            (
                polyMesh::defaultRegion,
                timeName,
                runTime,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE,
                false
            ),
            std::move(newPoints),
            std::move(allFaces),
            std::move(owner),
            std::move(neighbour)
        )
    );
    polyMesh& newMesh = newMeshPtr_();
    {
        List<polyPatch*> patches(oldPatches.size());
        forAll(oldPatches, pi)
        {
            patches[pi] = oldPatches[pi].clone
            (
                newMesh.boundaryMesh(),
                pi,
                patchSize[pi],
                patchStart[pi]
            ).ptr();
        }
        newMesh.addPatches(patches);
    }
    newMesh.setInstance(timeName);
    newMesh.write();

    pointIOField points0
    (
        IOobject
        (
            "points0",
            timeName,
            polyMesh::meshSubDir,
            newMesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        newPoints0
    );
    points0.write();

    newAMeshPtr_.reset(new faMesh(newMesh, fileName("faMeshDefinition")));
    const faMesh& newAMesh = newAMeshPtr_();
    newAMesh.write();

    // The faMesh faces are the sheet patch faces in order; its local
    // points are the top points in the order of appearance
    const labelList& newMeshPoints = newAMesh.patch().meshPoints();
    if
    (
        newAMesh.nFaces() != newFaces.size()
     || newMeshPoints.size() != nNew
    )
    {
        FatalErrorInFunction
            << "The refined faMesh has " << newAMesh.nFaces() << " faces and "
            << newMeshPoints.size() << " points, expected " << newFaces.size()
            << " and " << nNew << exit(FatalError);
    }

    labelIOList faceLevel
    (
        IOobject
        (
            "faceLevel",
            timeName,
            faMesh::meshSubDir,
            newMesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        newLevel_
    );
    faceLevel.note() = "refinement level of every face (refineSheet)";
    faceLevel.write();


    // The area fields of the time; the mesh flux of the moving volume mesh
    // (meshPhi) does not survive the change of topology
    {
        const IOobjectList objects(mesh, timeName);
        if (objects.found("meshPhi"))
        {
            rm(runTime.timePath()/"meshPhi");
        }
        mapAreaFields<scalar>(objects);
        mapAreaFields<vector>(objects);
        mapAreaFields<symmTensor>(objects);
        mapAreaFields<tensor>(objects);
    }
}


Foam::sheetStateMap Foam::refinedSheetMesh::stateMap() const
{
    return sheetStateMap
    (
        aMesh_.patch().meshPoints().size(),
        aMesh_.nFaces(),
        faceParent_,
        weights_,
        newAMeshPtr_().patch().meshPoints()
    );
}


void Foam::refinedSheetMesh::writeEvent(const fileName& dir) const
{
    const word timeName(mesh_.time().timeName());
    const label nFaces = aMesh_.nFaces();
    const label nMarked = nMarked_;
    const label nSplit = nSplit_;
    const faceList& newFaces = newFaces_;
    const label nNew = weights_.size();
    const scalar V0Before = V0Before_;
    const scalar V0After = V0After_;
    const scalar VBefore = VBefore_;
    const scalar VAfter = VAfter_;

    mkDir(dir);
    const fileName file(dir/"faces.dat");
    const bool exists = isFile(file);
    OFstream os
    (
        file,
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );
    os.precision(10);
    if (!exists)
    {
        os  << "# refinement events of the sheet (refineSheet)" << nl
            << "# time facesBefore marked split facesAfter "
            << "nodesAfter V0Before V0After VBefore VAfter" << nl;
    }
    os  << timeName << tab << nFaces << tab << nMarked << tab << nSplit
        << tab << newFaces.size() << tab << nNew << tab << V0Before
        << tab << V0After << tab << VBefore << tab << VAfter << endl;
}


// ************************************************************************* //
