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

Description
    materialCurves section of the fibreOrientation family:
    - fibreShear.csv (t,Axx,Axy,Axz,Ayy,Ayz,Azz,trA,minEigen): A(t) of a
      material point integrated with the model's advance() in simple shear
      u = (shearRate y, 0, 0), or in any homogeneous flow of constant
      velocity gradient L (L_ij = du_i/dx_j, 1/s);
    - closureStates.csv (state,A1111,A1122,A1133,A2222,A2233,A3333,A1212,
      A1112): components of A4 given by the model's closure for the states
      0 isotropic I/3, 1 planar isotropic diag(1/2, 1/2, 0),
      2 unidirectional diag(1, 0, 0) and 3 the general realisable state
      (0.5 0.15 0.05 0.3 -0.04 0.2); only for an active model.

    materialCurvesDict entries (sub-dictionary fibreOrientation), all
    optional:
    \verbatim
    fibreOrientation
    {
        shearRate   1;          // 1/s
        // velocityGradient (0 1 0 0 0 0 0 0 0);  // L instead of shearRate
        duration    20;         // s, default 20/gammaDot
        steps       2000;       // time steps
        A0          (0.5 0.5 0 0.5 0 0);  // fibre at 45 deg in x-y
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "fibreOrientationModel.H"
#include "coefficients.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Write one row of fibreShear.csv
void writeShearRow(OFstream& os, const scalar t, const symmTensor& A)
{
    os  << t << ','
        << A.xx() << ',' << A.xy() << ',' << A.xz() << ','
        << A.yy() << ',' << A.yz() << ',' << A.zz() << ','
        << tr(A) << ','
        << fibreOrientationModel::principalValues(A).x() << nl;
}


//- Write fibreShear.csv
void writeShear
(
    const fibreOrientationModel& model,
    const dictionary& dict,
    const fileName& outputDir
)
{
    tensor L(Zero);
    scalar gammaDot = 0;

    if (dict.found("velocityGradient"))
    {
        if (dict.found("shearRate"))
        {
            formFlow::badCoeff
            (
                dict,
                "velocityGradient",
                "give either 'shearRate' or 'velocityGradient', not both"
            );
        }
        L = dict.get<tensor>("velocityGradient");
        gammaDot = fibreOrientationModel::shearRate(L);
        formFlow::echoEntry("velocityGradient", L, false);
    }
    else
    {
        gammaDot = formFlow::readPositiveCoeff(dict, "shearRate", 1);
        L.xy() = gammaDot;
    }

    const scalar duration = formFlow::readPositiveCoeff
    (
        dict,
        "duration",
        gammaDot > VSMALL ? 20/gammaDot : 20
    );

    const label steps = formFlow::readCount(dict, "steps", 2000, 1);

    const symmTensor A0
    (
        formFlow::readEntry
        (
            dict,
            "A0",
            symmTensor(0.5, 0.5, 0, 0.5, 0, 0)
        )
    );
    const string defect(fibreOrientationModel::orientationDefect(A0));
    if (!defect.empty())
    {
        formFlow::badCoeff
        (
            dict,
            "A0",
            "not an orientation tensor (needs tr(A0) = 1 and no negative"
            " eigenvalue): " + defect
        );
    }

    const scalar deltaT = duration/steps;

    OFstream os(outputDir/"fibreShear.csv");
    os.precision(15);
    os  << "t,Axx,Axy,Axz,Ayy,Ayz,Azz,trA,minEigen" << nl;

    symmTensor A(A0);
    writeShearRow(os, 0, A);

    for (label i = 1; i <= steps; ++i)
    {
        A = model.advance(A, L, deltaT);
        writeShearRow(os, i*deltaT, A);
    }

    Info<< "    Wrote " << os.name() << " (" << steps << " steps of "
        << deltaT << " s)" << endl;
}


//- Write closureStates.csv
void writeClosureStates
(
    const orientationClosure& closure,
    const fileName& outputDir
)
{
    const symmTensor states[4] =
    {
        symmTensor::I/3,
        symmTensor(0.5, 0, 0, 0.5, 0, 0),
        symmTensor(1, 0, 0, 0, 0, 0),
        symmTensor(0.5, 0.15, 0.05, 0.3, -0.04, 0.2)
    };

    // Unit tensors picking A4_ij11, A4_ij22, A4_ij33 and A4_ij12
    const symmTensor D11(1, 0, 0, 0, 0, 0);
    const symmTensor D22(0, 0, 0, 1, 0, 0);
    const symmTensor D33(0, 0, 0, 0, 0, 1);
    const symmTensor D12(0, 0.5, 0, 0, 0, 0);

    OFstream os(outputDir/"closureStates.csv");
    os.precision(15);
    os  << "state,A1111,A1122,A1133,A2222,A2233,A3333,A1212,A1112" << nl;

    for (label state = 0; state < 4; ++state)
    {
        const symmTensor& A = states[state];

        const symmTensor c11(closure.contract(A, D11));
        const symmTensor c22(closure.contract(A, D22));
        const symmTensor c33(closure.contract(A, D33));
        const symmTensor c12(closure.contract(A, D12));

        os  << state << ','
            << c11.xx() << ',' << c22.xx() << ',' << c33.xx() << ','
            << c22.yy() << ',' << c33.yy() << ',' << c33.zz() << ','
            << c12.xy() << ',' << c12.xx() << nl;
    }

    Info<< "    Wrote " << os.name() << " (closure " << closure.type()
        << ")" << endl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::writeFibreOrientation
(
    const fibreOrientationModel& model,
    const dictionary& dict,
    const fileName& outputDir
)
{
    Info<< "Fibre orientation curves" << endl;

    writeShear(model, dict, outputDir);

    if (model.active())
    {
        writeClosureStates(model.closure(), outputDir);
    }
    else
    {
        Info<< "    No closure (inactive model): closureStates.csv skipped"
            << endl;
    }

    Info<< endl;
}


// ************************************************************************* //
