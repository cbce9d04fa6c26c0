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

#include "sheetRefinement.H"
#include "coefficients.H"
#include "keywordCheck.H"
#include "edgeHashes.H"
#include "HashTable.H"
#include "mathematicalConstants.H"
#include "faMesh.H"
#include "labelIOList.H"
#include "pointIOField.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sheetRefinement, 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::sheetRefinement::isMidNode
(
    const face& f,
    const label k,
    const pointField& X0
)
{
    const point& a = X0[f.prevLabel(k)];
    const point& b = X0[f.nextLabel(k)];
    return mag(X0[f[k]] - 0.5*(a + b)) < 1e-6*mag(b - a);
}


void Foam::sheetRefinement::faceCorners
(
    const face& f,
    const pointField& X0,
    DynamicList<label>& corners,
    DynamicList<label>& mids
)
{
    corners.clear();
    mids.clear();

    boolList isMid(f.size());
    forAll(f, k)
    {
        isMid[k] = isMidNode(f, k, X0);
    }

    // Start at a corner
    label k0 = 0;
    while (k0 < f.size() && isMid[k0])
    {
        ++k0;
    }
    if (k0 == f.size())
    {
        return;
    }

    for (label j = 0; j < f.size(); ++j)
    {
        const label k = (k0 + j) % f.size();
        if (isMid[k])
        {
            mids.last() = f[k];
        }
        else
        {
            corners.append(f[k]);
            mids.append(-1);
        }
    }
}


namespace Foam
{

//- The faces sharing an edge with each face
static labelListList edgeNeighbours(const faceList& faces)
{
    EdgeMap<DynamicList<label>> edgeFaces(4*faces.size());
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        forAll(f, k)
        {
            edgeFaces(edge(f[k], f.nextLabel(k))).append(facei);
        }
    }

    labelListList nbr(faces.size());
    forAll(faces, facei)
    {
        DynamicList<label> n;
        const face& f = faces[facei];
        forAll(f, k)
        {
            for (const label g : edgeFaces[edge(f[k], f.nextLabel(k))])
            {
                if (g != facei && !n.found(g))
                {
                    n.append(g);
                }
            }
        }
        nbr[facei].transfer(n);
    }
    return nbr;
}

} // End namespace Foam


void Foam::sheetRefinement::splitLowestLevel
(
    const pointField& X0,
    const faceList& faces,
    const labelList& level,
    const boolList& marked,
    faceList& newFaces,
    labelList& newLevel,
    boolList& newMarked,
    labelList& faceParent,
    List<nodeWeightList>& nodeWeights
)
{
    label lmin = labelMax;
    forAll(faces, facei)
    {
        if (marked[facei])
        {
            lmin = min(lmin, level[facei]);
        }
    }

    DynamicList<nodeWeightList> weights(X0.size());
    forAll(X0, i)
    {
        weights.append(nodeWeightList(1, Tuple2<label, scalar>(i, 1)));
    }

    auto addNode = [&](const labelUList& parents)
    {
        nodeWeightList w(parents.size());
        forAll(parents, j)
        {
            w[j] = Tuple2<label, scalar>(parents[j], 1.0/parents.size());
        }
        weights.append(w);
        return label(weights.size() - 1);
    };

    // New mid-edge nodes by the corners of their edge
    EdgeMap<label> midOf(4*faces.size());

    DynamicList<face> fs(faces.size() + 3*faces.size());
    DynamicList<label> lev(fs.capacity());
    DynamicList<label> mark(fs.capacity());
    DynamicList<label> parent(fs.capacity());

    DynamicList<label> corners, mids;
    boolList split(faces.size(), false);

    forAll(faces, facei)
    {
        if (!marked[facei] || level[facei] != lmin)
        {
            continue;
        }

        const face& f = faces[facei];
        faceCorners(f, X0, corners, mids);

        const label n = corners.size();
        if (n != 3 && n != 4)
        {
            WarningInFunction
                << "Face " << facei << " has " << n << " corners: only "
                << "quads and triangles are split; kept" << endl;
            continue;
        }
        split[facei] = true;

        // The mid-edge nodes: the face's own, those of a neighbour split
        // in this pass, or new ones
        forAll(corners, k)
        {
            if (mids[k] < 0)
            {
                const edge e(corners[k], corners[(k + 1) % n]);
                auto iter = midOf.find(e);
                if (iter.found())
                {
                    mids[k] = *iter;
                }
                else
                {
                    mids[k] = addNode(labelList({e.first(), e.second()}));
                    midOf.insert(e, mids[k]);
                }
            }
        }

        auto addFace = [&](const face& child)
        {
            fs.append(child);
            lev.append(lmin + 1);
            mark.append(0);
            parent.append(facei);
        };

        if (n == 4)
        {
            const label c = addNode(labelList(corners));
            addFace(face({corners[0], mids[0], c, mids[3]}));
            addFace(face({mids[0], corners[1], mids[1], c}));
            addFace(face({c, mids[1], corners[2], mids[2]}));
            addFace(face({mids[3], c, mids[2], corners[3]}));
        }
        else
        {
            addFace(face({corners[0], mids[0], mids[2]}));
            addFace(face({mids[0], corners[1], mids[1]}));
            addFace(face({mids[2], mids[1], corners[2]}));
            addFace(face({mids[0], mids[1], mids[2]}));
        }
    }

    nodeWeights.transfer(weights);
    const pointField newX0(mapNodes(X0, nodeWeights));

    // The faces kept: the new mid-edge nodes of their edges inserted, and
    // the polygons ordered from a mid-edge node
    forAll(faces, facei)
    {
        if (split[facei])
        {
            continue;
        }

        const face& f = faces[facei];
        DynamicList<label> verts(2*f.size());
        forAll(f, k)
        {
            verts.append(f[k]);
            auto iter = midOf.find(edge(f[k], f.nextLabel(k)));
            if (iter.found())
            {
                verts.append(*iter);
            }
        }

        face nf(verts);
        if (nf.size() > f.size() || nf.size() > 4)
        {
            forAll(nf, k)
            {
                if (isMidNode(nf, k, newX0))
                {
                    face rotated(nf.size());
                    forAll(nf, j)
                    {
                        rotated[j] = nf[(k + j) % nf.size()];
                    }
                    nf.transfer(rotated);
                    break;
                }
            }
        }

        fs.append(nf);
        lev.append(level[facei]);
        mark.append(marked[facei]);
        parent.append(facei);
    }

    newFaces.transfer(fs);
    newLevel.transfer(lev);
    newMarked.setSize(mark.size());
    forAll(mark, i)
    {
        newMarked[i] = mark[i];
    }
    faceParent.transfer(parent);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetRefinement::sheetRefinement(const dictionary& dict)
:
    maxAngle_
    (
        formFlow::readBoundedCoeff(dict, "maxAngle", SMALL, 90, 7)
       *constant::mathematical::pi/180
    ),
    maxLevel_(formFlow::readCount(dict, "maxLevel", 2, 0)),
    checkInterval_(formFlow::readNonNegativeCoeff(dict, "checkInterval", 0))
{
    // An unknown entry (a typo: maxLevle) is an error naming the nearest
    formFlow::keywordCheck::check
    (
        dict,
        {"maxAngle", "maxLevel", "checkInterval"}
    );

    if (maxLevel_ > 8)
    {
        FatalIOErrorInFunction(dict)
            << "Entry maxLevel " << maxLevel_ << " of " << dict.name()
            << " must be at most 8 (each level multiplies the faces by 4)"
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::sheetRefinement> Foam::sheetRefinement::New
(
    const dictionary& properties
)
{
    if (!properties.found("refinement"))
    {
        Info<< "Sheet refinement: off (no sub-dictionary refinement)"
            << endl;
        return nullptr;
    }
    if (!properties.isDict("refinement"))
    {
        FatalIOErrorInFunction(properties)
            << "Entry refinement of " << properties.name()
            << " must be a sub-dictionary { maxAngle ..; maxLevel ..; "
            << "checkInterval ..; }" << exit(FatalIOError);
    }
    Info<< "Sheet refinement:" << endl;
    return autoPtr<sheetRefinement>::New(properties.subDict("refinement"));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::sheetRefinement::readFaceLevels
(
    const polyMesh& mesh,
    const label nFaces
)
{
    IOobject levelIO
    (
        "faceLevel",
        mesh.facesInstance(),
        faMesh::meshSubDir,
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!levelIO.typeHeaderOk<labelIOList>(true))
    {
        return labelList(nFaces, 0);
    }

    const labelList level = labelIOList(levelIO);
    if (level.size() != nFaces)
    {
        FatalErrorInFunction
            << "The face levels " << levelIO.objectPath() << " have "
            << level.size() << " entries for " << nFaces << " faces"
            << exit(FatalError);
    }
    return level;
}


Foam::tmp<Foam::pointField> Foam::sheetRefinement::readReferencePoints
(
    const polyMesh& mesh
)
{
    IOobject pointsIO
    (
        "points0",
        mesh.facesInstance(),
        polyMesh::meshSubDir,
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!pointsIO.typeHeaderOk<pointIOField>(true))
    {
        pointsIO = IOobject
        (
            "points",
            mesh.time().constant(),
            polyMesh::meshSubDir,
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
    }
    return tmp<pointField>::New(pointIOField(pointsIO));
}


Foam::labelListList Foam::sheetRefinement::faceNeighbours
(
    const faceList& faces
)
{
    return edgeNeighbours(faces);
}


Foam::tmp<Foam::vectorField> Foam::sheetRefinement::faceNormals
(
    const pointField& x,
    const faceList& faces
)
{
    auto tn = tmp<vectorField>::New(faces.size());
    vectorField& n = tn.ref();
    forAll(faces, facei)
    {
        const vector a = faces[facei].areaNormal(x);
        n[facei] = a/max(mag(a), VSMALL);
    }
    return tn;
}


Foam::tmp<Foam::scalarField> Foam::sheetRefinement::neighbourAngles
(
    const pointField& x,
    const faceList& faces,
    const labelListList& faceFaces
)
{
    const vectorField n(faceNormals(x, faces));
    auto tangle = tmp<scalarField>::New(faces.size(), 0);
    scalarField& angle = tangle.ref();
    forAll(faces, facei)
    {
        for (const label g : faceFaces[facei])
        {
            const scalar c = max(min(n[facei] & n[g], 1), -1);
            angle[facei] = max(angle[facei], Foam::acos(c));
        }
    }
    return tangle;
}


Foam::boolList Foam::sheetRefinement::markFaces
(
    const pointField& x,
    const faceList& faces,
    const labelListList& faceFaces,
    const labelList& level
) const
{
    const scalarField angle(neighbourAngles(x, faces, faceFaces));
    boolList marked(faces.size(), false);
    forAll(faces, facei)
    {
        marked[facei] = angle[facei] > maxAngle_ && level[facei] < maxLevel_;
    }
    return marked;
}


Foam::label Foam::sheetRefinement::refine
(
    const pointField& X0,
    const faceList& faces,
    const labelList& level,
    const boolList& marked,
    faceList& newFaces,
    labelList& newLevel,
    labelList& faceParent,
    List<nodeWeightList>& nodeWeights
) const
{
    faceList curFaces(faces);
    labelList curLevel(level);
    boolList curMarked(marked);
    labelList curParent(identity(faces.size()));
    pointField curX0(X0);
    nodeWeights.setSize(X0.size());
    forAll(X0, i)
    {
        nodeWeights[i] = nodeWeightList(1, Tuple2<label, scalar>(i, 1));
    }

    label nSplit = 0;

    for (label pass = 0; pass < 4*(maxLevel_ + 1); ++pass)
    {
        forAll(curMarked, facei)
        {
            curMarked[facei] =
                curMarked[facei] && curLevel[facei] < maxLevel_;
        }

        // Extend the marks: the coarser neighbours of a marked face (2:1
        // balance), and the faces that would keep three or more
        // mid-edge nodes
        const labelListList nbr(edgeNeighbours(curFaces));
        for (bool changed = true; changed; )
        {
            changed = false;
            forAll(curFaces, facei)
            {
                if (!curMarked[facei])
                {
                    continue;
                }
                for (const label g : nbr[facei])
                {
                    if (!curMarked[g] && curLevel[g] < curLevel[facei])
                    {
                        curMarked[g] = true;
                        changed = true;
                    }
                }
            }

            DynamicList<label> corners, mids;
            forAll(curFaces, facei)
            {
                if (curMarked[facei] || curLevel[facei] >= maxLevel_)
                {
                    continue;
                }
                const face& f = curFaces[facei];
                faceCorners(f, curX0, corners, mids);

                label nMid = 0;
                forAll(corners, k)
                {
                    if (mids[k] >= 0)
                    {
                        ++nMid;
                        continue;
                    }
                    const edge e(corners[k], corners[(k + 1) % corners.size()]);
                    for (const label g : nbr[facei])
                    {
                        if
                        (
                            curMarked[g] && curLevel[g] == curLevel[facei]
                         && curFaces[g].which(e.first()) >= 0
                         && curFaces[g].which(e.second()) >= 0
                        )
                        {
                            ++nMid;
                            break;
                        }
                    }
                }
                if (nMid >= 3)
                {
                    curMarked[facei] = true;
                    changed = true;
                }
            }
        }

        if (!curMarked.found(true))
        {
            break;
        }

        faceList fs;
        labelList lev, parent;
        boolList mark;
        List<nodeWeightList> w;
        splitLowestLevel
        (
            curX0, curFaces, curLevel, curMarked, fs, lev, mark, parent, w
        );

        nSplit += (fs.size() - curFaces.size())/3;

        // Compose the node weights with those of the earlier passes
        List<nodeWeightList> composed(w.size());
        forAll(w, i)
        {
            Map<scalar> sum;
            for (const Tuple2<label, scalar>& wj : w[i])
            {
                for (const Tuple2<label, scalar>& wk : nodeWeights[wj.first()])
                {
                    sum(wk.first()) += wj.second()*wk.second();
                }
            }
            nodeWeightList& c = composed[i];
            c.setSize(sum.size());
            label j = 0;
            for (const label k : sum.sortedToc())
            {
                c[j++] = Tuple2<label, scalar>(k, sum[k]);
            }
        }
        nodeWeights.transfer(composed);

        forAll(parent, facei)
        {
            parent[facei] = curParent[parent[facei]];
        }

        curFaces.transfer(fs);
        curLevel.transfer(lev);
        curMarked.transfer(mark);
        curParent.transfer(parent);
        curX0 = mapNodes(X0, nodeWeights);
    }

    newFaces.transfer(curFaces);
    newLevel.transfer(curLevel);
    faceParent.transfer(curParent);

    return nSplit;
}


// ************************************************************************* //
