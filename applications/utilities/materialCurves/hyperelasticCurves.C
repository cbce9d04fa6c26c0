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
    materialCurves section of the hyperelastic sheet law.

    system/materialCurvesDict, sub-dictionary hyperelastic (all optional):
    \verbatim
    stretchMax    5;       // [-] > 0, the curves run from stretch 1
    points        81;      // stretches, linearly spaced
    states        ((1.5 1.2) (2 0.8) (1.3 1.3) (1 1) (3 0.5) (0.8 0.9));
                           // in-plane principal stretches (l1 l2) [-]
    angles        (0 0.3 1.1 1.5707963267949 2.5);
                           // angle of the first principal axis [rad]
    \endverbatim

    Writes
    - hyperelastic.csv with the columns
      stretch,uniaxial,equibiaxial,planar,W_equibiaxial: the Cauchy stress
      sigma1 [Pa] of the incompressible membrane in plane stress in
      uniaxial tension (l1 = l, l2 = l^-1/2), equibiaxial tension
      (l1 = l2 = l) and planar tension (pure shear, l1 = l, l2 = 1), and
      the strain energy W(l, l) [J/m^3] of the equibiaxial state;
    - hyperelasticStates.csv with the columns
      l1,l2,angle,Cxx,Cxy,Cyy,Sxx,Sxy,Syy,sigma1,sigma2,W,tangentModulus:
      for every state and angle, the in-plane right Cauchy-Green tensor
      C = R diag(l1^2, l2^2) R^T (R the rotation by angle), the second
      Piola-Kirchhoff stress secondPK(C) [Pa], principalCauchy(l1, l2)
      [Pa], W(l1, l2) [J/m^3] and tangentModulus(l1, l2) [Pa].

    The log also gives shearModulus [Pa] and the tangentModulus at rest
    [Pa] (4 shearModulus for every law), to 15 significant digits.

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "hyperelasticLaw.H"
#include "coefficients.H"
#include "OFstream.H"
#include "vector2D.H"
#include "List.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::writeHyperelastic
(
    const hyperelasticLaw& model,
    const dictionary& dict,
    const fileName& outputDir
)
{
    Info<< "hyperelastic curves (" << model.type() << ")" << endl;

    const scalar lMax = formFlow::readPositiveCoeff(dict, "stretchMax", 5);
    const label nPoints = formFlow::readCount(dict, "points", 81, 2);

    const List<vector2D> states
    (
        formFlow::readEntry
        (
            dict,
            "states",
            List<vector2D>
            ({
                vector2D(1.5, 1.2),
                vector2D(2, 0.8),
                vector2D(1.3, 1.3),
                vector2D(1, 1),
                vector2D(3, 0.5),
                vector2D(0.8, 0.9)
            })
        )
    );

    const scalarList angles
    (
        formFlow::readEntry
        (
            dict,
            "angles",
            scalarList({0, 0.3, 1.1, 1.5707963267949, 2.5})
        )
    );

    Info<< "    shearModulus "
        << word::printf("%.15g", model.shearModulus()).c_str() << " Pa" << nl
        << "    tangentModulus at rest "
        << word::printf("%.15g", model.tangentModulus(1, 1)).c_str()
        << " Pa" << endl;

    forAll(states, i)
    {
        if (!(states[i].x() > 0 && states[i].y() > 0))
        {
            formFlow::badCoeff
            (
                dict,
                "states",
                "stretches must be > 0, found " + Foam::name(states[i])
            );
        }
    }

    // Homogeneous states: uniaxial, equibiaxial, planar
    {
        const fileName file(outputDir/"hyperelastic.csv");
        OFstream os(file);
        os.precision(15);

        os  << "stretch,uniaxial,equibiaxial,planar,W_equibiaxial" << nl;

        for (label i = 0; i < nPoints; ++i)
        {
            const scalar l =
                (i == nPoints - 1) ? lMax : 1 + (lMax - 1)*i/(nPoints - 1);

            scalar uniaxial = 0, equibiaxial = 0, planar = 0, sigma2 = 0;

            model.principalCauchy(l, 1/Foam::sqrt(l), uniaxial, sigma2);
            model.principalCauchy(l, l, equibiaxial, sigma2);
            model.principalCauchy(l, 1, planar, sigma2);

            os  << l << ',' << uniaxial << ',' << equibiaxial << ','
                << planar << ',' << model.W(l, l) << nl;
        }

        Info<< "    Wrote " << file << endl;
    }

    // General in-plane states in rotated axes
    {
        const fileName file(outputDir/"hyperelasticStates.csv");
        OFstream os(file);
        os.precision(15);

        os  << "l1,l2,angle,Cxx,Cxy,Cyy,Sxx,Sxy,Syy,sigma1,sigma2,W,"
            << "tangentModulus" << nl;

        for (const vector2D& state : states)
        {
            const scalar l1 = state.x();
            const scalar l2 = state.y();

            scalar sigma1 = 0, sigma2 = 0;
            model.principalCauchy(l1, l2, sigma1, sigma2);

            for (const scalar angle : angles)
            {
                const scalar c = Foam::cos(angle);
                const scalar s = Foam::sin(angle);
                const scalar c1 = sqr(l1);
                const scalar c2 = sqr(l2);

                const symmTensor2D C
                (
                    c1*c*c + c2*s*s,
                    (c1 - c2)*c*s,
                    c1*s*s + c2*c*c
                );
                const symmTensor2D S(model.secondPK(C));

                os  << l1 << ',' << l2 << ',' << angle << ','
                    << C.xx() << ',' << C.xy() << ',' << C.yy() << ','
                    << S.xx() << ',' << S.xy() << ',' << S.yy() << ','
                    << sigma1 << ',' << sigma2 << ',' << model.W(l1, l2)
                    << ',' << model.tangentModulus(l1, l2) << nl;
            }
        }

        Info<< "    Wrote " << file << endl;
    }
}


// ************************************************************************* //
