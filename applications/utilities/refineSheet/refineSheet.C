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
    refineSheet

Group
    formFlowFoam utilities

Description
    Refinement event of membraneFormingFoam (see Foam::sheetRefinement):
    splits the faces of the sheet whose normal turns by more than maxAngle
    to a neighbour's (level below maxLevel) at the selected (latest) time
    and writes, into that time directory, the refined sheet:

    - polyMesh (points: the current configuration; points0: the
      reference one; faces, owner, neighbour, boundary): the one-cell
      thick volume mesh rebuilt from the refined mid-surface, the side
      faces in the patch of their parent's (the clamp stays clamped);
    - faMesh (faceLabels, faBoundary from constant/faMesh/faMeshDefinition,
      faceLevel: the refinement level of every face);
    - every area field of the time, mapped (children inherit);
    - uniform/membraneState mapped, marked "refined": the nodes'
      reference and current positions, velocities and contact state (a
      new node stuck when all its parents are stuck to the same tool, at
      the mapped position), the faces' reference thickness, temperature,
      crystallinity, heat layers and fibre orientation (inherited); the
      stresses and forces are recomputed by the solver at the restart.

    One line per event is appended to postProcessing/refinement/faces.dat
    (faces before and after, the sheet volume sum(h0 A0) and sum(h A)
    before and after).  membraneFormingFoam then continues from the time
    (startFrom latestTime): the restart path of a written time, so that
    an event costs one write, one rebuild and one solver start-up.

Usage
    refineSheet [-latestTime | -time T]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "numberScan.H"
#include "caseLock.H"
#include "faCFD.H"
#include "timeSelector.H"
#include "IFstream.H"
#include "membraneInputCheck.H"
#include "OFstream.H"
#include "pointIOField.H"
#include "labelIOList.H"
#include "edgeHashes.H"
#include "IOobjectList.H"
#include "sheetRefinement.H"

#include <algorithm>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Map the area fields of one type onto the refined faMesh and write them
template<class Type>
void mapAreaFields
(
    const IOobjectList& objects,
    const fvMesh& oldMesh,
    const faMesh& oldAMesh,
    const polyMesh& newMesh,
    const faMesh& newAMesh,
    const labelList& faceParent
)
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
                oldMesh.time().timeName(),
                oldMesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            ),
            oldAMesh
        );

        fieldType newField
        (
            IOobject
            (
                name,
                oldMesh.time().timeName(),
                newMesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            newAMesh,
            dimensioned<Type>("zero", oldField.dimensions(), Zero),
            oldField.boundaryField().types()
        );
        newField.primitiveFieldRef() =
            sheetRefinement::mapFaces(oldField.primitiveField(), faceParent);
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


//- Map a face list of the state: children inherit their parent's entries
//  (blocks of n = size/nFaces entries per face)
template<class Type>
void mapFaceEntry
(
    dictionary& state,
    const word& key,
    const label nFaces,
    const labelList& faceParent
)
{
    if (!state.found(key))
    {
        return;
    }
    const List<Type> old(state.get<List<Type>>(key));
    if (old.size() % max(nFaces, 1))
    {
        FatalIOErrorInFunction(state)
            << "Entry " << key << " of the sheet state has " << old.size()
            << " values, not a multiple of the " << nFaces << " faces"
            << exit(FatalIOError);
    }
    const label n = old.size()/max(nFaces, 1);
    List<Type> mapped(n*faceParent.size());
    forAll(faceParent, facei)
    {
        for (label j = 0; j < n; ++j)
        {
            mapped[n*facei + j] = old[n*faceParent[facei] + j];
        }
    }
    state.set(key, mapped);
}


//- Node values in the order of the local points of the new faMesh
template<class Type>
List<Type> localOrder(const UList<Type>& values, const labelList& meshPoints)
{
    List<Type> result(meshPoints.size());
    forAll(meshPoints, i)
    {
        result[i] = values[meshPoints[i]];
    }
    return result;
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Refinement event of membraneFormingFoam: split the sheet's faces "
        "above the angle criterion at the selected time, write the refined "
        "sheet (polyMesh, faMesh, fields, state) into that time"
    );
    timeSelector::addOptions(false, false);
    argList::noParallel();

    #include "setRootCase.H"

    // Numbers beyond a double in the case's files (a sigFpe in OpenFOAM's
    // reader), then the case's lock: no second run writes into it
    formFlow::numberScan::checkCase(args);
    formFlow::caseLock caseLock(args);
    #include "createTime.H"

    const instantList times = timeSelector::select0(runTime, args);
    runTime.setTime(times.last(), times.size() - 1);
    const word timeName(runTime.timeName());

    Info<< "Refinement event at time " << timeName << nl << endl;

    IOdictionary membraneProperties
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
    autoPtr<sheetRefinement> refinementPtr
    (
        sheetRefinement::New(membraneProperties)
    );
    if (!refinementPtr.valid())
    {
        FatalIOErrorInFunction(membraneProperties)
            << "No sub-dictionary refinement in "
            << membraneProperties.objectPath() << ": nothing to refine"
            << exit(FatalIOError);
    }
    const sheetRefinement& refinement = refinementPtr();

    const fileName stateFile(runTime.timePath()/"uniform"/"membraneState");
    if (!isFile(stateFile))
    {
        FatalErrorInFunction
            << "No sheet state " << stateFile << ": refineSheet refines a "
            << "time written by membraneFormingFoam" << exit(FatalError);
    }
    dictionary state;
    {
        IFstream is(stateFile);
        state.read(is);
    }

    // A diverged or incomplete source time is refused (issue 17): every
    // number of the state finite and in range, and the fields of the
    // write present
    membraneInputCheck::checkRestartState(state, stateFile);
    for (const word& f : wordList({"h", "lambda1", "lambda2"}))
    {
        if (!isFile(runTime.timePath()/f))
        {
            FatalErrorInFunction
                << "Time " << timeName << " has the sheet state "
                << stateFile << " but no field " << runTime.timePath()/f
                << ": an incomplete write, not refined" << exit(FatalError);
        }
    }

    // The sheet before the event
    fvMesh mesh
    (
        IOobject
        (
            polyMesh::defaultRegion,
            timeName,
            runTime,
            IOobject::MUST_READ
        )
    );
    faMesh aMesh(mesh);

    const faceList& faces = aMesh.patch().localFaces();
    const labelList& meshPoints = aMesh.patch().meshPoints();
    const label nNodes = meshPoints.size();
    const label nFaces = faces.size();

    const pointField X0(state.get<pointField>("X0"));
    const pointField x(state.get<pointField>("x"));
    if (X0.size() != nNodes || x.size() != nNodes)
    {
        FatalIOErrorInFunction(state)
            << "The sheet state " << stateFile << " has " << x.size()
            << " nodes, the faMesh " << nNodes << exit(FatalIOError);
    }

    const labelList level
    (
        sheetRefinement::readFaceLevels(mesh, nFaces)
    );

    const boolList marked
    (
        refinement.markFaces
        (
            x,
            faces,
            sheetRefinement::faceNeighbours(faces),
            level
        )
    );
    const label nMarked = std::count(marked.begin(), marked.end(), true);

    Info<< "Faces: " << nFaces << ", marked above "
        << refinement.maxAngle()*180/constant::mathematical::pi
        << " degrees below level " << refinement.maxLevel() << ": "
        << nMarked << endl;

    if (nMarked == 0)
    {
        Info<< "Nothing to refine: time " << timeName << " unchanged"
            << nl << "End\n" << endl;
        return 0;
    }

    faceList newFaces;
    labelList newLevel, faceParent;
    List<sheetRefinement::nodeWeightList> weights;
    const label nSplit = refinement.refine
    (
        X0, faces, level, marked, newFaces, newLevel, faceParent, weights
    );
    const label nNew = weights.size();
    const pointField X0n(sheetRefinement::mapNodes(X0, weights));
    const pointField xn(sheetRefinement::mapNodes(x, weights));

    Info<< "Split " << nSplit << " faces: " << nFaces << " -> "
        << newFaces.size() << " faces, " << nNodes << " -> " << nNew
        << " nodes" << endl;


    // The sheet volume: the material sum(h0 A0) on the reference, sum(h A)
    // with the current areas and the written thickness (children keep
    // their parent's)
    const scalarField h0(state.get<scalarField>("h0"));
    scalar V0Before = 0;
    scalar V0After = 0;
    scalar VBefore = 0;
    scalar VAfter = 0;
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

    // The old volume mesh: the point across the sheet of every node, its
    // offset in the current and the reference configuration, the patch
    // of every side (boundary edge) and of the back of every face

    boolList onSheet(mesh.nPoints(), false);
    for (const label pointi : meshPoints)
    {
        onSheet[pointi] = true;
    }
    labelList opposite(nNodes, -1);
    forAll(meshPoints, i)
    {
        for (const label pointj : mesh.pointPoints()[meshPoints[i]])
        {
            if (!onSheet[pointj])
            {
                opposite[i] = pointj;
            }
        }
        if (opposite[i] < 0)
        {
            FatalErrorInFunction
                << "The volume mesh of the sheet must be one cell thick"
                << exit(FatalError);
        }
    }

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

    polyMesh newMesh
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
    );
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

    faMesh newAMesh(newMesh, fileName("faMeshDefinition"));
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
        newLevel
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
        mapAreaFields<scalar>
            (objects, mesh, aMesh, newMesh, newAMesh, faceParent);
        mapAreaFields<vector>
            (objects, mesh, aMesh, newMesh, newAMesh, faceParent);
        mapAreaFields<symmTensor>
            (objects, mesh, aMesh, newMesh, newAMesh, faceParent);
        mapAreaFields<tensor>
            (objects, mesh, aMesh, newMesh, newAMesh, faceParent);
    }


    // The state, nodes in the order of the new faMesh
    state.set("X0", localOrder(X0n, newMeshPoints));
    state.set("x", localOrder(xn, newMeshPoints));
    state.set
    (
        "v",
        localOrder
        (
            sheetRefinement::mapNodes(state.get<vectorField>("v"), weights)(),
            newMeshPoints
        )
    );

    {
        const labelList tool(state.get<labelList>("nodeTool"));
        const vectorField stick(state.get<vectorField>("stickPosition"));
        const scalarField tc(state.get<scalarField>("nodeContactTime"));
        const vectorField nc(state.get<vectorField>("nodeContactNormal"));

        labelList toolN(nNew, -1);
        vectorField stickN(nNew, Zero);
        scalarField tcN(nNew, -1);
        vectorField ncN(nNew, Zero);
        label nStuckNew = 0;
        forAll(weights, i)
        {
            const sheetRefinement::nodeWeightList& w = weights[i];
            label k = tool[w[0].first()];
            scalar tFirst = 0;
            bool touched = true;
            vector nSum(Zero);
            for (const auto& wj : w)
            {
                const label j = wj.first();
                if (tool[j] != k)
                {
                    k = -1;
                }
                touched = touched && tc[j] >= 0;
                tFirst = max(tFirst, tc[j]);
                stickN[i] += wj.second()*stick[j];
                nSum += wj.second()*nc[j];
            }
            toolN[i] = k;
            if (touched)
            {
                tcN[i] = tFirst;
                ncN[i] = nSum/max(mag(nSum), VSMALL);
            }
            if (k >= 0 && w.size() > 1)
            {
                ++nStuckNew;
            }
        }
        state.set("nodeTool", localOrder(toolN, newMeshPoints));
        state.set("stickPosition", localOrder(stickN, newMeshPoints));
        state.set("nodeContactTime", localOrder(tcN, newMeshPoints));
        state.set("nodeContactNormal", localOrder(ncN, newMeshPoints));
        Info<< "New nodes in contact (all parents on the same tool): "
            << nStuckNew << endl;
    }

    // Face entries: children inherit
    mapFaceEntry<scalar>(state, "h0", nFaces, faceParent);
    mapFaceEntry<scalar>(state, "faceT", nFaces, faceParent);
    mapFaceEntry<scalar>(state, "faceX", nFaces, faceParent);
    mapFaceEntry<bool>(state, "faceFrozen", nFaces, faceParent);
    mapFaceEntry<tensor>(state, "faceFmolten", nFaces, faceParent);
    mapFaceEntry<scalar>(state, "heatLayerT", nFaces, faceParent);
    mapFaceEntry<scalar>(state, "heatTheta", nFaces, faceParent);
    mapFaceEntry<scalar>(state, "heatTplus", nFaces, faceParent);
    mapFaceEntry<scalar>(state, "heatTminus", nFaces, faceParent);
    mapFaceEntry<symmTensor>(state, "A", nFaces, faceParent);
    mapFaceEntry<tensor>(state, "FOld", nFaces, faceParent);

    // Recomputed by the solver from the positions
    for
    (
        const word key
      : {"fInt", "fExt", "nodeArea", "triC", "triS", "triEta"}
    )
    {
        state.remove(key);
    }
    state.set("refined", true);

    {
        OFstream os(stateFile + ".tmp");
        os.precision(17);
        os  << "// membraneFormingFoam restart state at time " << timeName
            << ", refined by refineSheet" << nl;
        state.write(os, false);
    }
    mv(stateFile + ".tmp", stateFile);


    {
        const fileName dir(runTime.globalPath()/"postProcessing"/"refinement");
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

    Info<< nl << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime.elapsedClockTime() << " s"
        << nl << nl << "End\n" << endl;

    return 0;
}


// ************************************************************************* //
