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

#include "press.H"
#include "keywordCheck.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(press, 0);
}

const Foam::word Foam::press::dictName("pressProperties");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::press::patchIndex(const word& key) const
{
    const word patchName(get<word>(key));
    const label patchi = mesh_.boundaryMesh().findPatchID(patchName);

    if (patchi < 0)
    {
        FatalIOErrorInFunction(*this)
            << "Entry " << key << ": no patch named " << patchName
            << " in the mesh; patches are "
            << mesh_.boundaryMesh().names() << nl
            << exit(FatalIOError);
    }

    return patchi;
}


Foam::pointField Foam::press::allPatchPoints(const label patchi) const
{
    List<pointField> procPoints(Pstream::nProcs());
    procPoints[Pstream::myProcNo()] =
        mesh_.boundaryMesh()[patchi].localPoints();
    Pstream::gatherList(procPoints);
    Pstream::scatterList(procPoints);

    label n = 0;
    forAll(procPoints, proci)
    {
        n += procPoints[proci].size();
    }

    pointField result(n);
    n = 0;
    forAll(procPoints, proci)
    {
        for (const point& pt : procPoints[proci])
        {
            result[n++] = pt;
        }
    }

    return result;
}


Foam::Pair<Foam::scalar> Foam::press::patchHeights(const label patchi) const
{
    const scalarField z(mesh_.boundaryMesh()[patchi].localPoints() & gapDir_);

    return Pair<scalar>(gMin(z), gMax(z));
}


Foam::scalar Foam::press::profileDisplacement(const scalar t) const
{
    if (displacementProfile_)
    {
        return profile_->value(t);
    }

    // No integral of zero length: OpenFOAM v1912's table integration
    // (linearInterpolationWeights::integrationWeights) writes past its
    // lists when both ends fall on one sample time (a heap corruption)
    if (t <= tStart_)
    {
        return 0;
    }

    return profile_->integrate(tStart_, t);
}


Foam::scalar Foam::press::profileVelocity
(
    const scalar t0,
    const scalar t1
) const
{
    if (t1 <= t0)
    {
        return 0;
    }

    if (displacementProfile_)
    {
        return (profile_->value(t1) - profile_->value(t0))/(t1 - t0);
    }

    return profile_->integrate(t0, t1)/(t1 - t0);
}


bool Foam::press::readState()
{
    IOobject io
    (
        "pressState",
        mesh_.time().timeName(),
        "uniform",
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return false;
    }

    const IOdictionary dict(io);

    const scalar gap = formFlow::readPositiveCoeff(dict, "gap");

    // The mesh of the restart time must be the one the state belongs to
    if (mag(gap - gap0_) > 1e-6*gap0_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry gap " << gap << " m does not match the gap " << gap0_
            << " m of the mesh at time " << mesh_.time().timeName()
            << " (polyMesh/points of another time?)" << nl
            << exit(FatalIOError);
    }

    const word mode(dict.get<word>("controlMode"));
    if (mode == "profile")
    {
        mode_ = controlMode::profile;
    }
    else if (mode == "force")
    {
        mode_ = controlMode::force;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Entry controlMode: unknown mode " << mode
            << "; valid modes are (profile force)" << nl << exit(FatalIOError);
    }

    gap_ = gap;
    velocity_ = formFlow::readNonNegativeCoeff(dict, "velocity");
    force_ = dict.get<scalar>("force");

    return true;
}


void Foam::press::storeState()
{
    state_.set("time", mesh_.time().value());
    state_.set("gap", gap_);
    state_.set("velocity", velocity_);
    state_.set("force", force_);
    state_.set
    (
        "controlMode",
        word(mode_ == controlMode::force ? "force" : "profile")
    );
}


void Foam::press::checkProfile() const
{
    const Time& runTime = mesh_.time();
    const scalar tStart = tStart_;
    const scalar tEnd = runTime.endTime().value();
    const word key(displacementProfile_ ? "displacement" : "velocity");

    // A tolerance of 1e-9 of the gap forgives round-off of the table
    const scalar tol = 1e-9*gap0_;
    const label nSamples = 1000;

    scalar dPrev = 0;
    for (label i = 1; i <= nSamples; ++i)
    {
        const scalar t = tStart + (tEnd - tStart)*i/nSamples;
        const scalar d = profileDisplacement(t) - displacement0_;

        if (d < dPrev - tol || d < -tol)
        {
            FatalIOErrorInFunction(*this)
                << "Entry " << key << ": the profile opens the tools at t = "
                << t << " s (upper-tool displacement " << d
                << " m after " << dPrev << " m); the press only closes"
                << nl << exit(FatalIOError);
        }

        if (gap0_ - d <= 0)
        {
            FatalIOErrorInFunction(*this)
                << "Entry " << key << ": the profile drives the upper tool "
                << "through the charge and the lower tool at t = " << t
                << " s (gap " << gap0_ - d << " m <= 0); stop it at "
                << "finalGap " << finalGap_ << " m" << nl
                << exit(FatalIOError);
        }

        dPrev = d;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::press::press(fvMesh& mesh)
:
    IOdictionary
    (
        IOobject
        (
            dictName,
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh),
    gapDir_(get<vector>("gapDirection")),
    lowerPatch_(-1),
    upperPatch_(-1),
    ventPatches_(),
    displacementProfile_(true),
    profile_(nullptr),
    finalGap_(0),
    maxForce_(GREAT),
    forceRelaxation_(0.5),
    pRef_(1e5),
    points0_(mesh.points()),
    s_(mesh.nPoints(), Zero),
    forceScale_(1),
    gap0_(0),
    gap_(0),
    velocity_(0),
    force_(0),
    displacement0_(0),
    mode_(controlMode::profile),
    file_(nullptr),
    tStart_(mesh.time().value()),
    state_
    (
        IOobject
        (
            "pressState",
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    gapOld_(0),
    velocityOld_(0),
    forceOld_(0),
    modeOld_(controlMode::profile)
{
    Info<< "Reading the press " << objectPath() << endl;

    // An unknown entry (a typo) is an error naming the nearest one
    // (the profile displacement or velocity a Function1: its
    // <name>Coeffs, e.g. velocityCoeffs { file ...; } of a tableFile)
    wordList valid
    ({
        "gapDirection", "lowerTool", "upperTool", "vents", "profile",
        "finalGap", "maxForce", "forceRelaxation", "pRef", "forceScale"
    });
    valid.append
    (
        formFlow::keywordCheck::function1s({"displacement", "velocity"})
    );
    formFlow::keywordCheck::check(*this, valid);

    if (mag(gapDir_) < SMALL)
    {
        FatalIOErrorInFunction(*this)
            << "Entry gapDirection: zero vector" << nl << exit(FatalIOError);
    }
    gapDir_ /= mag(gapDir_);

    lowerPatch_ = patchIndex("lowerTool");
    upperPatch_ = patchIndex("upperTool");

    if (lowerPatch_ == upperPatch_)
    {
        FatalIOErrorInFunction(*this)
            << "Entries lowerTool and upperTool name the same patch"
            << nl << exit(FatalIOError);
    }

    // Vents: at least one, each a patch of the mesh
    const wordList ventNames(get<wordList>("vents"));
    if (ventNames.empty())
    {
        FatalIOErrorInFunction(*this)
            << "Entry vents is empty: a closed cavity without vents "
            << "cannot be filled (the air has nowhere to go); name the "
            << "vent patches at the cavity rim" << nl << exit(FatalIOError);
    }
    ventPatches_.setSize(ventNames.size());
    forAll(ventNames, i)
    {
        ventPatches_[i] = mesh_.boundaryMesh().findPatchID(ventNames[i]);
        if (ventPatches_[i] < 0)
        {
            FatalIOErrorInFunction(*this)
                << "Entry vents: no patch named " << ventNames[i]
                << " in the mesh; patches are "
                << mesh_.boundaryMesh().names() << nl << exit(FatalIOError);
        }
    }

    // Profile
    const word profileType(get<word>("profile"));
    if (profileType == "displacement")
    {
        displacementProfile_ = true;
    }
    else if (profileType == "velocity")
    {
        displacementProfile_ = false;
    }
    else
    {
        FatalIOErrorInFunction(*this)
            << "Entry profile: unknown profile type " << profileType
            << "; valid types are (displacement velocity)" << nl
            << exit(FatalIOError);
    }
    profile_ = Function1<scalar>::New(profileType, *this);

    finalGap_ = formFlow::readPositiveCoeff(*this, "finalGap");
    maxForce_ = formFlow::readPositiveCoeff(*this, "maxForce", GREAT);
    forceRelaxation_ =
        formFlow::readBoundedCoeff(*this, "forceRelaxation", SMALL, 1, 0.5);
    pRef_ = formFlow::readNonNegativeCoeff(*this, "pRef", 1e5);
    forceScale_ = formFlow::readPositiveCoeff(*this, "forceScale", 1);

    // Gap: lowest point of the upper tool above the lowest point of the
    // lower tool (the plate separation for flat tools)
    const Pair<scalar> zLower(patchHeights(lowerPatch_));
    const Pair<scalar> zUpper(patchHeights(upperPatch_));
    gap0_ = zUpper.first() - zLower.first();
    gap_ = gap0_;

    if (gap0_ <= 0)
    {
        FatalIOErrorInFunction(*this)
            << "Negative gap: the upper tool " << get<word>("upperTool")
            << " lies at or below the lower tool " << get<word>("lowerTool")
            << " along gapDirection " << gapDir_ << " (gap " << gap0_
            << " m)" << nl << exit(FatalIOError);
    }

    if (finalGap_ >= gap0_)
    {
        FatalIOErrorInFunction(*this)
            << "Entry finalGap " << finalGap_ << " m: not below the "
            << "initial gap " << gap0_ << " m of the mesh" << nl
            << exit(FatalIOError);
    }

    displacement0_ = profileDisplacement(tStart_);
    checkProfile();

    const bool restarted = readState();
    storeState();

    // Relative height of every point from its distances to the tools
    const pointField lowerPoints(allPatchPoints(lowerPatch_));
    const pointField upperPoints(allPatchPoints(upperPatch_));
    const pointField& pts = mesh.points();

    forAll(pts, pointi)
    {
        scalar dL = GREAT;
        for (const point& pt : lowerPoints)
        {
            dL = min(dL, magSqr(pts[pointi] - pt));
        }
        scalar dU = GREAT;
        for (const point& pt : upperPoints)
        {
            dU = min(dU, magSqr(pts[pointi] - pt));
        }
        dL = sqrt(dL);
        dU = sqrt(dU);
        s_[pointi] = dL/max(dL + dU, VSMALL);
    }

    Info<< "    gap " << gap0_ << " m, final gap " << finalGap_
        << " m, maxForce " << maxForce_ << " N" << endl;
    if (restarted)
    {
        Info<< "    restart from " << state_.objectPath() << ": closing speed "
            << velocity_ << " m/s, force " << force_ << " N, control "
            << (mode_ == controlMode::force ? "force" : "profile") << endl;
    }
    Info<< endl;

    if (Pstream::master())
    {
        const fileName dir
        (
            mesh.time().globalPath()/"postProcessing"/"pressForce"
           /mesh.time().timeName()
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"pressForce.dat"));
        file_().precision(12);
        file_()
            << "# time gap velocity force controlMode" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::press::maxDeltaT(const scalar maxGapFraction) const
{
    const scalar V =
        mode_ == controlMode::force
      ? velocity_
      : max
        (
            velocity_,
            profileVelocity
            (
                mesh_.time().value(),
                mesh_.time().value() + mesh_.time().deltaTValue()
            )
        );

    if (V <= SMALL)
    {
        return GREAT;
    }

    return maxGapFraction*gap_/V;
}


void Foam::press::move()
{
    const Time& runTime = mesh_.time();
    const scalar deltaT = runTime.deltaTValue();
    const scalar t1 = runTime.value();
    const scalar t0 = t1 - deltaT;

    const scalar Vprofile = max(profileVelocity(t0, t1), scalar(0));

    gapOld_ = gap_;
    velocityOld_ = velocity_;
    forceOld_ = force_;
    modeOld_ = mode_;

    scalar V = Vprofile;
    if (mode_ == controlMode::force)
    {
        // Stokes flow: the force is proportional to the speed at a given
        // shape, so the ratio maxForce/force corrects the speed; limited
        // to a factor of 2 per step and relaxed
        const scalar ratio =
            force_ > SMALL ? min(max(maxForce_/force_, 0.5), 2.0) : 2.0;

        V = min(velocity_*pow(ratio, forceRelaxation_), Vprofile);
    }

    // Stop at the part thickness
    V = max(min(V, (gap_ - finalGap_)/deltaT), scalar(0));

    gap_ -= V*deltaT;
    velocity_ = V;
    storeState();

    const scalar delta = gap_ - gap0_;
    mesh_.movePoints(points0_ + (delta*s_)*gapDir_);
}


void Foam::press::revert()
{
    gap_ = gapOld_;
    velocity_ = velocityOld_;
    force_ = forceOld_;
    mode_ = modeOld_;
    storeState();
}


void Foam::press::checkVents(const volScalarField& p) const
{
    for (const label patchi : ventPatches_)
    {
        if (!p.boundaryField()[patchi].fixesValue())
        {
            FatalIOErrorInFunction(*this)
                << "Entry vents: patch " << mesh_.boundary()[patchi].name()
                << " has a p condition of type "
                << p.boundaryField()[patchi].type()
                << " that does not fix the pressure; a vent needs a pressure"
                << " outlet (fixedValue, totalPressure) for the air to leave"
                << nl << exit(FatalIOError);
        }
    }
}


Foam::scalar Foam::press::updateForce
(
    const volScalarField& p,
    const volScalarField& mu,
    const volVectorField& U
)
{
    const fvPatch& pp = mesh_.boundary()[upperPatch_];
    const vectorField& Sf = pp.Sf();
    const scalarField& magSf = pp.magSf();
    const vectorField n(Sf/magSf);

    const scalarField& pb = p.boundaryField()[upperPatch_];
    const scalarField& mub = mu.boundaryField()[upperPatch_];
    const vectorField snGradU(U.boundaryField()[upperPatch_].snGrad());

    // Pressure and viscous traction of the fluid on the tool
    const vectorField f
    (
        (pb - pRef_)*Sf
      - mub*magSf*(snGradU + (n & snGradU)*n)
    );

    force_ = forceScale_*gSum(f & gapDir_);

    if (mode_ == controlMode::profile && force_ >= maxForce_)
    {
        mode_ = controlMode::force;
        Info<< "press: force " << force_ << " N reached maxForce "
            << maxForce_ << " N at t = " << mesh_.time().value()
            << " s: switching to force control" << endl;
    }

    storeState();

    return force_;
}


void Foam::press::writeData()
{
    if (file_.valid())
    {
        file_()
            << mesh_.time().value() << tab
            << gap_ << tab
            << velocity_ << tab
            << force_ << tab
            << label(mode_) << endl;
    }
}


// ************************************************************************* //
