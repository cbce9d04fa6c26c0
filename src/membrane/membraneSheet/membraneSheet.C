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

#include "membraneSheet.H"
#include "polymerMaterial.H"
#include "coefficients.H"
#include "keywordCheck.H"
#include "massScaling.H"
#include "sheetBending.H"
#include "syncTools.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(membraneSheet, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Principal stretches l1 >= l2 of a 2D right Cauchy-Green tensor
inline void principalStretches
(
    const Foam::symmTensor2D& C,
    Foam::scalar& l1,
    Foam::scalar& l2
)
{
    using namespace Foam;
    const scalar m = 0.5*(C.xx() + C.yy());
    const scalar r = Foam::sqrt(sqr(0.5*(C.xx() - C.yy())) + sqr(C.xy()));
    l1 = Foam::sqrt(m + r);
    l2 = Foam::sqrt(max(m - r, VSMALL));
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::labelList Foam::membraneSheet::oppositePoints
(
    const polyMesh& mesh,
    const labelList& meshPoints
)
{
    const labelListList& pointPoints = mesh.pointPoints();

    boolList onSheet(mesh.nPoints(), false);
    for (const label pointi : meshPoints)
    {
        onSheet[pointi] = true;
    }

    labelList opposite(meshPoints.size(), -1);

    forAll(meshPoints, i)
    {
        label nOpposite = 0;
        for (const label pointj : pointPoints[meshPoints[i]])
        {
            if (!onSheet[pointj])
            {
                opposite[i] = pointj;
                ++nOpposite;
            }
        }

        if (nOpposite != 1)
        {
            FatalErrorInFunction
                << "The volume mesh of the sheet must be one cell thick: "
                << "point " << meshPoints[i] << " of the faMesh patch has "
                << nOpposite << " edges leaving the patch (1 expected)"
                << exit(FatalError);
        }
    }

    return opposite;
}


void Foam::membraneSheet::findClamped()
{
    const labelList& meshPoints = aMesh_.patch().meshPoints();
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    boolList clampedMeshPoint(mesh_.nPoints(), false);

    const wordList patchNames
    (
        dict_.lookupOrDefault<wordList>("clampedPatches", wordList())
    );

    for (const word& name : patchNames)
    {
        const label patchi = pbm.findPatchID(name);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry clampedPatches: no patch " << name
                << " in the volume mesh; patches are " << pbm.names()
                << exit(FatalIOError);
        }
        for (const label pointi : pbm[patchi].meshPoints())
        {
            clampedMeshPoint[pointi] = true;
        }
    }

    const wordList zoneNames
    (
        dict_.lookupOrDefault<wordList>("clampedPointZones", wordList())
    );

    for (const word& name : zoneNames)
    {
        const label zonei = mesh_.pointZones().findZoneID(name);
        if (zonei < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry clampedPointZones: no point zone " << name
                << "; point zones are " << mesh_.pointZones().names()
                << exit(FatalIOError);
        }
        for (const label pointi : mesh_.pointZones()[zonei])
        {
            clampedMeshPoint[pointi] = true;
        }
    }

    // A node on a processor boundary is clamped if any copy is
    if (sheetNodes::parallel())
    {
        syncTools::syncPointList
        (
            mesh_, clampedMeshPoint, orEqOp<bool>(), false
        );
    }

    clamped_.setSize(meshPoints.size(), false);
    label nClamped = 0;
    forAll(meshPoints, i)
    {
        if (clampedMeshPoint[meshPoints[i]])
        {
            clamped_[i] = true;
            if (nodes_.counted(i))
            {
                ++nClamped;
            }
        }
    }
    reduce(nClamped, sumOp<label>());

    Info<< "Clamped nodes: " << nClamped << " of " << nodes_.nGlobal()
        << endl;

    // An unclamped sheet rests on or hangs from the tools (checked in the
    // constructor, once the tools are read)
    hasClamp_ = (nClamped > 0);
}


void Foam::membraneSheet::makeTriangles(const scalarField& h0)
{
    const faceList& faces = aMesh_.patch().localFaces();
    const vectorField& faceNormals = aMesh_.patch().faceNormals();

    DynamicList<FixedList<label, 3>> tris(4*faces.size());
    DynamicList<label> triFace(4*faces.size());
    DynamicList<scalar> weights(4*faces.size());

    auto addTri =
        [&](const label facei, const label a, const label b, const label c,
            const scalar w)
        {
            FixedList<label, 3> t;
            t[0] = a;
            t[1] = b;
            t[2] = c;
            tris.append(t);
            triFace.append(facei);
            weights.append(w);
        };

    forAll(faces, facei)
    {
        const face& f = faces[facei];
        if (f.size() == 4)
        {
            addTri(facei, f[0], f[1], f[2], 0.5);
            addTri(facei, f[0], f[2], f[3], 0.5);
            addTri(facei, f[0], f[1], f[3], 0.5);
            addTri(facei, f[1], f[2], f[3], 0.5);
        }
        else
        {
            for (label k = 1; k < f.size() - 1; ++k)
            {
                addTri(facei, f[0], f[k], f[k + 1], 1);
            }
        }
    }

    triPoints_.transfer(tris);
    triFace_.transfer(triFace);
    triWeight_.transfer(weights);

    const label nTri = triPoints_.size();
    triA0_.setSize(nTri);
    triH0_.setSize(nTri);
    triGrad_.setSize(nTri);
    triC_.setSize(nTri, symmTensor2D(1, 0, 1));
    triS_.setSize(nTri, symmTensor2D(Zero));
    triEta_.setSize(nTri, 0);

    faceE1_.setSize(faces.size());
    faceE2_.setSize(faces.size());
    faceN_.setSize(faces.size());
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        const vector N = faceNormals[facei];
        vector E1 = X0_[f[1]] - X0_[f[0]];
        E1 -= (E1 & N)*N;
        E1 /= mag(E1);
        faceE1_[facei] = E1;
        faceE2_[facei] = N ^ E1;
        faceN_[facei] = N;
    }

    forAll(triPoints_, t)
    {
        const FixedList<label, 3>& tp = triPoints_[t];
        const label facei = triFace_[t];
        const point& X1 = X0_[tp[0]];

        vector nT = (X0_[tp[1]] - X1) ^ (X0_[tp[2]] - X1);
        const scalar twoA = mag(nT);
        if (twoA < VSMALL)
        {
            FatalErrorInFunction
                << "Degenerate triangle in face " << facei
                << " of the faMesh" << exit(FatalError);
        }
        nT /= twoA;

        // The face-wide in-plane basis, so that all the triangles of a
        // face share the axes of C
        const face& f = faces[facei];
        vector e1 = X0_[f[1]] - X0_[f[0]];
        e1 -= (e1 & nT)*nT;
        e1 /= mag(e1);
        const vector e2 = nT ^ e1;

        if ((nT & faceNormals[facei]) < 0)
        {
            FatalErrorInFunction
                << "Triangle of face " << facei << " is folded"
                << exit(FatalError);
        }

        FixedList<vector2D, 3> y;
        forAll(tp, a)
        {
            const vector d = X0_[tp[a]] - X1;
            y[a] = vector2D(d & e1, d & e2);
        }

        const scalar det =
            (y[1].x() - y[0].x())*(y[2].y() - y[0].y())
          - (y[2].x() - y[0].x())*(y[1].y() - y[0].y());

        FixedList<vector2D, 3>& G = triGrad_[t];
        G[0] = vector2D(y[1].y() - y[2].y(), y[2].x() - y[1].x())/det;
        G[1] = vector2D(y[2].y() - y[0].y(), y[0].x() - y[2].x())/det;
        G[2] = vector2D(y[0].y() - y[1].y(), y[1].x() - y[0].x())/det;

        triA0_[t] = 0.5*twoA;
        triH0_[t] = h0[facei];
    }

    Info<< "Membrane elements: " << returnReduce(faces.size(), sumOp<label>())
        << " faces, " << returnReduce(nTri, sumOp<label>())
        << " constant-strain triangles" << endl;
}


void Foam::membraneSheet::makeMasses()
{
    const massScaling scaling(dict_);
    triRho_.setSize(triPoints_.size(), rho_);
    if (scaling.active())
    {
        // The triangles at rest: smallest height, law point and mass
        List<membraneLaw::facePoint> f(triPoints_.size());
        scalarField L(triPoints_.size());
        scalarField mt(triPoints_.size());
        forAll(triPoints_, t)
        {
            const FixedList<label, 3>& tp = triPoints_[t];
            const point& x1 = X0_[tp[0]];
            const point& x2 = X0_[tp[1]];
            const point& x3 = X0_[tp[2]];
            const scalar Lmax =
                max(mag(x2 - x1), max(mag(x3 - x2), mag(x1 - x3)));
            L[t] = 2*triA0_[t]/Lmax;
            f[t] = lawPoint(triFace_[t]);
            mt[t] = rho_*triWeight_[t]*triA0_[t]*triH0_[t];
        }
        triRho_ = scaling.densities(*law_, f, L, mt, rho_, alpha_, damping_);
    }

    m_.setSize(X0_.size(), 0);
    mPhys_.setSize(X0_.size(), 0);
    forAll(triPoints_, t)
    {
        const scalar V = triWeight_[t]*triA0_[t]*triH0_[t];
        for (const label a : triPoints_[t])
        {
            m_[a] += triRho_[t]*V/3;
            mPhys_[a] += rho_*V/3;
        }
    }

    // The masses of the nodes on processor boundaries: all the elements
    nodes_.sum(m_);
    nodes_.sum(mPhys_);
}


Foam::membraneLaw::facePoint Foam::membraneSheet::lawPoint
(
    const label facei
) const
{
    return membraneLaw::facePoint
    {
        facei,
        faceT_[facei],
        faceX_[facei],
        thickness_->J()[facei],
        faceE1_[facei],
        faceE2_[facei],
        faceN_[facei]
    };
}


void Foam::membraneSheet::triangleStrain
(
    const label ti,
    const point& x1,
    const point& x2,
    const point& x3,
    const vector& v1,
    const vector& v2,
    const vector& v3,
    vector& g1,
    vector& g2,
    symmTensor2D& C,
    symmTensor2D& Edot
) const
{
    const FixedList<vector2D, 3>& G = triGrad_[ti];

    g1 = x1*G[0].x() + x2*G[1].x() + x3*G[2].x();
    g2 = x1*G[0].y() + x2*G[1].y() + x3*G[2].y();
    C = symmTensor2D(g1 & g1, g1 & g2, g2 & g2);

    const vector gd1 = v1*G[0].x() + v2*G[1].x() + v3*G[2].x();
    const vector gd2 = v1*G[0].y() + v2*G[1].y() + v3*G[2].y();
    Edot = symmTensor2D
    (
        g1 & gd1,
        0.5*((g1 & gd2) + (gd1 & g2)),
        g2 & gd2
    );
}


void Foam::membraneSheet::addExternalWork
(
    const pointField& xOld,
    const vectorField& fIntOld,
    const vectorField& fExtOld
)
{
    // The loads on the free nodes, the reactions fInt - fExt on the
    // clamped ones
    forAll(x_, i)
    {
        // A node shared by processors counts once
        if (!nodes_.counted(i))
        {
            continue;
        }
        const vector dx = x_[i] - xOld[i];
        if (clamped_[i])
        {
            externalWork_ +=
                0.5*((fIntOld[i] - fExtOld[i] + fInt_[i] - fExt_[i]) & dx);
        }
        else if (stuck(i))
        {
            // the loads on the node, and the tool's reaction
            externalWork_ += 0.5*((fExtOld[i] + fExt_[i]) & dx);
            contact_->addWork
            (
                0.5*((fIntOld[i] - fExtOld[i] + fInt_[i] - fExt_[i]) & dx)
            );
        }
        else
        {
            externalWork_ += 0.5*((fExtOld[i] + fExt_[i]) & dx);
        }
    }
}


void Foam::membraneSheet::calcForces(const scalar t)
{
    fInt_ = Zero;
    fExt_ = Zero;
    internalEnergy_ = 0;
    viscousPower_ = 0;
    scalar V = 0;

    // Pressure control: p(t); volume control: the last step's pressure
    // (corrected in evolve)
    loads_.update(t);
    nodeArea_ = Zero;

    // A law that rejects a triangle (an implicit trial state, errors
    // thrown) on one processor: all stop together after the exchange
    bool rejected = false;
    try
    {
        forAll(triPoints_, ti)
        {
            const FixedList<label, 3>& tp = triPoints_[ti];
            const FixedList<vector2D, 3>& G = triGrad_[ti];
            const point& x1 = x_[tp[0]];
            const point& x2 = x_[tp[1]];
            const point& x3 = x_[tp[2]];

            // The law's stress at C and the rate Edot = dC/dt/2
            vector g1, g2;
            symmTensor2D C, Edot;
            triangleStrain
            (
                ti, x1, x2, x3, v_[tp[0]], v_[tp[1]], v_[tp[2]],
                g1, g2, C, Edot
            );
            triC_[ti] = C;

            const scalar w = triWeight_[ti];
            const scalar V0 = w*triA0_[ti]*triH0_[ti];

            membraneLaw::response r;
            law_->stress(C, Edot, lawPoint(triFace_[ti]), V0, r);
            const symmTensor2D& S = r.S;
            triEta_[ti] = r.eta;
            viscousPower_ += r.power;
            triS_[ti] = S;
            triS_[ti] = S;

            const vector P1 = g1*S.xx() + g2*S.xy();
            const vector P2 = g1*S.xy() + g2*S.yy();

            forAll(tp, a)
            {
                fInt_[tp[a]] += V0*(P1*G[a].x() + P2*G[a].y());
            }

            internalEnergy_ += V0*r.W;

            const vector A3 = (w/6)*((x2 - x1) ^ (x3 - x1));
            nodeArea_[tp[0]] += A3;
            nodeArea_[tp[1]] += A3;
            nodeArea_[tp[2]] += A3;

            V += (w/6)*(x1 & (x2 ^ x3));
        }
    }
    catch (const Foam::error&)
    {
        if (!sheetNodes::parallel())
        {
            throw;
        }
        rejected = true;
    }

    if (bending_->active())
    {
        bending_->addForces(x_, v_, fInt_, internalEnergy_, viscousPower_);
    }

    // The nodes on processor boundaries: the forces of all the elements;
    // the energy and volume of the whole sheet
    nodes_.sum(fInt_);
    nodes_.sum(nodeArea_);
    reduce(internalEnergy_, sumOp<scalar>());
    reduce(V, sumOp<scalar>());
    if (sheetNodes::parallel() && returnReduce(rejected, orOp<bool>()))
    {
        FatalErrorInFunction
            << "The law rejects a triangle of the sheet (see above)"
            << exit(FatalError);
    }

    loads_.externalForces(nodeArea_, mPhys_, fExt_);

    // Plane strain: the constraint carries the forces along its direction
    if (planeStrain_)
    {
        const vector& e = planeStrainDir_;
        fInt_ -= (fInt_ & e)*e;
        fExt_ -= (fExt_ & e)*e;
    }

    // Volume swept from the reference position
    enclosedVolume_ = V - referenceVolume_;
}


void Foam::membraneSheet::applyTools
(
    const scalar t,
    const scalar dt,
    const scalar dtn,
    const pointField& xOld
)
{
    if (tools().empty())
    {
        return;
    }
    contact_->applyTools
    (
        t, dt, dtn, xOld, contact_->offset().offset(*this), m_, clamped_,
        x_, v_, dissipatedEnergy_
    );
}


void Foam::membraneSheet::applyPlaneStrain()
{
    if (!planeStrain_)
    {
        return;
    }

    const vector& e = planeStrainDir_;
    forAll(x_, i)
    {
        x_[i] -= ((x_[i] - X0_[i]) & e)*e;
        v_[i] -= (v_[i] & e)*e;
    }
}


Foam::tmp<Foam::scalarField> Foam::membraneSheet::nodeThickness() const
{
    const scalarField hFace(faceThickness());
    tmp<scalarField> thNode(new scalarField(x_.size(), 0));
    scalarField& hNode = thNode.ref();
    scalarField wNode(x_.size(), 0);
    forAll(triPoints_, ti)
    {
        const scalar wt =
            triWeight_[ti]*triA0_[ti]
           *Foam::sqrt(max(det(triC_[ti]), VSMALL));
        for (const label a : triPoints_[ti])
        {
            hNode[a] += wt*hFace[triFace_[ti]];
            wNode[a] += wt;
        }
    }
    nodes_.sum(hNode);
    nodes_.sum(wNode);
    hNode /= max(wNode, VSMALL);
    return thNode;
}


Foam::tmp<Foam::vectorField> Foam::membraneSheet::nodeNormals() const
{
    tmp<vectorField> tn(new vectorField(x_.size(), Zero));
    vectorField& n = tn.ref();

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const vector A =
            triWeight_[ti]*((x_[tp[1]] - x_[tp[0]]) ^ (x_[tp[2]] - x_[tp[0]]));
        for (const label a : tp)
        {
            n[a] += A;
        }
    }
    nodes_.sum(n);

    n /= max(mag(n), VSMALL);
    return tn;
}


Foam::tmp<Foam::scalarField> Foam::membraneSheet::faceThickness() const
{
    const label nFaces = aMesh_.patch().size();
    scalarField V(nFaces, 0);
    scalarField A(nFaces, 0);

    forAll(triPoints_, ti)
    {
        const scalar w = triWeight_[ti];
        const scalar J = Foam::sqrt(max(det(triC_[ti]), VSMALL));
        V[triFace_[ti]] +=
            w*triA0_[ti]*triH0_[ti]*thickness_->J()[triFace_[ti]];
        A[triFace_[ti]] += w*triA0_[ti]*J;
    }

    return tmp<scalarField>(new scalarField(V/A));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneSheet::membraneSheet
(
    fvMesh& mesh,
    const faMesh& aMesh,
    const dictionary& dict,
    const polymerMaterial& material,
    const scalar rho,
    const scalar T,
    const scalar pRef,
    const areaScalarField& h0,
    const dictionary* state
)
:
    regIOobject
    (
        IOobject
        (
            typeName,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh),
    aMesh_(aMesh),
    nodes_(mesh, aMesh.patch().meshPoints(), aMesh.patch().meshPointMap()),
    dict_(dict),
    law_(),
    thickness_(),
    rho_(rho),
    alpha_(formFlow::readBoundedCoeff(dict, "deltaTFactor", SMALL, 10, 0.9)),
    maxDeltaT_(formFlow::readPositiveCoeff(dict, "maxDeltaT", GREAT)),
    damping_(formFlow::readNonNegativeCoeff(dict, "damping", 0)),
    loads_(dict),
    contact_(),
    bending_(),
    planeStrain_(false),
    planeStrainDir_(Zero),
    hasClamp_(false),
    X0_(aMesh.patch().localPoints()),
    x_(X0_),
    v_(X0_.size(), Zero),
    fInt_(X0_.size(), Zero),
    fExt_(X0_.size(), Zero),
    nodeArea_(X0_.size(), Zero),
    faceT_(aMesh.nFaces(), T),
    faceX_(aMesh.nFaces(), 0),
    externalWork_(0),
    internalEnergy_(0),
    kineticEnergy_(0),
    dissipatedEnergy_(0),
    dissipationPending_(0),
    schemeDissipation_(0),
    viscousPower_(0),
    enclosedVolume_(0),
    referenceVolume_(0),
    dtOld_(0),
    nSteps_(-1),
    maxPenetration_(0)
{
    Info<< "Sheet: model "
        << dict.getOrDefault<word>("sheetModel", "hyperelastic")
        << ", density " << rho_ << " kg/m3, gravity " << loads_.gravity()
        << endl;

    // The law takes the card's families it needs; the thickness model's
    // default is the law's
    law_ = membraneLaw::New(dict, material, pRef, aMesh.nFaces());
    thickness_ = thicknessModel::New
    (
        dict,
        material,
        rho_,
        pRef,
        aMesh.nFaces(),
        law_->thicknessDefault()
    );

    // Thickness
    const scalarField& h0i = h0.primitiveField();
    forAll(h0i, facei)
    {
        if (!(h0i[facei] > 0))
        {
            FatalErrorInFunction
                << "Non-positive initial thickness h = " << h0i[facei]
                << " on face " << facei << " of field " << h0.name()
                << " (file " << h0.objectPath() << ")"
                << exit(FatalError);
        }
    }

    oppositePoint_ = oppositePoints(mesh_, aMesh_.patch().meshPoints());
    findClamped();

    if (dict.found("planeStrainDirection"))
    {
        const vector e(dict.get<vector>("planeStrainDirection"));
        if (!(mag(e) > VSMALL))
        {
            FatalIOErrorInFunction(dict)
                << "Entry planeStrainDirection " << e << " of "
                << dict.name() << " must be a non-zero vector (the "
                << "direction in which the nodes do not move)"
                << exit(FatalIOError);
        }
        planeStrain_ = true;
        planeStrainDir_ = e/mag(e);
    }
    Info<< "    planeStrainDirection "
        << (planeStrain_ ? "" : "none (default)");
    if (planeStrain_)
    {
        Info<< planeStrainDir_;
    }
    Info<< endl;

    loads_.setClamp(dict, X0_, clamped_, hasClamp_);
    makeTriangles(h0i);
    makeMasses();
    bending_ = sheetBending::New(dict, *this);
    if (sheetNodes::parallel() && bending_->active())
    {
        // The bending elements reach across the neighbouring faces
        FatalIOErrorInFunction(dict)
            << "Entry bending of " << dict.name() << ": the bending "
            << "stiffness runs serial only (its elements span the faces "
            << "around a node, across the processor boundaries); run "
            << "membraneFormingFoam without -parallel or with bending none"
            << exit(FatalIOError);
    }

    // Rigid tools, checked against the initial positions unless restarted
    contact_.reset
    (
        new toolContact
        (
            aMesh, dict, mesh.time(), x_, triA0_, state != nullptr,
            nodes_.counted()
        )
    );

    if (!hasClamp_)
    {
        if (tools().empty())
        {
            WarningInFunction
                << "No node of the sheet is clamped and there is no tool "
                << "(entry tools of " << dict.name() << "): the sheet is "
                << "free and moves as a body under its loads" << endl;
        }
        else
        {
            Info<< "Unclamped sheet: it rests on or hangs from its "
                << tools().size() << " tool(s); no enclosed volume" << endl;
        }
    }

    const scalar t0 = mesh.time().value();

    // Reference volume, then the forces at the initial state
    calcForces(t0);
    referenceVolume_ = enclosedVolume_;
    nSteps_ = 0;
    calcForces(t0);

    if (state)
    {
        readState(*state);
    }

    // The volume ratio of the (restart) temperatures
    setFaceTemperature(scalarField(faceT_));
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::membraneSheet::~membraneSheet()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::membraneSheet::stableDeltaT() const
{
    scalar dtMin = maxDeltaT_/alpha_;

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const point& x1 = x_[tp[0]];
        const point& x2 = x_[tp[1]];
        const point& x3 = x_[tp[2]];

        const scalar Lmax =
            max(mag(x2 - x1), max(mag(x3 - x2), mag(x1 - x3)));
        const scalar L = mag((x2 - x1) ^ (x3 - x1))/Lmax;

        scalar l1, l2;
        principalStretches(triC_[ti], l1, l2);

        scalar dte = law_->deltaT
        (
            lawPoint(triFace_[ti]), L, l1, l2, triRho_[ti], triEta_[ti],
            damping_
        );
        if (bending_->active())
        {
            // Membrane and bending frequencies add: a safe bound
            dte = 1/(1/dte + 1/bending_->deltaT(ti, L, damping_));
        }
        dtMin = min(dtMin, dte);
    }
    reduce(dtMin, minOp<scalar>());

    return alpha_*dtMin;
}


void Foam::membraneSheet::evolve(const scalar t, const scalar dt)
{
    // Step of the velocity update: half a step at the start
    const scalar dtn = (nSteps_ == 0 ? 0.5*dt : 0.5*(dtOld_ + dt));
    const scalar c = damping_;

    // Volume control: the pressure of this step
    loads_.correctPressure
    (
        t, dt, dtn, c, enclosedVolume_, clamped_, nodes_.counted(), v_, m_,
        fInt_, nodeArea_, fExt_
    );

    const pointField xOld(x_);
    const vectorField fExtOld(fExt_);
    const vectorField fIntOld(fInt_);
    const vectorField vHalfOld(v_);

    forAll(x_, i)
    {
        // Stuck nodes move with their tool (applyTools)
        if (stuck(i))
        {
            continue;
        }

        if (clamped_[i])
        {
            if (loads_.clampedStretch())
            {
                const point xNew = loads_.clampedPosition(X0_[i], t + dt);
                v_[i] = (xNew - x_[i])/dt;
                x_[i] = xNew;
            }
            else
            {
                v_[i] = Zero;
            }
            continue;
        }

        const vector vOld = v_[i];
        v_[i] =
        (
            (1 - 0.5*c*dtn)*vOld + (dtn/m_[i])*(fExt_[i] - fInt_[i])
        )/(1 + 0.5*c*dtn);


        x_[i] += dt*v_[i];
    }

    applyPlaneStrain();
    applyTools(t + dt, dt, dtn, xOld);
    applyPlaneStrain();

    // Damping dissipation with the velocities after the contact
    // corrections: c m |v^n|^2 dt_n, v^n = (v^(n-1/2) + v^(n+1/2))/2
    if (c > 0)
    {
        forAll(x_, i)
        {
            if (!clamped_[i] && !stuck(i) && nodes_.counted(i))
            {
                dissipatedEnergy_ +=
                    c*m_[i]*magSqr(0.5*(vHalfOld[i] + v_[i]))*dtn;
            }
        }
    }

    calcForces(t + dt);

    // Viscous dissipation: the stress power at the end of the step, with
    // the half-step velocities of the step
    dissipatedEnergy_ += viscousPower_*dt;

    // External work, trapezoidal rule on the displacements
    addExternalWork(xOld, fIntOld, fExtOld);

    // Kinetic energy and dissipation at t + dt from the half-step state
    kineticEnergy_ = 0;
    dissipationPending_ = 0;
    forAll(x_, i)
    {
        // A node shared by processors counts once
        if (!nodes_.counted(i))
        {
            continue;
        }
        if (clamped_[i] || stuck(i))
        {
            kineticEnergy_ += 0.5*m_[i]*magSqr(v_[i]);
            continue;
        }

        // Free nodes: the velocity at t + dt; nodes on a tool: the
        // half-step velocity (the tool removes the part into it)
        const vector vEnd =
            nodeTool()[i] >= 0
          ? v_[i]
          : v_[i] + (0.5*dt)*((fExt_[i] - fInt_[i])/m_[i] - c*v_[i]);
        kineticEnergy_ += 0.5*m_[i]*magSqr(vEnd);
        dissipationPending_ += 0.5*dt*c*m_[i]*magSqr(v_[i]);
    }

    dtOld_ = dt;
    ++nSteps_;
}


Foam::tmp<Foam::tensorField>
Foam::membraneSheet::faceDeformationGradients() const
{
    const label nFaces = faceN_.size();
    vectorField g1(nFaces, Zero);
    vectorField g2(nFaces, Zero);
    scalarField w(nFaces, 0);

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const FixedList<vector2D, 3>& G = triGrad_[ti];
        const label facei = triFace_[ti];
        const scalar wt = triWeight_[ti]*triA0_[ti];
        forAll(tp, a)
        {
            g1[facei] += wt*G[a].x()*x_[tp[a]];
            g2[facei] += wt*G[a].y()*x_[tp[a]];
        }
        w[facei] += wt;
    }

    tmp<tensorField> tF(new tensorField(nFaces));
    tensorField& F = tF.ref();
    forAll(F, facei)
    {
        const vector a1 = g1[facei]/w[facei];
        const vector a2 = g2[facei]/w[facei];
        const vector a3 = a1 ^ a2;
        const scalar Ja = mag(a3);
        const vector n = a3/Ja;
        F[facei] =
            (a1*faceE1_[facei])
          + (a2*faceE2_[facei])
          + ((n*(thickness_->J()[facei]/Ja))*faceN_[facei]);
    }

    return tF;
}


void Foam::membraneSheet::setFaceTemperature(const scalarField& T)
{
    faceT_ = T;
    thickness_->correct(faceT_);
}


bool Foam::membraneSheet::bendingActive() const
{
    return bending_->active();
}


const Foam::sheetBending& Foam::membraneSheet::bending() const
{
    return *bending_;
}


void Foam::membraneSheet::setLayerState
(
    const scalarField& T,
    const scalarField& X,
    const label nLayers
)
{
    bending_->setLayers(T, X, nLayers);
}


void Foam::membraneSheet::setFaceCrystallinity(const scalarField& X)
{
    faceX_ = X;

    // Onset of crystallisation: the law freezes the molten-state
    // deformation
    if (law_->onset(faceX_))
    {
        law_->setCrystallinity(faceX_, faceDeformationGradients());
    }
}


Foam::tmp<Foam::tensorField>
Foam::membraneSheet::faceMoltenDeformationGradients() const
{
    tmp<tensorField> tF(faceDeformationGradients());
    law_->moltenDeformationGradients(tF.ref());
    return tF;
}


Foam::tmp<Foam::symmTensorField>
Foam::membraneSheet::faceMoltenStrain() const
{
    const tensorField F(faceMoltenDeformationGradients());
    tmp<symmTensorField> tE(new symmTensorField(F.size()));
    symmTensorField& E = tE.ref();
    forAll(F, facei)
    {
        E[facei] = 0.5*(symm(F[facei].T() & F[facei]) - symmTensor::I);
    }
    return tE;
}


Foam::scalar Foam::membraneSheet::enclosedVolume() const
{
    if (!hasClamp_)
    {
        FatalErrorInFunction
            << "The enclosed volume is that swept from the clamped edge: "
            << "no node of the sheet is clamped (entries clampedPatches, "
            << "clampedPointZones of " << dict_.name() << ")"
            << exit(FatalError);
    }
    return enclosedVolume_;
}


Foam::scalar Foam::membraneSheet::maxDisplacement() const
{
    return gMax(mag(x_ - X0_));
}


void Foam::membraneSheet::faceContactHeat
(
    scalarField& fPlus,
    scalarField& hPlus,
    scalarField& TPlus,
    scalarField& fMinus,
    scalarField& hMinus,
    scalarField& TMinus
) const
{
    contact_->faceContactHeat
    (
        x_, fPlus, hPlus, TPlus, fMinus, hMinus, TMinus
    );
}


Foam::scalar Foam::membraneSheet::contactFraction() const
{
    scalarField A(aMesh_.nFaces(), 0);
    forAll(triPoints_, ti)
    {
        A[triFace_[ti]] +=
            triWeight_[ti]*triA0_[ti]
           *Foam::sqrt(max(det(triC_[ti]), VSMALL));
    }

    return contact_->contactFraction(A);
}


// ************************************************************************* //
