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

#include "coupledUpSolver.H"
#include "fvc.H"
#include "reconstructFlux.H"
#include "symmetryPlaneFvPatch.H"
#include "symmetryFvPatch.H"
#include "wedgeFvPatch.H"
#include "snGradScheme.H"
#include "Tuple2.H"

#include <functional>
#include <vector>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(coupledUpSolver, 0);
}


class Foam::coupledUpSolver::impl
{
public:

    typedef Eigen::SparseMatrix<double, Eigen::ColMajor, int> matrix;

    Eigen::SparseLU<matrix, Eigen::COLAMDOrdering<int>> lu;

    //- Non-zeros of the analysed pattern (-1: none yet)
    long nnz = -1;

    //- The row scaling of the factorised matrix
    Eigen::VectorXd rowScale;
};


namespace
{

// A face of a cell: internal (patchi -1, i the face) or the local face i of
// a (non-empty) patch
struct cellFace
{
    Foam::label patchi;
    Foam::label i;
};

// How the velocity of a boundary face enters its flux
enum class patchFlux { fixed, cell, none };

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coupledUpSolver::coupledUpSolver
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    cmpts_(),
    nonOrth_
    (
        dict.getOrDefault<word>("nonOrthogonalCorrection", "explicit")
    ),
    impl_(new impl)
{
    if
    (
        nonOrth_ != "explicit" && nonOrth_ != "flux"
     && nonOrth_ != "implicit"
    )
    {
        FatalIOErrorInFunction(dict)
            << "Unknown nonOrthogonalCorrection " << nonOrth_ << " in "
            << dict.name() << "; valid: explicit, flux, implicit"
            << exit(FatalIOError);
    }
    Info<< "coupledUpSolver: nonOrthogonalCorrection " << nonOrth_ << endl;

    if (Pstream::parRun())
    {
        FatalIOErrorInFunction(dict)
            << "coupling coupled (the block-coupled u-p solve, Eigen's"
            << " sparse LU) is serial only; for a decomposed run set"
            << " coupling segregated in " << dict.name() << exit(FatalIOError);
    }

    forAll(mesh.boundary(), patchi)
    {
        if (mesh.boundary()[patchi].coupled())
        {
            FatalIOErrorInFunction(dict)
                << "coupling coupled: patch " << mesh.boundary()[patchi].name()
                << " is coupled (" << mesh.boundary()[patchi].type()
                << "), which the block solve does not assemble; set"
                << " coupling segregated in " << dict.name()
                << exit(FatalIOError);
        }
    }

    const Vector<label>& solutionD = mesh.solutionD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solutionD[d] == 1)
        {
            cmpts_.append(d);
        }
    }
}


Foam::coupledUpSolver::~coupledUpSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::coupledUpSolver::solve
(
    const fvVectorMatrix& UEqn,
    const fvScalarMatrix& compressibility,
    const List<phase>& phases,
    const surfaceScalarField& phiRel,
    const tmp<surfaceScalarField>& muf,
    volVectorField& U,
    volScalarField& p,
    const bool refactorise,
    const volSymmTensorField* dmudD
)
{
    const fvMesh& mesh = mesh_;
    const label nCells = mesh.nCells();
    const label nU = cmpts_.size();
    const label nb = nU + 1;
    const label nInt = mesh.nInternalFaces();

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const surfaceVectorField& Sf = mesh.Sf();
    const surfaceScalarField& magSf = mesh.magSf();
    const surfaceScalarField& w = mesh.weights();
    const surfaceScalarField& dc = mesh.nonOrthDeltaCoeffs();

    const auto iU = [nb](label celli, label k) { return celli*nb + k; };
    const auto iP = [nb, nU](label celli) { return celli*nb + nU; };

    // The momentum diagonal A (per volume) and its face interpolate, the
    // face normals over A_f, the inverse of reconstruct's sum n Sf
    const volScalarField AU(UEqn.A());
    const surfaceScalarField Af(fvc::interpolate(AU));
    const surfaceVectorField SfHat(Sf/magSf);
    const surfaceVectorField g(SfHat/Af);
    const volTensorField invT(inv(fvc::surfaceSum(SfHat*Sf)));

    // snGrad(p) |Sf| on a face: implicit dc (pN - pP) (patches: the
    // condition's gradient coefficients), the non-orthogonal correction
    // from the current p
    const surfaceScalarField snGradp(fvc::snGrad(p));
    scalarField corr(nInt, Zero);
    forAll(corr, facei)
    {
        corr[facei] =
            magSf[facei]
           *(snGradp[facei] - dc[facei]*(p[nei[facei]] - p[own[facei]]));
    }

    PtrList<scalarField> gIC(mesh.boundary().size());
    PtrList<scalarField> gBC(mesh.boundary().size());
    forAll(mesh.boundary(), patchi)
    {
        gIC.set
        (
            patchi,
            new scalarField(p.boundaryField()[patchi].gradientInternalCoeffs())
        );
        gBC.set
        (
            patchi,
            new scalarField(p.boundaryField()[patchi].gradientBoundaryCoeffs())
        );
    }

    // The faces of each cell (the patches' faces of an empty patch are
    // not finite-volume faces)
    List<List<cellFace>> faces(nCells);
    {
        const cellList& cells = mesh.cells();
        const polyBoundaryMesh& pbm = mesh.boundaryMesh();
        forAll(cells, celli)
        {
            const cell& c = cells[celli];
            List<cellFace>& cf = faces[celli];
            cf.setSize(c.size());
            label n = 0;
            for (const label facei : c)
            {
                if (facei < nInt)
                {
                    cf[n++] = cellFace{-1, facei};
                }
                else
                {
                    const label patchi = pbm.whichPatch(facei);
                    if (mesh.boundary()[patchi].size())
                    {
                        cf[n++] =
                            cellFace{patchi, facei - pbm[patchi].start()};
                    }
                }
            }
            cf.setSize(n);
        }
    }

    std::vector<Eigen::Triplet<double>> T;
    T.reserve(size_t(nCells)*size_t(nb)*60);
    Eigen::VectorXd rhs(Eigen::VectorXd::Zero(nCells*nb));

    // The current iterate, for the linearised (deferred-correction) terms
    Eigen::VectorXd x0(nCells*nb);
    for (label celli = 0; celli < nCells; ++celli)
    {
        forAll(cmpts_, k)
        {
            x0[iU(celli, k)] = U[celli][cmpts_[k]];
        }
        x0[iP(celli)] = p[celli];
    }

    // A coefficient of the system; in deferred mode (a linearised term
    // J x on the left, J x0 on the right) its product with x0 also goes
    // to the right-hand side and constant parts are dropped
    bool deferred = false;
    const auto emit = [&](label row, label col, scalar v)
    {
        T.emplace_back(row, col, v);
        if (deferred)
        {
            rhs[row] += v*x0[col];
        }
    };
    const auto addConst = [&](label row, scalar c)
    {
        if (!deferred)
        {
            rhs[row] -= c;
        }
    };

    // The non-orthogonal correction k_f . (grad x)_f of a face (Gauss
    // linear gradient of the linear face values, the patches' value
    // coefficients), linearised: its Jacobian J on both sides, a J (x -
    // x0) next to the lagged a corr_f, so that the converged equations are
    // unchanged and only the lagging goes.  col(Y) the unknown of cell Y,
    // bIC(patchi, i) the patch face value's coefficient of its cell's
    // (only where the schemes correct: snGrad(p), the momentum Laplacian
    // Gauss linear with a correcting snGrad)
    const bool corrP =
        nonOrth_ != "explicit"
     && fv::snGradScheme<scalar>::New
        (
            mesh, mesh.snGradScheme("snGrad(" + p.name() + ')')
        )().corrected();
    bool corrU = false;
    if (nonOrth_ == "implicit" && muf.valid())
    {
        ITstream& is = mesh.laplacianScheme
        (
            "laplacian(" + muf().name() + ',' + U.name() + ')'
        );
        const word gauss(is);
        const word interp(is);
        corrU =
            gauss == "Gauss" && interp == "linear"
         && fv::snGradScheme<vector>::New(mesh, is)().corrected();
    }
    const surfaceVectorField& kf = mesh.nonOrthCorrectionVectors();
    const scalarField& V = mesh.V();
    PtrList<scalarField> pVIC(mesh.boundary().size());
    forAll(mesh.boundary(), patchi)
    {
        pVIC.set
        (
            patchi,
            new scalarField
            (
                p.boundaryField()[patchi].valueInternalCoeffs
                (
                    w.boundaryField()[patchi]
                )
            )
        );
    }
    const auto addCorrJ = [&]
    (
        label row,
        label facei,
        scalar a,
        const std::function<label(label)>& col,
        const std::function<scalar(label, label)>& bIC
    )
    {
        // (an orthogonal face: k is round-off, whose entries would only
        // add fill-in)
        if (magSqr(kf[facei]) < 1e-18)
        {
            return;
        }
        const FixedList<label, 2> Xs({own[facei], nei[facei]});
        const FixedList<scalar, 2> wXs({w[facei], 1 - w[facei]});
        for (label x = 0; x < 2; ++x)
        {
            const label X = Xs[x];
            const vector kX(a*wXs[x]*kf[facei]/V[X]);
            for (const cellFace& f2 : faces[X])
            {
                const auto add = [&](label Y, scalar v)
                {
                    if (v != 0)
                    {
                        T.emplace_back(row, col(Y), v);
                        rhs[row] += v*x0[col(Y)];
                    }
                };
                if (f2.patchi < 0)
                {
                    const scalar v =
                        (own[f2.i] == X ? 1 : -1)*(kX & Sf[f2.i]);
                    add(own[f2.i], v*w[f2.i]);
                    add(nei[f2.i], v*(1 - w[f2.i]));
                }
                else
                {
                    add
                    (
                        X,
                        (kX & Sf.boundaryField()[f2.patchi][f2.i])
                       *bIC(f2.patchi, f2.i)
                    );
                }
            }
        }
    };
    const std::function<label(label)> colP = [&](label Y) { return iP(Y); };
    const std::function<scalar(label, label)> bICp =
        [&](label patchi, label i) { return pVIC[patchi][i]; };

    // c snGrad(p)|Sf| of face f into row (implicitCorr: its non-orthogonal
    // correction linearised)
    const auto addS = [&]
    (
        label row, const cellFace& f, scalar c, bool implicitCorr
    )
    {
        if (f.patchi < 0)
        {
            const scalar a = c*magSf[f.i]*dc[f.i];
            emit(row, iP(nei[f.i]), a);
            emit(row, iP(own[f.i]), -a);
            addConst(row, c*corr[f.i]);
            if (implicitCorr)
            {
                addCorrJ(row, f.i, c*magSf[f.i], colP, bICp);
            }
        }
        else
        {
            const label celli = mesh.boundary()[f.patchi].faceCells()[f.i];
            const scalar a = c*magSf.boundaryField()[f.patchi][f.i];
            emit(row, iP(celli), a*gIC[f.patchi][f.i]);
            addConst(row, a*gBC[f.patchi][f.i]);
        }
    };

    const auto gOf = [&](const cellFace& f) -> const vector&
    {
        return f.patchi < 0 ? g[f.i] : g.boundaryField()[f.patchi][f.i];
    };

    // v . Gp_X into row, Gp = invT & sum_f g_f snGrad(p)_f |Sf|
    const auto addGp = [&](label row, label X, const vector& v)
    {
        const vector vT(v & invT[X]);
        for (const cellFace& f : faces[X])
        {
            addS(row, f, vT & gOf(f), corrP && nonOrth_ == "implicit");
        }
    };

    // Momentum rows: the matrix with its boundary coefficients, and the
    // pressure force D_P Gp_P
    const scalarField& diag = UEqn.diag();
    const scalarField& upper = UEqn.upper();
    const scalarField& lower = UEqn.hasLower() ? UEqn.lower() : UEqn.upper();
    const vectorField& source = UEqn.source();

    forAll(cmpts_, k)
    {
        const direction d = cmpts_[k];

        scalarField D(diag);
        scalarField b(source.component(d));

        forAll(mesh.boundary(), patchi)
        {
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            const vectorField& ic = UEqn.internalCoeffs()[patchi];
            const vectorField& bc = UEqn.boundaryCoeffs()[patchi];
            forAll(fc, i)
            {
                D[fc[i]] += ic[i][d];
                b[fc[i]] += bc[i][d];
            }
        }

        for (label celli = 0; celli < nCells; ++celli)
        {
            T.emplace_back(iU(celli, k), iU(celli, k), D[celli]);
            rhs[iU(celli, k)] += b[celli];

            vector e(Zero);
            e[d] = AU[celli]*V[celli];
            addGp(iU(celli, k), celli, e);
        }

        for (label facei = 0; facei < nInt; ++facei)
        {
            T.emplace_back(iU(own[facei], k), iU(nei[facei], k), upper[facei]);
            T.emplace_back(iU(nei[facei], k), iU(own[facei], k), lower[facei]);
        }

        // The non-orthogonal correction of -laplacian(muf, U) (its
        // source in UEqn.H) linearised the same way (nonOrthogonalCorrection
        // implicit; the value coefficients of the patches per component)
        if (corrU)
        {
            const surfaceScalarField& mu = muf();
            PtrList<scalarField> uVIC(mesh.boundary().size());
            forAll(mesh.boundary(), patchi)
            {
                uVIC.set
                (
                    patchi,
                    new scalarField
                    (
                        U.boundaryField()[patchi].valueInternalCoeffs
                        (
                            w.boundaryField()[patchi]
                        )().component(d)
                    )
                );
            }
            const std::function<label(label)> colU =
                [&](label Y) { return iU(Y, k); };
            const std::function<scalar(label, label)> bICU =
                [&](label patchi, label i) { return uVIC[patchi][i]; };
            for (label facei = 0; facei < nInt; ++facei)
            {
                const scalar a = mu[facei]*magSf[facei];
                addCorrJ(iU(own[facei], k), facei, -a, colU, bICU);
                addCorrJ(iU(nei[facei], k), facei, a, colU, bICU);
            }
        }
    }

    // The transpose part of the stress, explicit in UEqn.H
    //     -div(muf (Sf & interpolate(dev2(grad(U)^T)))),
    // linearised: its Jacobian J (Gauss gradient from the linear face
    // values of U, the patches' value coefficients) on both sides,
    //     (M - J) U = b - J U_old,
    // so that the converged equations are those of UEqn.H.  At a melt
    // front (viscosity ratio 1e4) the lagged term alone needs tens of
    // outer iterations.  At a patch the face value of the gradient is
    // taken as the cell's (J only: the explicit term is exact)
    if (muf.valid())
    {
        const surfaceScalarField& mu = muf();

        PtrList<vectorField> vIC(mesh.boundary().size());
        forAll(mesh.boundary(), patchi)
        {
            vIC.set
            (
                patchi,
                new vectorField
                (
                    U.boundaryField()[patchi].valueInternalCoeffs
                    (
                        w.boundaryField()[patchi]
                    )
                )
            );
        }

        const auto addTranspose = [&]
        (
            const vector& S,        // Sf of the face of the stress
            scalar muS,             // its viscosity
            const FixedList<label, 2>& rows,
            const FixedList<scalar, 2>& signs,
            label nRows,
            const FixedList<label, 2>& Xs,
            const FixedList<scalar, 2>& wXs,
            label nX
        )
        {
            for (label x = 0; x < nX; ++x)
            {
                const label X = Xs[x];
                const scalar cX = muS*wXs[x]/V[X];
                for (const cellFace& f2 : faces[X])
                {
                    FixedList<label, 2> Ys;
                    FixedList<vector, 2> wYs;
                    label nY = 0;
                    vector S2;
                    scalar s2 = 1;
                    if (f2.patchi < 0)
                    {
                        S2 = Sf[f2.i];
                        s2 = own[f2.i] == X ? 1 : -1;
                        Ys[0] = own[f2.i];
                        wYs[0] = w[f2.i]*vector::one;
                        Ys[1] = nei[f2.i];
                        wYs[1] = (1 - w[f2.i])*vector::one;
                        nY = 2;
                    }
                    else
                    {
                        S2 = Sf.boundaryField()[f2.patchi][f2.i];
                        Ys[0] = X;
                        wYs[0] = vIC[f2.patchi][f2.i];
                        nY = 1;
                    }

                    for (label y = 0; y < nY; ++y)
                    {
                        const label Y = Ys[y];
                        forAll(cmpts_, ka)
                        {
                            const direction a = cmpts_[ka];
                            forAll(cmpts_, kj)
                            {
                                const direction j = cmpts_[kj];
                                const scalar C =
                                    cX*s2*wYs[y][j]
                                   *(S2[a]*S[j] - (2.0/3.0)*S[a]*S2[j]);
                                if (C == 0)
                                {
                                    continue;
                                }
                                for (label r = 0; r < nRows; ++r)
                                {
                                    const scalar v = -signs[r]*C;
                                    T.emplace_back
                                    (
                                        iU(rows[r], ka), iU(Y, kj), v
                                    );
                                    rhs[iU(rows[r], ka)] += v*U[Y][j];
                                }
                            }
                        }
                    }
                }
            }
        };

        for (label facei = 0; facei < nInt; ++facei)
        {
            addTranspose
            (
                Sf[facei], mu[facei],
                {own[facei], nei[facei]}, {1, -1}, 2,
                {own[facei], nei[facei]}, {w[facei], 1 - w[facei]}, 2
            );
        }
        forAll(mesh.boundary(), patchi)
        {
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            const vectorField gICU
            (
                U.boundaryField()[patchi].gradientInternalCoeffs()
            );
            forAll(fc, i)
            {
                const label P = fc[i];
                const vector& S = Sf.boundaryField()[patchi][i];
                const scalar muS = mu.boundaryField()[patchi][i];
                addTranspose(S, muS, {P, P}, {1, 0}, 1, {P, P}, {1, 0}, 1);

                // The patch value of grad(U) is the cell's with its normal
                // derivative replaced by the condition's, G + n (snGrad U
                // - n.G): in Sf & dev2(.^T) that adds
                // (1/3) Sf (n.snGrad(U) - n.G.n)
                const vector n(S/mag(S));
                const auto add = [&](label Y, direction j, scalar C)
                {
                    forAll(cmpts_, ka)
                    {
                        const scalar v = -C*S[cmpts_[ka]]/3;
                        if (v == 0)
                        {
                            continue;
                        }
                        const label kj = findIndex(cmpts_, label(j));
                        T.emplace_back(iU(P, ka), iU(Y, kj), v);
                        rhs[iU(P, ka)] += v*U[Y][j];
                    }
                };
                forAll(cmpts_, kj)
                {
                    const direction j = cmpts_[kj];
                    add(P, j, muS*n[j]*gICU[i][j]);
                }
                for (const cellFace& f2 : faces[P])
                {
                    if (f2.patchi < 0)
                    {
                        const scalar s2 = own[f2.i] == P ? 1 : -1;
                        const scalar nS2 = s2*(n & Sf[f2.i])/V[P];
                        forAll(cmpts_, kj)
                        {
                            const direction j = cmpts_[kj];
                            add(own[f2.i], j, -muS*nS2*n[j]*w[f2.i]);
                            add(nei[f2.i], j, -muS*nS2*n[j]*(1 - w[f2.i]));
                        }
                    }
                    else
                    {
                        const scalar nS2 =
                            (n & Sf.boundaryField()[f2.patchi][f2.i])/V[P];
                        forAll(cmpts_, kj)
                        {
                            const direction j = cmpts_[kj];
                            add
                            (
                                P, j,
                               -muS*nS2*n[j]*vIC[f2.patchi][f2.i][j]
                            );
                        }
                    }
                }
            }
        }
    }

    // Newton for the viscosity's dependence on U: the viscous flux of a
    // face in UEqn.H is mu_f q_f, q_f = snGrad(U)|Sf| + Sf .
    // interpolate(dev2(grad(U)^T)), with mu_f the linear interpolate of
    // the cell viscosities, each a function of its cell's strain rate
    // D_X = symm(grad(U))_X (Gauss linear: the face values of U over
    // V_X); so d(mu_f) = sum_X w_X G_X : dD_X, G = dmudD.  Its Jacobian
    // -(+) q_f d(mu_f) in the owner (neighbour) rows, on both sides
    // (deferred, the converged equations unchanged).  The lagged (Picard)
    // viscosity leaves an error of dln(mu)/dln(shearRate) (-0.7 at
    // n = 0.3) of the shear stress's change per outer iteration
    if (muf.valid() && dmudD)
    {
        const volSymmTensorField& G = *dmudD;
        const volTensorField gradU(fvc::grad(U));
        const surfaceVectorField q
        (
            fvc::snGrad(U)*magSf
          + (Sf & fvc::interpolate(dev2(Foam::T(gradU))))
        );

        PtrList<vectorField> vIC(mesh.boundary().size());
        forAll(mesh.boundary(), patchi)
        {
            vIC.set
            (
                patchi,
                new vectorField
                (
                    U.boundaryField()[patchi].valueInternalCoeffs
                    (
                        w.boundaryField()[patchi]
                    )
                )
            );
        }

        // -sign_r qf d(mu) into the rows r, d(mu) = wX GX : dD_X
        const auto addViscosity = [&]
        (
            const vector& qf,
            const FixedList<label, 2>& rows,
            const FixedList<scalar, 2>& signs,
            label nRows,
            label X,
            const symmTensor& GX,
            scalar wX
        )
        {
            if (wX == 0 || magSqr(GX) == 0)
            {
                return;
            }
            for (const cellFace& f2 : faces[X])
            {
                // G_X : symm(S2 dU_f2)/V_X = (G_X . S2) . dU_f2/V_X
                FixedList<label, 2> Ys;
                FixedList<vector, 2> wYs;
                label nY = 0;
                vector GS;
                if (f2.patchi < 0)
                {
                    const scalar s2 = own[f2.i] == X ? 1 : -1;
                    GS = s2*(GX & Sf[f2.i]);
                    Ys[0] = own[f2.i];
                    wYs[0] = w[f2.i]*vector::one;
                    Ys[1] = nei[f2.i];
                    wYs[1] = (1 - w[f2.i])*vector::one;
                    nY = 2;
                }
                else
                {
                    GS = GX & Sf.boundaryField()[f2.patchi][f2.i];
                    Ys[0] = X;
                    wYs[0] = vIC[f2.patchi][f2.i];
                    nY = 1;
                }
                GS *= wX/V[X];

                for (label y = 0; y < nY; ++y)
                {
                    const label Y = Ys[y];
                    forAll(cmpts_, kj)
                    {
                        const direction j = cmpts_[kj];
                        const scalar c = GS[j]*wYs[y][j];
                        if (c == 0)
                        {
                            continue;
                        }
                        forAll(cmpts_, ka)
                        {
                            const direction a = cmpts_[ka];
                            for (label r = 0; r < nRows; ++r)
                            {
                                const scalar v = -signs[r]*qf[a]*c;
                                if (v == 0)
                                {
                                    continue;
                                }
                                T.emplace_back
                                (
                                    iU(rows[r], ka), iU(Y, kj), v
                                );
                                rhs[iU(rows[r], ka)] += v*U[Y][j];
                            }
                        }
                    }
                }
            }
        };

        for (label facei = 0; facei < nInt; ++facei)
        {
            const label P = own[facei];
            const label N = nei[facei];
            addViscosity(q[facei], {P, N}, {1, -1}, 2, P, G[P], w[facei]);
            addViscosity
            (
                q[facei], {P, N}, {1, -1}, 2, N, G[N], 1 - w[facei]
            );
        }

        // A patch face: mu_b the law at its cell's strain rate
        forAll(mesh.boundary(), patchi)
        {
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            forAll(fc, i)
            {
                const label P = fc[i];
                addViscosity
                (
                    q.boundaryField()[patchi][i], {P, P}, {1, 0}, 1, P,
                    G.boundaryField()[patchi][i], 1
                );
            }
        }
    }

    // Continuity rows: sum_f phi_f + compressibility = 0.  The velocity of
    // a boundary face, as constrainHbyA and the constraint patches give
    // it to the segregated flux: fixed (U_b, walls), none (symmetry: the
    // tangential part of the cell's), the cell's (assignable: vents),
    // rotated by the wedge's faceT
    const auto fluxKind = [&](label patchi, const fvPatchVectorField& Ub)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (isA<symmetryPlaneFvPatch>(pp) || isA<symmetryFvPatch>(pp))
        {
            return patchFlux::none;
        }
        return Ub.assignable() ? patchFlux::cell : patchFlux::fixed;
    };
    // (T & x) . Sf = x . (Sf & T)
    const auto faceSf = [&](label patchi, label i, const vector& Sfi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (isA<wedgeFvPatch>(pp))
        {
            return vector(Sfi & refCast<const wedgeFvPatch>(pp).faceT());
        }
        return Sfi;
    };

    const auto addUdot = [&](label row, label X, const vector& v)
    {
        forAll(cmpts_, k)
        {
            emit(row, iU(X, k), v[cmpts_[k]]);
        }
    };

    // c phi_f into row, phi_f the (absolute) flux of face f
    const auto addFlux = [&](label row, const cellFace& f, scalar c)
    {
        if (f.patchi < 0)
        {
            const label facei = f.i;
            const vector vP(c*w[facei]*Sf[facei]);
            const vector vN(c*(1 - w[facei])*Sf[facei]);
            addUdot(row, own[facei], vP);
            addUdot(row, nei[facei], vN);
            addGp(row, own[facei], vP);
            addGp(row, nei[facei], vN);
            addS(row, f, -c/Af[facei], corrP);
            return;
        }

        const label patchi = f.patchi;
        const label i = f.i;
        const fvPatchVectorField& Ub = U.boundaryField()[patchi];
        const patchFlux kind = fluxKind(patchi, Ub);
        if (kind == patchFlux::none)
        {
            return;
        }
        const vector& Sfi = Sf.boundaryField()[patchi][i];
        const label P = mesh.boundary()[patchi].faceCells()[i];
        if (kind == patchFlux::fixed)
        {
            addConst(row, c*(Ub[i] & Sfi));
        }
        else
        {
            const vector v(c*faceSf(patchi, i, Sfi));
            addUdot(row, P, v);
            addGp(row, P, v);
        }
        addS(row, f, -c/Af.boundaryField()[patchi][i], false);
    };

    for (label facei = 0; facei < nInt; ++facei)
    {
        addFlux(iP(own[facei]), cellFace{-1, facei}, 1);
        addFlux(iP(nei[facei]), cellFace{-1, facei}, -1);
    }
    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        forAll(fc, i)
        {
            addFlux(iP(fc[i]), cellFace{patchi, i}, 1);
        }
    }

    // The convective part of each phase's D rho_i/Dt in the
    // compressibilities, beta_i (div(phi, rho_i) - rho_i div(phi)) with
    // beta_i = alpha_i/rho_i, upwind rho_i (meltAirMixture): explicit in
    // the lagged flux there, linearised here in the flux (upwind side
    // from the lagged flux) as a deferred correction.  Across a melt
    // front rho_air follows the melt pressure, ten times the ambient: the
    // lagged term alone drives the vent air unstable (nonIsothermal)
    deferred = true;
    forAll(phases, phasei)
    {
        const volScalarField& beta = *phases[phasei].beta;
        const volScalarField& rho = *phases[phasei].rho;
        const volScalarField& psi = *phases[phasei].psi;

        for (label facei = 0; facei < nInt; ++facei)
        {
            const label P = own[facei];
            const label N = nei[facei];
            const label Up = phiRel[facei] >= 0 ? P : N;
            const scalar rhoUp = rho[Up];
            const cellFace f{-1, facei};
            if (beta[P]*(rhoUp - rho[P]) != 0)
            {
                addFlux(iP(P), f, beta[P]*(rhoUp - rho[P]));
            }
            if (beta[N]*(rhoUp - rho[N]) != 0)
            {
                addFlux(iP(N), f, -beta[N]*(rhoUp - rho[N]));
            }

            // ... and in p through rho (Newton): the downstream cell X of
            // beta_X (rho_Up - rho_X) phi_X, beta_X = alpha_X/rho_X
            const label X = Up == P ? N : P;
            const scalar phiX = X == P ? phiRel[facei] : -phiRel[facei];
            if (beta[X] != 0 && phiX != 0)
            {
                const scalar dUp = beta[X]*psi[Up]*phiX;
                const scalar dX =
                    -beta[X]*psi[X]*phiX*(rhoUp - rho[X])/rho[X]
                  - beta[X]*psi[X]*phiX;
                emit(iP(X), iP(Up), dUp);
                emit(iP(X), iP(X), dX);
            }
        }
        forAll(mesh.boundary(), patchi)
        {
            const labelUList& fc = mesh.boundary()[patchi].faceCells();
            const scalarField& rhob = rho.boundaryField()[patchi];
            forAll(fc, i)
            {
                const label X = fc[i];
                const scalar c = beta[X]*(rhob[i] - rho[X]);
                if (c != 0)
                {
                    addFlux(iP(X), cellFace{patchi, i}, c);
                    const scalar phiX = phiRel.boundaryField()[patchi][i];
                    emit
                    (
                        iP(X), iP(X),
                        -beta[X]*psi[X]*phiX*(rhob[i] - rho[X])/rho[X]
                      - beta[X]*psi[X]*phiX
                    );
                }
            }
        }
    }
    deferred = false;

    {
        const scalarField& cd = compressibility.diag();
        const scalarField& cs = compressibility.source();
        for (label celli = 0; celli < nCells; ++celli)
        {
            T.emplace_back(iP(celli), iP(celli), cd[celli]);
            rhs[iP(celli)] += cs[celli];
        }
        if (compressibility.hasUpper())
        {
            const scalarField& cu = compressibility.upper();
            const scalarField& cl =
                compressibility.hasLower()
              ? compressibility.lower()
              : compressibility.upper();
            for (label facei = 0; facei < nInt; ++facei)
            {
                T.emplace_back(iP(own[facei]), iP(nei[facei]), cu[facei]);
                T.emplace_back(iP(nei[facei]), iP(own[facei]), cl[facei]);
            }
        }
    }

    // Assemble; with refactorise equilibrate the rows (momentum rows scale
    // with mu V/dx^2, continuity rows with |Sf|) and factorise.  Without,
    // the factors of an earlier outer iteration of the step precondition
    // the new system: x = x0 + LU^-1 S (b - A x0), twice (exact with
    // fresh factors, iterative refinement of the round-off; with older
    // ones a stationary iteration whose rate is the change of A, which
    // within a step is the viscosity, density and vent switches only)
    const label n = nCells*nb;
    impl::matrix A(n, n);
    A.setFromTriplets(T.begin(), T.end());
    T.clear();
    T.shrink_to_fit();
    A.makeCompressed();

    if (refactorise || impl_->nnz < 0)
    {
        Eigen::VectorXd& rowScale = impl_->rowScale;
        rowScale = Eigen::VectorXd::Zero(n);
        for (int j = 0; j < A.outerSize(); ++j)
        {
            for (impl::matrix::InnerIterator it(A, j); it; ++it)
            {
                rowScale[it.row()] =
                    std::max(rowScale[it.row()], std::abs(it.value()));
            }
        }
        for (label i = 0; i < n; ++i)
        {
            rowScale[i] = rowScale[i] > 0 ? 1/rowScale[i] : 1;
        }
        impl::matrix SA(rowScale.asDiagonal()*A);
        SA.makeCompressed();

        if (impl_->nnz != SA.nonZeros())
        {
            impl_->lu.analyzePattern(SA);
            impl_->nnz = SA.nonZeros();
        }
        impl_->lu.factorize(SA);
        if (impl_->lu.info() != Eigen::Success)
        {
            FatalErrorInFunction
                << "The block-coupled u-p matrix (" << n << " unknowns) is"
                << " singular: " << impl_->lu.lastErrorMessage().c_str()
                << exit(FatalError);
        }
    }

    Eigen::VectorXd x(x0);
    for (int sweep = 0; sweep < 2; ++sweep)
    {
        const Eigen::VectorXd r(impl_->rowScale.asDiagonal()*(rhs - A*x));
        x += impl_->lu.solve(r);
    }

    if (debug)
    {
        Info<< "coupledUpSolver: " << n << " unknowns, " << A.nonZeros()
            << " non-zeros, relative residual "
            << (rhs - A*x).norm()/max(rhs.norm(), VSMALL)
            << (refactorise ? " (factorised)" : "") << endl;
    }

    // The solution into the fields
    for (label celli = 0; celli < nCells; ++celli)
    {
        forAll(cmpts_, k)
        {
            U[celli][cmpts_[k]] = x[iU(celli, k)];
        }
        p[celli] = x[iP(celli)];
    }
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();

    // The face flux of the continuity equation just solved
    tmp<surfaceScalarField> tphi
    (
        new surfaceScalarField
        (
            IOobject("phiCoupled", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(dimVolume/dimTime, Zero)
        )
    );
    surfaceScalarField& phi = tphi.ref();

    surfaceScalarField s
    (
        IOobject("snGradMagSf", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(p.dimensions()*dimArea/dimLength, Zero)
    );
    for (label facei = 0; facei < nInt; ++facei)
    {
        s[facei] =
            magSf[facei]*dc[facei]*(p[nei[facei]] - p[own[facei]])
          + corr[facei];
    }
    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        scalarField& sb = s.boundaryFieldRef()[patchi];
        forAll(fc, i)
        {
            sb[i] =
                magSf.boundaryField()[patchi][i]
               *(gIC[patchi][i]*p[fc[i]] + gBC[patchi][i]);
        }
    }

    // ... with the correction of the new p where it was linearised (the
    // reconstructed gradient in implicit, the Rhie-Chow term in flux and
    // implicit; Gauss linear and corrected: the linearisation is exact)
    surfaceScalarField sNew(s);
    if (corrP)
    {
        const surfaceScalarField snGradpNew(fvc::snGrad(p));
        for (label facei = 0; facei < nInt; ++facei)
        {
            sNew[facei] = magSf[facei]*snGradpNew[facei];
        }
    }
    const volVectorField Gp
    (
        formFlow::reconstruct
        (
            ((corrP && nonOrth_ == "implicit") ? sNew : s)/Af
        )
    );

    for (label facei = 0; facei < nInt; ++facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        phi[facei] =
            (
                w[facei]*(U[P] + Gp[P]) + (1 - w[facei])*(U[N] + Gp[N])
            ) & Sf[facei];
        phi[facei] -= sNew[facei]/Af[facei];
    }
    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        const vectorField& Sfb = Sf.boundaryField()[patchi];
        const fvPatchVectorField& Ub = U.boundaryField()[patchi];
        scalarField& phib = phi.boundaryFieldRef()[patchi];
        const patchFlux kind = fluxKind(patchi, Ub);
        if (kind == patchFlux::none)
        {
            phib = 0;
            continue;
        }
        forAll(fc, i)
        {
            phib[i] =
                kind == patchFlux::fixed
              ? (Ub[i] & Sfb[i])
              : ((U[fc[i]] + Gp[fc[i]]) & faceSf(patchi, i, Sfb[i]));
            phib[i] -=
                s.boundaryField()[patchi][i]/Af.boundaryField()[patchi][i];
        }
    }

    return tphi;
}


// ************************************************************************* //
