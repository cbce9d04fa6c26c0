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

#include "newmark.H"
#include "membraneSheet.H"
#include "sheetDofs.H"
#include "tensor.H"
#include "coefficients.H"
#include "cpuTime.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>
#include <vector>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetIntegrators
{
    defineTypeNameAndDebug(newmark, 0);
    addToRunTimeSelectionTable(sheetIntegrator, newmark, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    typedef Foam::sparseSolver::matrix spMat;
    typedef Foam::sparseSolver::column eVec;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetIntegrators::newmark::newmark
(
    const dictionary& dict,
    const word& coeffsName,
    const bool inertia
)
:
    sheetIntegrator(dict),
    coeffsName_(coeffsName),
    inertia_(inertia),
    coeffs_(dict.subOrEmptyDict(coeffsName)),
    beta_(0.3025),
    gamma_(0.6),
    tolerance_(1e-8),
    dxTolerance_(1e-12),
    maxIterations_(15),
    growIterations_(4),
    growFactor_(1.5),
    cutFactor_(0.5),
    minDeltaT_(1e-8),
    maxDeltaT_(0.1),
    tangentReuse_(1),
    linearSolver_(),
    contact_(),
    deltaT_(1e-3),
    nSteps_(0),
    nIterations_(0),
    nTangents_(0),
    tangent_(),
    tangentDofs_(),
    tangentDeltaT_(-1),
    tangentDiagMax_(0),
    tangentAge_(0),
    pattern_(),
    aLastTime_(-GREAT)
{
    Info<< "    " << coeffsName_ << endl;
    if (inertia_)
    {
        // gamma > 1/2 damps the highest frequencies (the trapezoidal rule,
        // gamma = 1/2, rings in the non-smooth wrinkling response), beta
        // (gamma + 1/2)^2/4 keeps it unconditionally stable
        gamma_ = formFlow::readBoundedCoeff(coeffs_, "gamma", 0.5, 1, 0.6);
        beta_ = formFlow::readBoundedCoeff
        (
            coeffs_, "beta", 0.25*sqr(gamma_ + 0.5), 0.5,
            0.25*sqr(gamma_ + 0.5)
        );
    }
    tolerance_ = formFlow::readPositiveCoeff(coeffs_, "tolerance", 1e-8);
    dxTolerance_ =
        formFlow::readPositiveCoeff(coeffs_, "displacementTolerance", 1e-12);
    maxIterations_ = formFlow::readCount(coeffs_, "maxIterations", 15, 1);
    growIterations_ = formFlow::readCount(coeffs_, "growIterations", 4, 0);
    growFactor_ = formFlow::readBoundedCoeff(coeffs_, "growFactor", 1, 10, 1.5);
    cutFactor_ =
        formFlow::readBoundedCoeff(coeffs_, "cutFactor", 1e-3, 0.99, 0.5);
    deltaT_ = formFlow::readPositiveCoeff(coeffs_, "deltaT", 1e-3);
    minDeltaT_ = formFlow::readPositiveCoeff(coeffs_, "minDeltaT", 1e-8);
    maxDeltaT_ = formFlow::readPositiveCoeff(coeffs_, "maxDeltaT", 0.1);
    tangentReuse_ = formFlow::readCount(coeffs_, "tangentReuse", 1, 1);
    linearSolver_ = sparseSolver::New(coeffs_);

    contact_ = implicitContact::New(coeffs_);

    if (minDeltaT_ > deltaT_ || deltaT_ > maxDeltaT_)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entries of " << coeffs_.name() << ": minDeltaT "
            << minDeltaT_ << " <= deltaT " << deltaT_ << " <= maxDeltaT "
            << maxDeltaT_ << " expected" << exit(FatalIOError);
    }
}


Foam::sheetIntegrators::newmark::newmark(const dictionary& dict)
:
    newmark(dict, "implicitCoeffs", true)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sheetIntegrators::newmark::deltaT
(
    const membraneSheet& sheet
) const
{
    return deltaT_;
}


void Foam::sheetIntegrators::newmark::setRestartDeltaT(const scalar dt)
{
    deltaT_ = min(max(dt, minDeltaT_), maxDeltaT_);
    Info<< type() << ": the step " << deltaT_ << " s from the restart state"
        << endl;
}


Foam::scalar Foam::sheetIntegrators::newmark::cutDeltaT(const scalar dt)
{
    const scalar dtNew = cutFactor_*dt;
    if (dtNew < minDeltaT_*(1 - SMALL))
    {
        return -1;
    }
    deltaT_ = dtNew;
    return dtNew;
}


bool Foam::sheetIntegrators::newmark::advance
(
    membraneSheet& sheet,
    const scalar t,
    const scalar dt
)
{
    const label n = sheet.points().size();
    const scalar t1 = t + dt;

    // Volume control: the pressure p is an unknown of the step with the
    // constraint V(x) = V(t1) (the bordered system, block-eliminated below)
    const bool volume = sheet.loads().volumeControl();
    const scalar p0 = sheet.pressure();
    const scalar Vtarget = volume ? sheet.loads().targetVolume(t1) : 0;
    const scalar Vscale =
        volume
      ? max(max(mag(Vtarget), mag(sheet.enclosedVolume())), VSMALL)
      : 1;
    scalar p = p0;

    // The state at t
    const pointField x0(sheet.points());
    const vectorField v0(sheet.velocities());
    const vectorField fInt0(sheet.internalForces());
    const vectorField fExt0(sheet.externalForces());
    const scalarField& m = sheet.masses();
    const scalar c = inertia_ ? sheet.damping() : 0;
    const labelList& onTool = sheet.nodeTool();

    // The dofs: a basis of the free directions of every node
    const vector ePS = sheet.planeStrainDirection();
    vector b1(1, 0, 0), b2(0, 1, 0);
    label nPerNode = 3;
    if (sheet.planeStrain())
    {
        // Two unit vectors normal to the plane-strain direction
        vector a = (mag(ePS.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0));
        b1 = a - (a & ePS)*ePS;
        b1 /= mag(b1);
        b2 = ePS ^ b1;
        nPerNode = 2;
    }
    const vector b3 = b1 ^ b2;
    const FixedList<vector, 3> basis({b1, b2, b3});

    // Clamped and stuck nodes are prescribed; the free directions of the
    // others from the contact model (a node held on a tool slides in its
    // tangent plane), numbered by numberDofs
    boolList fixed(n, false);
    forAll(fixed, i)
    {
        fixed[i] = (sheet.clamped()[i] || sheet.nodeStuck(i));
    }
    labelList dof0(n, -1);
    labelList nFree(n, 0);
    List<FixedList<vector, 3>> nodeBasis(n, basis);
    label nDof = 0;

    // In parallel: the system of all processors' dofs, solved on the
    // master (sheetDofs; serial: the local one)
    const sheetNodes& nodes = sheet.nodes();
    sheetDofs dofs(nodes);
    auto numberDofs = [&]()
    {
        nDof = 0;
        forAll(dof0, i)
        {
            dof0[i] = -1;
            nFree[i] = 0;
            if (fixed[i]) continue;
            nFree[i] =
                contact_->freeDirections(i, basis, nPerNode, nodeBasis[i]);
            if (nFree[i] == 0) continue;
            dof0[i] = nDof;
            nDof += nFree[i];
        }
        dofs.number(dof0, nFree, nDof);
    };

    // The acceleration at t from the equation of motion (0 on a tool)
    vectorField a0(n, Zero);
    if (inertia_)
    {
        forAll(a0, i)
        {
            if (!fixed[i] && onTool[i] < 0)
            {
                a0[i] = (fExt0[i] - fInt0[i])/m[i] - c*v0[i];
                if (sheet.planeStrain())
                {
                    a0[i] -= (a0[i] & ePS)*ePS;
                }
            }
        }
    }

    // The tools: true where they act in the Newton iteration (penalty)
    const bool penalty = contact_->start(sheet, dt);

    const scalar dadx = 1/(beta_*sqr(dt));
    const scalar dvdx = inertia_ ? gamma_/(beta_*dt) : 1/dt;

    // Kinematics of the scheme at positions x
    vectorField a1(n, Zero);
    vectorField v1(n, Zero);
    auto kinematics = [&](const pointField& x)
    {
        forAll(x, i)
        {
            if (sheet.nodeStuck(i))
            {
                v1[i] = v0[i];
                a1[i] = Zero;
            }
            else if (fixed[i])
            {
                v1[i] = (x[i] - x0[i])/dt;
                a1[i] = Zero;
            }
            else if (inertia_)
            {
                a1[i] =
                    dadx*(x[i] - x0[i] - dt*v0[i])
                  - (0.5/beta_ - 1)*a0[i];
                v1[i] = v0[i] + dt*((1 - gamma_)*a0[i] + gamma_*a1[i]);
            }
            else
            {
                v1[i] = (x[i] - x0[i])/dt;
            }
            if (!fixed[i])
            {
                contact_->constrainKinematics(i, v0[i], t1, v1[i], a1[i]);
            }
        }
    };

    // Residual on the dofs at positions x; the force scale of the
    // convergence test
    eVec R;
    vectorField rInt(n, Zero);
    scalar fScale = 0;
    scalar dVol = 0;
    auto residual = [&](const pointField& x) -> scalar
    {
        kinematics(x);
        if (volume)
        {
            sheet.setTrialPressure(p);
        }

        // A trial state the law rejects (a collapsed element): no
        // residual, the line search or the step cut goes back
        const bool throwing = FatalError.throwExceptions(true);
        try
        {
            sheet.setTrialState(x, v1, t1);
        }
        catch (const Foam::error&)
        {
            FatalError.throwExceptions(throwing);
            return GREAT;
        }
        FatalError.throwExceptions(throwing);

        const vectorField& fi = sheet.internalForces();
        const vectorField& fe = sheet.externalForces();
        scalar si = 0, se = 0, sa = 0;
        R.resize(nDof);
        forAll(x, i)
        {
            if (fixed[i])
            {
                // The clamps' and stuck nodes' forces (their reactions)
                // in the force scale: a loading by the clamps alone has
                // none on the free nodes at equilibrium
                for (label k = 0; k < nPerNode && nodes.counted(i); ++k)
                {
                    si += sqr(fi[i] & basis[k]);
                    se += sqr(fe[i] & basis[k]);
                }
                continue;
            }
            vector r = fi[i] - fe[i];
            vector ma(Zero);
            if (inertia_)
            {
                ma = m[i]*(a1[i] + c*v1[i]);
                r += ma;
            }
            rInt[i] = r;

            // The force scale over all the scheme's directions (a node
            // held on a tool carries its weight in the eliminated one;
            // a node shared by processors counts once; the prescribed
            // nodes above)
            for (label k = 0; k < nPerNode && nodes.counted(i); ++k)
            {
                si += sqr(fi[i] & basis[k]);
                se += sqr(fe[i] & basis[k]);
                sa += sqr(ma & basis[k]);
            }
            if (dof0[i] < 0) continue;
            if (penalty)
            {
                r -= contact_->force(i, x[i], v1[i], t1, rInt[i]);
            }
            const FixedList<vector, 3>& bi = nodeBasis[i];
            for (label k = 0; k < nFree[i]; ++k)
            {
                R(dof0[i] + k) = r & bi[k];
            }
        }
        if (sheetNodes::parallel())
        {
            reduce(si, sumOp<scalar>());
            reduce(se, sumOp<scalar>());
            reduce(sa, sumOp<scalar>());
        }
        fScale = Foam::sqrt(max(si, max(se, sa)));
        if (volume)
        {
            dVol = sheet.enclosedVolume() - Vtarget;
        }
        return dofs.norm(R);
    };

    // Volume control: the stiffness kV [N/m^3] that weighs the volume
    // error against |R| in the line search (|f_p|/|dV/dp| of the
    // linearised step); its convergence: |V - V(t1)| <= tolerance Vscale
    scalar kV = 0;
    auto merit = [&](const scalar rf) -> scalar
    {
        return volume ? Foam::sqrt(sqr(rf) + sqr(kV*dVol)) : rf;
    };
    auto volumeConverged = [&]() -> bool
    {
        return !volume || mag(dVol) <= tolerance_*Vscale;
    };

    // Predictor: a1 = a0 (the quasi-static one: the velocity continues)
    pointField x(x0);
    forAll(x, i)
    {
        if (fixed[i])
        {
            x[i] = sheet.prescribedPosition(i, t1);
        }
        else if (inertia_)
        {
            x[i] = x0[i] + dt*v0[i] + 0.5*sqr(dt)*a0[i];
        }
        else
        {
            x[i] = x0[i] + dt*v0[i];
        }
    }
    if (sheet.planeStrain())
    {
        const pointField& X0 = sheet.referencePoints();
        forAll(x, i)
        {
            x[i] -= ((x[i] - X0[i]) & ePS)*ePS;
        }
    }

    // The nodes held on the tools (and the new penetrations of the
    // predictor) on their constraints, then the dofs
    contact_->project(x, t1, true);
    numberDofs();

    scalar r = residual(x);
    if (!(r < GREAT))
    {
        Info<< type() << ": t = " << t1 << " dt = " << dt
            << " the predictor is rejected by the law" << endl;
        if (volume)
        {
            sheet.setTrialPressure(p0);
        }
        sheet.setTrialState(x0, v0, t);
        return false;
    }
    DynamicList<scalar> history;
    history.append(r);

    const std::vector<label> none;
    std::vector<Eigen::Triplet<double>> triplets;
    scalar solveTime = 0;
    scalar shift = 0;
    word used;
    // With tools the contact stiffness is set at the first tangent: at
    // least one iteration
    bool converged =
        !penalty && volumeConverged()
     && (r <= tolerance_*fScale || r < VSMALL);
    bool smallStep = false;
    label iter = 0;
    label iterPass = 0;
    const scalar setTolerance = contact_->updateTolerance();
    bool setChecked = false;

    while (!converged && iterPass < maxIterations_)
    {
        ++iter;
        ++iterPass;

        // Modified Newton (tangentReuse > 1): the last tangent again while
        // it is younger than tangentReuse iterations, on the same dofs and
        // step (to the round-off of the steps to the write times), and its
        // last correction lowered |R| tenfold; the
        // convergence test on |R| is the same
        // (the master holds the tangent of a parallel run)
        const label nHist = history.size();
        bool reuseTangent =
            tangentReuse_ > 1 && shift == 0
         && !(penalty && iter == 1 && contact_->stiffnessFromTangent())
         && tangentAge_ < tangentReuse_
         && (!dofs.solving() || tangent_.rows() == dofs.size())
         && mag(tangentDeltaT_ - dt) <= 1e-6*dt
         && tangentDofs_ == dof0
         && (iterPass == 1 || history[nHist - 1] < 0.1*history[nHist - 2]);
        if (sheetNodes::parallel())
        {
            reduce(reuseTangent, andOp<bool>());
        }

        // The tangent: serial runs fill it in place on the fixed pattern
        // of the sheet's node graph (sheetTangentPattern; the first
        // assembly on a mesh records the graph from the triplets), parallel
        // ones gather the triplets of the processors on the master
        spMat Kgathered;
        const spMat* Kp = nullptr;
        scalar diagMax = 0;
        if (reuseTangent)
        {
            Kp = &tangent_;
            diagMax = tangentDiagMax_;
            ++tangentAge_;
        }
        else
        {
            const bool fill =
                !sheetNodes::parallel() && pattern_.hasGraph(sheet.triangles());
            const bool recording = !sheetNodes::parallel() && !fill;
            if (fill)
            {
                pattern_.setDofs(dof0, nFree, nDof);
            }
            else
            {
                triplets.clear();
                if (recording)
                {
                    pattern_.startRecording();
                }
            }
            bool outsidePattern = false;

            // The entries (row k of node a, column l of node b)
            auto addBlock =
                [&](const label a, const label b, const label k, const label l,
                    const scalar value)
                {
                    if (fill)
                    {
                        scalar* Kab = pattern_.block(b, a);
                        if (Kab)
                        {
                            Kab[k + l*pattern_.columnStride(b)] += value;
                        }
                        else
                        {
                            outsidePattern = true;
                        }
                    }
                    else
                    {
                        triplets.emplace_back(dof0[a] + k, dof0[b] + l, value);
                    }
                };

            const scalar mFactor =
                inertia_ ? (dadx + c*gamma_/(beta_*dt)) : 0;
            // (the nodal blocks from the counted copy of a node)
            forAll(x, i)
            {
                if (dof0[i] < 0 || !nodes.counted(i)) continue;
                for (label k = 0; k < nFree[i]; ++k)
                {
                    addBlock(i, i, k, k, mFactor*m[i]);
                }
            }
            // The contact forces that depend on the nodes' reactions
            // (friction on the normal reaction): their rows gain w n^T K
            boolList coupled(n, false);
            vectorField cn(n, Zero), cw(n, Zero);
            if (penalty)
            {
                forAll(x, i)
                {
                    coupled[i] =
                        dof0[i] >= 0
                     && contact_->reactionCoupling(i, cn[i], cw[i]);
                }
            }
            const bool throwing = FatalError.throwExceptions(true);
            bool tangentOk = true;
            try
            {
            sheet.triangleTangents
            (
                dvdx,
                [&](const labelUList& tp, const scalarSquareMatrix& Ke)
                {
                    if (recording)
                    {
                        pattern_.record(tp);
                    }
                    forAll(tp, a)
                    {
                        const label da = dof0[tp[a]];
                        if (da < 0) continue;
                        forAll(tp, b)
                        {
                            const label db = dof0[tp[b]];
                            if (db < 0) continue;
                            tensor Kab;
                            for (direction p = 0; p < 3; ++p)
                            {
                                for (direction q = 0; q < 3; ++q)
                                {
                                    Kab(p, q) = Ke(3*a + p, 3*b + q);
                                }
                            }
                            const FixedList<vector, 3>& ba = nodeBasis[tp[a]];
                            const FixedList<vector, 3>& bb = nodeBasis[tp[b]];
                            const label na = nFree[tp[a]];
                            const label nb = nFree[tp[b]];
                            scalar* Kfill =
                                fill ? pattern_.block(tp[b], tp[a]) : nullptr;
                            const label sb =
                                fill ? pattern_.columnStride(tp[b]) : 0;
                            if (fill && !Kfill)
                            {
                                outsidePattern = true;
                                continue;
                            }
                            for (label k = 0; k < na; ++k)
                            {
                                const vector Kb = Kab.T() & ba[k];
                                for (label l = 0; l < nb; ++l)
                                {
                                    const scalar kkl = Kb & bb[l];
                                    // row k of a, column l of b
                                    if (fill)
                                    {
                                        Kfill[k + l*sb] += kkl;
                                    }
                                    else
                                    {
                                        triplets.emplace_back
                                        (
                                            da + k, db + l, kkl
                                        );
                                    }
                                    if (a == b && k == l)
                                    {
                                        diagMax = max(diagMax, mag(kkl));
                                    }
                                }
                            }
                            if (coupled[tp[a]])
                            {
                                const vector Kn = Kab.T() & cn[tp[a]];
                                for (label l = 0; l < nb; ++l)
                                {
                                    const scalar knl = Kn & bb[l];
                                    for (label k = 0; k < na; ++k)
                                    {
                                        addBlock
                                        (
                                            tp[a], tp[b], k, l,
                                            (ba[k] & cw[tp[a]])*knl
                                        );
                                    }
                                }
                            }
                        }
                    }
                }
            );
            }
            catch (const Foam::error&)
            {
                tangentOk = false;
            }
            FatalError.throwExceptions(throwing);
            if (outsidePattern)
            {
                FatalErrorInFunction
                    << "an element block outside the tangent's pattern (the"
                    << " node graph of the sheet's elements)"
                    << abort(FatalError);
            }
            if (sheetNodes::parallel())
            {
                reduce(tangentOk, andOp<bool>());
            }
            if (!tangentOk)
            {
                break;
            }
            forAll(x, i)
            {
                if (dof0[i] >= 0)
                {
                    diagMax = max(diagMax, mFactor*m[i]);
                }
            }
            if (sheetNodes::parallel())
            {
                reduce(diagMax, maxOp<scalar>());
            }

            if (penalty)
            {
                // The contact stiffness from the diagonal of the first
                // tangent, fixed for the step (then the residual with it)
                if (iter == 1)
                {
                    scalarField diag(nDof, 0);
                    if (fill)
                    {
                        pattern_.diagonal(diag);
                    }
                    else
                    {
                        for (const auto& tr : triplets)
                        {
                            const label row = tr.row();
                            if (row == tr.col())
                            {
                                diag[row] += tr.value();
                            }
                        }
                    }
                    dofs.sumDiagonal(diag);
                    contact_->setStiffness(dof0, nPerNode, diag);
                    r = residual(x);
                    history[0] = r;
                }

                // The contact blocks of the nodes
                forAll(x, i)
                {
                    tensor Kc;
                    if
                    (
                        dof0[i] < 0 || !nodes.counted(i)
                     || !contact_->tangent(i, x[i], v1[i], t1, dvdx, basis, Kc)
                    )
                    {
                        continue;
                    }
                    const FixedList<vector, 3>& bi = nodeBasis[i];
                    for (label k = 0; k < nFree[i]; ++k)
                    {
                        const vector Kb = Kc.T() & bi[k];
                        for (label l = 0; l < nFree[i]; ++l)
                        {
                            addBlock(i, i, k, l, Kb & bi[l]);
                        }
                    }
                }
                if (outsidePattern)
                {
                    FatalErrorInFunction
                        << "a contact block outside the tangent's pattern"
                        << abort(FatalError);
                }
            }

            // The system: on the master in parallel
            if (fill)
            {
                Kp = &pattern_.matrix();
            }
            else
            {
                dofs.gather(triplets);
                Kgathered.resize(dofs.size(), dofs.size());
                Kgathered.setFromTriplets(triplets.begin(), triplets.end());
                Kp = &Kgathered;
                if (recording)
                {
                    pattern_.setGraph(n, sheet.triangles());
                }
            }
            ++nTangents_;
            if (tangentReuse_ > 1)
            {
                tangent_ = *Kp;
                tangentDofs_ = dof0;
                tangentDeltaT_ = dt;
                tangentDiagMax_ = diagMax;
                tangentAge_ = 1;
            }
        }
        const spMat& K = *Kp;

        // Solve, with a diagonal shift where the tangent is singular
        // (a flat membrane has no stiffness across its plane) or the
        // step does not lower the residual
        eVec du(nDof);
        bool ok = false;
        while (true)
        {
            // (a copy only with a shift: the tangent stays for the
            // next shift and the modified Newton)
            spMat Kshifted;
            const bool shifted = (shift > 0 && dofs.solving());
            if (shifted)
            {
                Kshifted = K;
                for (label k = 0; k < dofs.size(); ++k)
                {
                    Kshifted.coeffRef(k, k) += shift*diagMax;
                }
            }
            const spMat& Ks = (shifted ? Kshifted : K);
            cpuTime timer;
            scalar dp = 0;
            eVec dus;
            if (volume)
            {
                // Block elimination of the bordered system
                //     [K    -f_p] [dx]     [R        ]
                //     [g^T   0  ] [dp] = - [V - V(t1)]
                // (g = dV/dx, f_p = df_ext/dp on the dofs): with one
                // factorisation, dx = -K^-1 R + dp K^-1 f_p and dp from
                // the constraint row
                const vectorField gV(sheet.volumeGradient());
                const vectorField& fp = sheet.nodeAreas();
                eVec b0(nDof), b1(nDof), g(nDof);
                forAll(x, i)
                {
                    if (dof0[i] < 0) continue;
                    for (label k = 0; k < nFree[i]; ++k)
                    {
                        b0(dof0[i] + k) = -R(dof0[i] + k);
                        b1(dof0[i] + k) = fp[i] & nodeBasis[i][k];
                        g(dof0[i] + k) = gV[i] & nodeBasis[i][k];
                    }
                }
                const eVec gs(dofs.gather(g));
                const eVec b0s(dofs.gather(b0));
                const eVec b1s(dofs.gather(b1));
                const label ns = b0s.size();
                sparseSolver::columns B(ns, 2), X(ns, 2);
                B.col(0) = b0s;
                B.col(1) = b1s;
                if (dofs.solving())
                {
                    ok = linearSolver_->solveColumns(Ks, B, X);
                    if (ok)
                    {
                        const scalar gb = gs.dot(X.col(1));
                        ok = (mag(gb) > VSMALL);
                        if (ok)
                        {
                            dp = -(dVol + gs.dot(X.col(0)))/gb;
                            dus = X.col(0) + dp*X.col(1);
                            kV = B.col(1).norm()/mag(gb);
                            ok = dus.allFinite();
                        }
                    }
                }
                sheetDofs::broadcast(dp);
                sheetDofs::broadcast(kV);
            }
            else
            {
                const eVec Rs(dofs.gather(R));
                if (dofs.solving())
                {
                    ok = linearSolver_->solve(Ks, -Rs, dus);
                }
            }
            sheetDofs::broadcast(ok);
            if (ok)
            {
                du = dofs.scatter(dus);
            }
            used = linearSolver_->used();
            solveTime += timer.cpuTimeIncrement();

            // A correction below the displacement tolerance: converged
            // (at the round-off floor of the residual the line search
            // cannot lower it any more)
            if (ok && dofs.maxNorm(du) < dxTolerance_)
            {
                p += dp;
                forAll(x, i)
                {
                    if (dof0[i] < 0) continue;
                    for (label k = 0; k < nFree[i]; ++k)
                    {
                        x[i] += du(dof0[i] + k)*nodeBasis[i][k];
                    }
                }
                contact_->project(x, t1, false);
                r = residual(x);
                // ... only near the solution (a stiff contact or a
                // singular tangent makes small corrections far from it)
                smallStep = (r <= Foam::sqrt(tolerance_)*fScale);
                ok = (r < GREAT);
                break;
            }

            if (ok)
            {
                // Backtracking line search on |R|
                const pointField xStart(x);
                const scalar pStart = p;
                const scalar rStart = merit(r);
                scalar lambda = 1;
                bool decreased = false;
                for (label ls = 0; ls < 30; ++ls)
                {
                    x = xStart;
                    p = pStart + lambda*dp;
                    forAll(x, i)
                    {
                        if (dof0[i] < 0) continue;
                        for (label k = 0; k < nFree[i]; ++k)
                        {
                            x[i] +=
                                (lambda*du(dof0[i] + k))*nodeBasis[i][k];
                        }
                    }
                    contact_->project(x, t1, false);
                    r = residual(x);
                    if (r < GREAT && merit(r) < (1 - 1e-4*lambda)*rStart)
                    {
                        decreased = true;
                        break;
                    }
                    lambda *= 0.5;
                }
                if (decreased)
                {
                    break;
                }
                x = xStart;
                p = pStart;
                r = residual(x);
                ok = false;
            }

            // No solution or no decrease: raise the shift
            shift = (shift > 0 ? 100*shift : 1e-8);
            if (shift > 1)
            {
                break;
            }
        }

        if (!ok)
        {
            break;
        }

        // The shift is a globalisation only: lower it again
        shift = (shift > 1e-8 ? 0.01*shift : 0);

        history.append(r);
        converged =
            (r <= tolerance_*fScale || smallStep) && volumeConverged();

        // Converged with this active set of the tools: update it (the
        // nodes the tools pull released, new penetrations held) and
        // solve again with the new constraints; with the contact's
        // updateTolerance also once a set before convergence
        const bool earlyUpdate =
            !converged && !setChecked && setTolerance > 0
         && r <= setTolerance*fScale;
        if (converged || earlyUpdate)
        {
            const label changed =
                sheetDofs::combineChanges(contact_->update(x, rInt, t1));
            if (changed < 0)
            {
                converged = false;
                break;
            }
            if (changed > 0)
            {
                numberDofs();
                r = residual(x);
                history.append(r);
                converged = false;
                smallStep = false;
                iterPass = 0;
                setChecked = false;
            }
            else if (earlyUpdate)
            {
                setChecked = true;
            }
        }
    }

    nIterations_ += iter;

    Info<< type() << ": t = " << t1 << " dt = " << dt << " Newton "
        << iter << (converged ? "" : " NOT CONVERGED") << " |R| =";
    for (const scalar rk : history)
    {
        Info<< ' ' << rk;
    }
    Info<< " (tol " << tolerance_*fScale << ", " << used
        << ") solve " << solveTime << " s";
    if (tangentReuse_ > 1)
    {
        Info<< " tangents " << nTangents_;
    }
    if (volume)
    {
        Info<< " p = " << p << " V - V(t1) = " << dVol;
    }
    Info<< endl;

    if (!converged)
    {
        // Back to the state at t
        if (volume)
        {
            sheet.setTrialPressure(p0);
        }
        sheet.setTrialState(x0, v0, t);
        return false;
    }

    // The scheme's own dissipation: the work of the inertia and damping
    // forces on the step less the change of kinetic energy and the damping
    // loss the sheet counts (finishImplicitStep).  Zero for Newmark's
    // average acceleration (x1 - x0 = dt (v0 + v1)/2); not where the
    // kinematics are constrained (a node landing on a tool loses its
    // normal velocity) or with gamma > 1/2.  The acceleration at t: the
    // last step's, the one the tools' reactions at t balance (a0 after a
    // restart or a switch of scheme).  Not with the kinematic contact's
    // tools: they move the nodes after the step (applyTools), outside the
    // scheme's kinematics
    const bool toolsAfterStep =
        sheet.tools().size() && contact_->type() == "kinematic";
    if (inertia_ && !toolsAfterStep)
    {
        const bool last =
            aLast_.size() == n
         && mag(aLastTime_ - t) <= SMALL*max(scalar(1), mag(t));
        const vectorField& aStart = (last ? aLast_ : a0);
        scalar D = 0;
        forAll(x, i)
        {
            // a shared node once (the access function sums the ranks)
            if (sheet.clamped()[i] || !nodes.counted(i)) continue;
            const vector dx = x[i] - x0[i];
            D +=
                0.5*m[i]*((aStart[i] + a1[i]) & dx)
              - 0.5*m[i]*(magSqr(v1[i]) - magSqr(v0[i]));
            if (!sheet.nodeStuck(i))
            {
                const vector vm = 0.5*(v0[i] + v1[i]);
                D += c*m[i]*((vm & dx) - magSqr(vm)*dt);
            }
        }
        sheet.addSchemeDissipation(D);
        aLast_ = a1;
        aLastTime_ = t1;
    }

    // The tools on the converged step, the energies and counters
    contact_->finish(sheet, type(), t, dt, x0, v0, fInt0, fExt0, x);
    ++nSteps_;

    // The next step
    if (iter <= growIterations_)
    {
        deltaT_ = min(growFactor_*deltaT_, maxDeltaT_);
    }

    return true;
}


// ************************************************************************* //
