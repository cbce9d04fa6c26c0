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

#include "sheetHeat.H"
#include "membraneSheet.H"
#include "thermalProperties.H"
#include "crystallisationModel.H"
#include "coefficients.H"
#include "keywordCheck.H"
#include "sheetState.H"
#include "faCFD.H"
#include "physicoChemicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetHeat::sheetHeat
(
    const dictionary& dict,
    const thermalProperties& thermal,
    const crystallisationModel* crystallisation,
    const scalar rho,
    const areaScalarField& T
)
:
    thermal_(thermal),
    crystallisation_(crystallisation),
    rho_(rho),
    nLayers_(dict.lookupOrDefault<label>("nLayers", 1)),
    deltaT_(formFlow::readNonNegativeCoeff(dict, "deltaT", 0)),
    hConvection_(formFlow::readNonNegativeCoeff(dict, "hConvection", 0)),
    Tair_(formFlow::readPositiveCoeff(dict, "Tair", 293.15)),
    radiation_(dict.lookupOrDefault<bool>("radiation", false)),
    inPlane_(dict.lookupOrDefault<bool>("inPlaneConduction", false)),
    pending_(0),
    T_(nLayers_*T.size()),
    theta_(nLayers_*T.size(), 0),
    meanX_(),
    meanXValid_(false),
    Tplus_(T.primitiveField()),
    Tminus_(T.primitiveField())
{
    // An unknown entry of heat (a typo: Tiar) is an error; crystallisation
    // is read by membraneFormingFoam, which passes the model
    formFlow::keywordCheck::check
    (
        dict,
        {
            "nLayers", "deltaT", "hConvection", "Tair", "radiation",
            "inPlaneConduction", "crystallisation"
        }
    );

    Info<< "Heat on the sheet: nLayers " << nLayers_
        << ", radiation " << radiation_
        << ", inPlaneConduction " << inPlane_
        << ", crystallisation " << (crystallisation_ != nullptr) << endl;

    if (nLayers_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry nLayers must be >= 1, found " << nLayers_
            << exit(FatalIOError);
    }

    const scalarField& T0 = T.primitiveField();
    forAll(T0, facei)
    {
        if (!(T0[facei] > 0))
        {
            FatalErrorInFunction
                << "Non-positive temperature " << T0[facei] << " K on face "
                << facei << " of field " << T.name() << " (file "
                << T.objectPath() << ")" << exit(FatalError);
        }
        for (label j = 0; j < nLayers_; ++j)
        {
            T_[facei*nLayers_ + j] = T0[facei];
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sheetHeat::step
(
    const scalar dt,
    membraneSheet& sheet,
    faMesh& aMesh,
    areaScalarField& T
)
{
    const label N = nLayers_;
    const label nFaces = Tplus_.size();
    const scalarField h(sheet.faceThickness());

    // The density rho0/J at the current volume ratio J of each face, so
    // that the heat capacity per area rho h is that of the constant mass
    const scalarField& Jv = sheet.faceVolumeRatio();

    scalarField fP, hP, TP, fM, hM, TM;
    sheet.faceContactHeat(fP, hP, TP, fM, hM, TM);

    const scalar sigmaSB = constant::physicoChemical::sigma.value();
    const scalar eps = thermal_.emissivity();

    scalarList a(N), b(N), c(N), d(N), Told(N);

    // Through the thickness
    for (label facei = 0; facei < nFaces; ++facei)
    {
        scalar* Tf = &T_[facei*N];

        scalar Tmean = 0;
        for (label j = 0; j < N; ++j)
        {
            Told[j] = Tf[j];
            Tmean += Tf[j]/N;
        }

        const scalar dz = h[facei]/N;
        const scalar k = thermal_.kappaThickness(Tmean);
        const scalar Cp = thermal_.Cp(Tmean);
        const scalar C = (rho_/Jv[facei])*Cp*dz/dt;
        const scalar G = k/dz;

        // Side coefficients: contact, convection and radiation in series
        // with the half layer next to the surface
        auto side =
            [&](const scalar f, const scalar hc, const scalar Tc,
                const scalar Ts, scalar& U, scalar& Tenv)
            {
                const scalar hRad =
                    radiation_
                  ? eps*sigmaSB*(sqr(Ts) + sqr(Tair_))*(Ts + Tair_)
                  : 0;
                const scalar hAir = (1 - f)*(hConvection_ + hRad);
                const scalar hTot = hc + hAir;
                Tenv = hTot > 0 ? (hc*Tc + hAir*Tair_)/hTot : Tair_;
                U = hTot/(1 + hTot*0.5*dz/k);
            };

        scalar Up, TenvP, Um, TenvM;
        side(fP[facei], hP[facei], TP[facei], Tplus_[facei], Up, TenvP);
        side(fM[facei], hM[facei], TM[facei], Tminus_[facei], Um, TenvM);

        for (label j = 0; j < N; ++j)
        {
            a[j] = (j > 0 ? -G : 0);
            c[j] = (j < N - 1 ? -G : 0);
            b[j] = C - a[j] - c[j];
            d[j] = C*Told[j];
        }
        b[0] += Up;
        d[0] += Up*TenvP;
        b[N - 1] += Um;
        d[N - 1] += Um*TenvM;

        // Thomas algorithm
        for (label j = 1; j < N; ++j)
        {
            const scalar m = a[j]/b[j - 1];
            b[j] -= m*c[j - 1];
            d[j] -= m*d[j - 1];
        }
        Tf[N - 1] = d[N - 1]/b[N - 1];
        for (label j = N - 2; j >= 0; --j)
        {
            Tf[j] = (d[j] - c[j]*Tf[j + 1])/b[j];
        }

        // Crystallisation and latent heat, per layer
        if (crystallisation_)
        {
            const crystallisationModel& cm = *crystallisation_;
            for (label j = 0; j < N; ++j)
            {
                scalar& th = theta_[facei*N + j];
                const scalar coolingRate = (Told[j] - Tf[j])/dt;
                const scalar X0 = cm.X(th);
                th += cm.thetaIncrement(Told[j], Tf[j], dt, coolingRate);
                Tf[j] += cm.dH()*(cm.X(th) - X0)/Cp;
            }
        }

        // Surface temperatures from the fluxes through the half layers
        Tplus_[facei] = Tf[0] + Up*(TenvP - Tf[0])*0.5*dz/k;
        Tminus_[facei] = Tf[N - 1] + Um*(TenvM - Tf[N - 1])*0.5*dz/k;
    }

    // In-plane conduction of the mean temperature on the deformed sheet
    if (inPlane_)
    {
        sheet.moveMesh(aMesh);

        scalarField& Ti = T.primitiveFieldRef();
        for (label facei = 0; facei < nFaces; ++facei)
        {
            scalar Tmean = 0;
            for (label j = 0; j < N; ++j)
            {
                Tmean += T_[facei*N + j]/N;
            }
            Ti[facei] = Tmean;
        }
        T.correctBoundaryConditions();

        areaScalarField kh
        (
            IOobject
            (
                "sheetHeat:kh",
                T.time().timeName(),
                T.db(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            aMesh,
            dimensionedScalar("zero", dimPower/dimTemperature, Zero)
        );
        scalarField& khi = kh.primitiveFieldRef();
        forAll(khi, facei)
        {
            khi[facei] = thermal_.kappa(Ti[facei])*h[facei];
        }
        forAll(kh.boundaryField(), patchi)
        {
            kh.boundaryFieldRef()[patchi] =
                kh.boundaryField()[patchi].patchInternalField();
        }

        const scalarField lap(fac::laplacian(kh, T)().primitiveField());

        for (label facei = 0; facei < nFaces; ++facei)
        {
            const scalar dT =
                dt*lap[facei]
               /((rho_/Jv[facei])*thermal_.Cp(Ti[facei])*h[facei]);
            for (label j = 0; j < N; ++j)
            {
                T_[facei*N + j] += dT;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetHeat::advance
(
    const scalar dt,
    membraneSheet& sheet,
    faMesh& aMesh,
    areaScalarField& T
)
{
    pending_ += dt;
    if (pending_ >= deltaT_*(1 - SMALL))
    {
        meanXValid_ = false;
        step(pending_, sheet, aMesh, T);
        pending_ = 0;
    }
}


Foam::tmp<Foam::scalarField> Foam::sheetHeat::meanT() const
{
    const label N = nLayers_;
    tmp<scalarField> tT(new scalarField(Tplus_.size(), 0));
    scalarField& T = tT.ref();
    forAll(T, facei)
    {
        for (label j = 0; j < N; ++j)
        {
            T[facei] += T_[facei*N + j]/N;
        }
    }
    return tT;
}


Foam::tmp<Foam::scalarField> Foam::sheetHeat::meanX() const
{
    // theta only changes in a heat step: cached until the next one
    if (meanXValid_)
    {
        return tmp<scalarField>(new scalarField(meanX_));
    }

    const label N = nLayers_;
    tmp<scalarField> tX(new scalarField(Tplus_.size(), 0));
    if (crystallisation_)
    {
        scalarField& X = tX.ref();
        forAll(X, facei)
        {
            for (label j = 0; j < N; ++j)
            {
                X[facei] += crystallisation_->X(theta_[facei*N + j])/N;
            }
        }
    }
    meanX_ = tX();
    meanXValid_ = true;
    return tX;
}


Foam::tmp<Foam::scalarField> Foam::sheetHeat::layerX() const
{
    tmp<scalarField> tX(new scalarField(T_.size(), 0));
    if (crystallisation_)
    {
        scalarField& X = tX.ref();
        forAll(X, k)
        {
            X[k] = crystallisation_->X(theta_[k]);
        }
    }
    return tX;
}


Foam::tmp<Foam::scalarField> Foam::sheetHeat::meanTheta() const
{
    const label N = nLayers_;
    tmp<scalarField> ttheta(new scalarField(Tplus_.size(), 0));
    scalarField& theta = ttheta.ref();
    forAll(theta, facei)
    {
        for (label j = 0; j < N; ++j)
        {
            theta[facei] += theta_[facei*N + j]/N;
        }
    }
    return ttheta;
}


Foam::List<Foam::scalarField> Foam::sheetHeat::thicknessProfile
(
    const label nPoints
) const
{
    const label N = nLayers_;
    const label nFaces = Tplus_.size();

    List<scalarField> profile(max(nPoints, 2), scalarField(nFaces));

    // Layer j is centred at s = (j + 1/2)/N from the +n surface; with
    // z = 1 - s measured from the -n surface, knots at z = 0, the N layer
    // centres (in increasing z: j = N-1 .. 0), and z = 1.
    forAll(profile, k)
    {
        const scalar z = scalar(k)/(profile.size() - 1);

        forAll(profile[k], facei)
        {
            const scalar* Tf = &T_[facei*N];

            // Position in the layer-centre index space: c = N z - 1/2,
            // layer centre j sits at c = N - 1 - j
            const scalar c = N*z - 0.5;

            scalar T;
            if (c <= 0)
            {
                // Between the -n surface (c = -1/2) and layer N - 1
                T =
                    Tminus_[facei]
                  + (c + 0.5)/0.5*(Tf[N - 1] - Tminus_[facei]);
            }
            else if (c >= N - 1)
            {
                // Between layer 0 and the +n surface (c = N - 1/2)
                T = Tf[0] + (c - (N - 1))/0.5*(Tplus_[facei] - Tf[0]);
            }
            else
            {
                const label i = label(c);
                const scalar w = c - i;
                T = (1 - w)*Tf[N - 1 - i] + w*Tf[N - 2 - i];
            }
            profile[k][facei] = T;
        }
    }

    return profile;
}


void Foam::sheetHeat::updateFields
(
    areaScalarField& T,
    areaScalarField& Tplus,
    areaScalarField& Tminus,
    areaScalarField& X
) const
{
    const label N = nLayers_;
    scalarField& Ti = T.primitiveFieldRef();
    scalarField& Xi = X.primitiveFieldRef();

    forAll(Ti, facei)
    {
        scalar Tmean = 0;
        scalar Xmean = 0;
        for (label j = 0; j < N; ++j)
        {
            Tmean += T_[facei*N + j]/N;
            if (crystallisation_)
            {
                Xmean += crystallisation_->X(theta_[facei*N + j])/N;
            }
        }
        Ti[facei] = Tmean;
        Xi[facei] = Xmean;
    }

    Tplus.primitiveFieldRef() = Tplus_;
    Tminus.primitiveFieldRef() = Tminus_;

    T.correctBoundaryConditions();
    Tplus.correctBoundaryConditions();
    Tminus.correctBoundaryConditions();
    X.correctBoundaryConditions();
}


void Foam::sheetHeat::writeState(Ostream& os) const
{
    os.writeEntry("heatPending", pending_);
    os.writeEntry("heatLayerT", T_);
    os.writeEntry("heatTheta", theta_);
    os.writeEntry("heatTplus", Tplus_);
    os.writeEntry("heatTminus", Tminus_);
}


void Foam::sheetHeat::readState(const dictionary& state)
{
    pending_ = sheetState::get<scalar>(state, "heatPending");
    meanXValid_ = false;
    const scalarField T(sheetState::get<scalarField>(state, "heatLayerT"));
    const scalarField theta(sheetState::get<scalarField>(state, "heatTheta"));
    if (T.size() != T_.size() || theta.size() != theta_.size())
    {
        FatalIOErrorInFunction(state)
            << "The restart state has " << T.size() << " layer values, "
            << "this sheet " << T_.size() << " (nLayers changed?)"
            << exit(FatalIOError);
    }
    T_ = T;
    theta_ = theta;
    Tplus_ = sheetState::get<scalarField>(state, "heatTplus");
    Tminus_ = sheetState::get<scalarField>(state, "heatTminus");
}


// ************************************************************************* //
