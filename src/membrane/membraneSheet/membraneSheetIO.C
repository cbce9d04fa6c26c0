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
#include "sheetState.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneSheet::updateFields
(
    areaScalarField& h,
    areaScalarField& lambda1,
    areaScalarField& lambda2,
    areaScalarField& sigma1,
    areaScalarField& sigma2,
    areaVectorField& direction1,
    areaScalarField& contact,
    areaScalarField& contactTime
) const
{
    const faceList& faces = aMesh_.patch().localFaces();
    const label nFaces = faces.size();

    // Face averages of C and of the tangent vectors F e1, F e2 (all the
    // triangles of a face share the face's reference basis)
    List<symmTensor2D> C(nFaces, symmTensor2D(Zero));
    List<symmTensor2D> S(nFaces, symmTensor2D(Zero));
    vectorField g1(nFaces, Zero);
    vectorField g2(nFaces, Zero);
    scalarField w(nFaces, 0);

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const FixedList<vector2D, 3>& G = triGrad_[ti];
        const label facei = triFace_[ti];
        const scalar wt = triWeight_[ti]*triA0_[ti];

        C[facei] += wt*triC_[ti];
        S[facei] += wt*triS_[ti];
        forAll(tp, a)
        {
            g1[facei] += wt*G[a].x()*x_[tp[a]];
            g2[facei] += wt*G[a].y()*x_[tp[a]];
        }
        w[facei] += wt;
    }

    h.primitiveFieldRef() = faceThickness();

    scalarField& l1 = lambda1.primitiveFieldRef();
    scalarField& l2 = lambda2.primitiveFieldRef();
    vectorField& d1 = direction1.primitiveFieldRef();

    forAll(C, facei)
    {
        const symmTensor2D Cf(C[facei]/w[facei]);
        const scalar m = 0.5*(Cf.xx() + Cf.yy());
        const scalar hd = 0.5*(Cf.xx() - Cf.yy());
        const scalar r = Foam::sqrt(sqr(hd) + sqr(Cf.xy()));
        l1[facei] = Foam::sqrt(m + r);
        l2[facei] = Foam::sqrt(max(m - r, VSMALL));

        // Principal Cauchy stresses: the eigenvalues of S C over J
        // (those of F S F^T/J), sorted
        const symmTensor2D Sf
        (
            S[facei]/(w[facei]*thickness_->J()[facei])
        );
        const scalar a11 = Sf.xx()*Cf.xx() + Sf.xy()*Cf.xy();
        const scalar a12 = Sf.xx()*Cf.xy() + Sf.xy()*Cf.yy();
        const scalar a21 = Sf.xy()*Cf.xx() + Sf.yy()*Cf.xy();
        const scalar a22 = Sf.xy()*Cf.xy() + Sf.yy()*Cf.yy();
        const scalar ma = 0.5*(a11 + a22);
        const scalar ra =
            Foam::sqrt(max(sqr(0.5*(a11 - a22)) + a12*a21, 0));
        sigma1.primitiveFieldRef()[facei] = ma + ra;
        sigma2.primitiveFieldRef()[facei] = ma - ra;

        const scalar theta = 0.5*Foam::atan2(Cf.xy(), hd);
        const vector d
        (
            (g1[facei]*Foam::cos(theta) + g2[facei]*Foam::sin(theta))
           /w[facei]
        );
        d1[facei] = d/max(mag(d), VSMALL);
    }

    contact.primitiveFieldRef() = faceContact();

    scalarField& tc = contactTime.primitiveFieldRef();
    forAll(faces, facei)
    {
        scalar tFirst = -1;
        for (const label a : faces[facei])
        {
            const scalar ta = contact_->nodeContactTime()[a];
            if (ta >= 0 && (tFirst < 0 || ta < tFirst))
            {
                tFirst = ta;
            }
        }
        tc[facei] = tFirst;
    }

    h.correctBoundaryConditions();
    lambda1.correctBoundaryConditions();
    lambda2.correctBoundaryConditions();
    sigma1.correctBoundaryConditions();
    sigma2.correctBoundaryConditions();
    direction1.correctBoundaryConditions();
    contact.correctBoundaryConditions();
    contactTime.correctBoundaryConditions();
}


void Foam::membraneSheet::moveMesh(faMesh& aMesh)
{
    const labelList& meshPoints = aMesh_.patch().meshPoints();
    const vectorField n(nodeNormals());

    // Thickness at the nodes, area weighted
    const scalarField hNode(nodeThickness());

    pointField newPoints(mesh_.points());
    forAll(meshPoints, i)
    {
        newPoints[meshPoints[i]] = x_[i];
        newPoints[oppositePoint_[i]] = x_[i] - hNode[i]*n[i];
    }

    mesh_.movePoints(newPoints);
    aMesh.movePoints();
}


void Foam::membraneSheet::writeState(Ostream& os) const
{
    // Symmetric 2D tensors as (xx xy yy) triples
    auto write2D = [&](const word& key, const List<symmTensor2D>& S)
    {
        vectorField v(S.size());
        forAll(S, i)
        {
            v[i] = vector(S[i].xx(), S[i].xy(), S[i].yy());
        }
        os.writeEntry(key, v);
    };

    // The reference thickness per face: the first triangle of each face
    scalarField h0(aMesh_.nFaces(), 0);
    forAll(triFace_, ti)
    {
        h0[triFace_[ti]] = triH0_[ti];
    }

    os.writeEntry("nSteps", nSteps_);
    os.writeEntry("dtOld", dtOld_);
    loads_.writeState(os);
    os.writeEntry("externalWork", externalWork_);
    os.writeEntry("internalEnergy", internalEnergy_);
    os.writeEntry("kineticEnergy", kineticEnergy_);
    os.writeEntry("dissipatedEnergy", dissipatedEnergy_);
    os.writeEntry("dissipationPending", dissipationPending_);
    os.writeEntry("schemeDissipation", schemeDissipation_);
    os.writeEntry("viscousPower", viscousPower_);
    os.writeEntry("enclosedVolume", enclosedVolume_);
    os.writeEntry("referenceVolume", referenceVolume_);
    os.writeEntry("X0", X0_);
    os.writeEntry("h0", h0);
    os.writeEntry("x", x_);
    os.writeEntry("v", v_);
    os.writeEntry("fInt", fInt_);
    os.writeEntry("fExt", fExt_);
    os.writeEntry("nodeArea", nodeArea_);
    contact_->writeState(os);
    write2D("triC", triC_);
    write2D("triS", triS_);
    os.writeEntry("triEta", triEta_);
    os.writeEntry("faceT", faceT_);
    os.writeEntry("faceX", faceX_);
    law_->writeState(os);
}


void Foam::membraneSheet::readState(const dictionary& state)
{
    auto read2D = [&](const word& key, List<symmTensor2D>& S)
    {
        const vectorField v(sheetState::get<vectorField>(state, key));
        S.setSize(v.size());
        forAll(v, i)
        {
            S[i] = symmTensor2D(v[i].x(), v[i].y(), v[i].z());
        }
    };

    // The reference configuration must be the one of the state
    const pointField X0(sheetState::get<pointField>(state, "X0"));
    if (X0.size() != X0_.size() || max(mag(X0 - X0_)) > 1e-9*max(mag(X0_)))
    {
        FatalIOErrorInFunction(state)
            << "The restart state does not belong to this sheet: its "
            << "reference points differ from constant/polyMesh"
            << exit(FatalIOError);
    }

    // A state mapped by refineSheet: the stresses, forces, nodal areas
    // and the volumes are recomputed from the positions (below)
    const bool refined = state.getOrDefault<bool>("refined", false);

    nSteps_ = sheetState::get<label>(state, "nSteps");
    dtOld_ = sheetState::get<scalar>(state, "dtOld");
    loads_.readState(state);
    externalWork_ = sheetState::get<scalar>(state, "externalWork");
    internalEnergy_ = sheetState::get<scalar>(state, "internalEnergy");
    kineticEnergy_ = sheetState::get<scalar>(state, "kineticEnergy");
    dissipatedEnergy_ = sheetState::get<scalar>(state, "dissipatedEnergy");
    dissipationPending_ =
        sheetState::get<scalar>(state, "dissipationPending");
    // (a state written before issue 14 has none: 0)
    schemeDissipation_ =
        state.getOrDefault<scalar>("schemeDissipation", 0);
    viscousPower_ = sheetState::get<scalar>(state, "viscousPower");
    if (!refined)
    {
        enclosedVolume_ = sheetState::get<scalar>(state, "enclosedVolume");
        referenceVolume_ = sheetState::get<scalar>(state, "referenceVolume");
    }
    x_ = sheetState::get<pointField>(state, "x");
    v_ = sheetState::get<vectorField>(state, "v");
    if (!refined)
    {
        fInt_ = sheetState::get<vectorField>(state, "fInt");
        fExt_ = sheetState::get<vectorField>(state, "fExt");
        nodeArea_ = sheetState::get<vectorField>(state, "nodeArea");
    }
    contact_->readState(state);
    if (!refined)
    {
        read2D("triC", triC_);
        read2D("triS", triS_);
        triEta_ = sheetState::get<scalarField>(state, "triEta");
    }
    faceT_ = sheetState::get<scalarField>(state, "faceT");
    faceX_ = sheetState::get<scalarField>(state, "faceX");
    law_->readState(state);

    if
    (
        x_.size() != X0_.size() || v_.size() != X0_.size()
     || triC_.size() != triPoints_.size()
     || faceT_.size() != aMesh_.nFaces()
    )
    {
        FatalIOErrorInFunction(state)
            << "The restart state has the wrong sizes for this sheet"
            << exit(FatalIOError);
    }

    if (refined)
    {
        // The internal energy of the refined sheet differs from the
        // state's by the discretisation: keep the energy balance
        const scalar U0 = internalEnergy_;
        calcForces(mesh_.time().value());
        Info<< "Refined sheet: forces recomputed, internal energy "
            << U0 << " -> " << internalEnergy_ << " J" << endl;
    }

    Info<< "Sheet restarted from its state at step " << nSteps_
        << " (pressure " << loads_.pressure() << " Pa, external work "
        << externalWork() << " J)" << endl;
}


// ************************************************************************* //
