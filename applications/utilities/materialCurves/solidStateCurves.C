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
    materialCurves section of the solid state.

    system/materialCurvesDict, sub-dictionary solidState (all optional):
    \verbatim
    stretchMin    0.9;     // [-] > 0
    stretchMax    1.1;     // [-] > stretchMin
    points        41;      // stretches, linearly spaced
    Fmolten       (1 0 0 0 1 0 0 0 1);  // [-] solid reference, det > 0
    X             (-0.5 0 0.3 1 1.5);   // [-] crystallinities of the blend
    sigmaMolten   (-1e6 2e5 0 -1e6 0 -1e6);  // [Pa] molten stress of the
                                             // blend (xx xy xz yy yz zz)
    \endverbatim

    Writes
    - solidState.csv with the columns
      stretch,S11,sigma11,S22,sigma22,S33,sigma33,objectivityError:
      uniaxial strain along the global x, y and z axes in turn, applied
      after the solid's reference configuration, F = diag(l, 1, 1) Fmolten,
      diag(1, l, 1) Fmolten, diag(1, 1, l) Fmolten (Fmolten = I by default,
      so that F = diag(l, 1, 1), ...); S11 [Pa] and sigma11 [Pa] are the xx
      components of the second Piola-Kirchhoff and Cauchy stresses for the
      stretch along x, S22 and sigma22 the yy components for the stretch
      along y, and so on;
    - solidStateBlend.csv with the columns X,component,solid,molten,blend:
      for each X the six components (0..5: xx xy xz yy yz zz) of the solid
      stress at the largest stretch along x, of sigmaMolten and of
      blend(X, solid, molten) [Pa].

    objectivityError [-] is, over the three stretches of the row and three
    rigid rotations Q superposed after the deformation, the largest of

    \verbatim
        |sigma(Q F, Fmolten)   - Q sigma(F, Fmolten) Q^T| / sigmaScale
        |sigma(Q F, Q Fmolten) - Q sigma(F, Fmolten) Q^T| / sigmaScale
    \endverbatim

    (Frobenius norms), sigmaScale the largest |sigma| of the table (1 if
    all stresses are zero): relative to the stress of the row itself the
    error would be ill-defined near the stress-free state.  The first
    keeps the past (molten) configuration fixed while the current one
    rotates, the second rotates the whole history; an objective law
    satisfies both.

    The log also gives maxWaveModulus [Pa] (15 significant digits).

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "solidStateModel.H"
#include "coefficients.H"
#include "OFstream.H"
#include "transform.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::writeSolidState
(
    const solidStateModel& model,
    const dictionary& dict,
    const fileName& outputDir
)
{
    Info<< "solidState curves (" << model.type() << ")" << endl;

    const scalar lMin = formFlow::readPositiveCoeff(dict, "stretchMin", 0.9);
    const scalar lMax = formFlow::readPositiveCoeff(dict, "stretchMax", 1.1);
    formFlow::checkAbove(dict, "stretchMax", lMax, "stretchMin", lMin);
    const label nPoints = formFlow::readCount(dict, "points", 41, 2);

    const tensor Fmolten
    (
        formFlow::readEntry<tensor>(dict, "Fmolten", tensor::I)
    );
    if (!(det(Fmolten) > 0))
    {
        formFlow::badCoeff
        (
            dict,
            "Fmolten",
            "must have a positive determinant, found "
          + Foam::name(det(Fmolten))
        );
    }

    const scalarList Xs
    (
        formFlow::readEntry
        (
            dict,
            "X",
            scalarList({-0.5, 0, 0.3, 1, 1.5})
        )
    );

    const symmTensor sigmaMolten
    (
        formFlow::readEntry
        (
            dict,
            "sigmaMolten",
            symmTensor(-1e6, 2e5, 0, -1e6, 0, -1e6)
        )
    );

    Info<< "    maxWaveModulus "
        << word::printf("%.15g", model.maxWaveModulus()).c_str() << " Pa"
        << endl;

    // Rigid rotations superposed after the deformation
    const tensor Q[3] =
    {
        Ra(vector(1, 2, 3)/Foam::sqrt(14.0), 0.7),
        Ra(vector(0, 0, 1), 0.5*constant::mathematical::pi),
        Ra(vector(1, -1, 0.5)/1.5, 2.3)
    };

    // Uniaxial strain along x, y and z
    {
        auto stretch = [=](const label i)
        {
            return
                (i == nPoints - 1)
              ? lMax
              : lMin + (lMax - lMin)*i/(nPoints - 1);
        };

        // F = Fs Fmolten, Fs the uniaxial stretch l along axis k
        auto deformation = [&Fmolten](const scalar l, const direction k)
        {
            tensor Fs(tensor::I);
            Fs.component(4*k) = l;
            return tensor(Fs & Fmolten);
        };

        // The stress scale of the table: the largest |sigma|
        scalar sigmaScale = 0;
        for (label i = 0; i < nPoints; ++i)
        {
            for (direction k = 0; k < 3; ++k)
            {
                sigmaScale = max
                (
                    sigmaScale,
                    mag(model.sigma(deformation(stretch(i), k), Fmolten))
                );
            }
        }

        const fileName file(outputDir/"solidState.csv");
        OFstream os(file);
        os.precision(15);

        os  << "stretch,S11,sigma11,S22,sigma22,S33,sigma33,objectivityError"
            << nl;

        for (label i = 0; i < nPoints; ++i)
        {
            const scalar l = stretch(i);

            os  << l;

            scalar objectivityError = 0;

            for (direction k = 0; k < 3; ++k)
            {
                const tensor F(deformation(l, k));

                const symmTensor E
                (
                    0.5*(symm(F.T() & F) - symm(Fmolten.T() & Fmolten))
                );
                const symmTensor S(model.S(E));
                const symmTensor sigma(model.sigma(F, Fmolten));

                // Diagonal component k of a symmTensor: xx, yy, zz
                const direction kk = (k == 0) ? 0 : (k == 1 ? 3 : 5);

                os  << ',' << S.component(kk) << ',' << sigma.component(kk);

                for (const tensor& q : Q)
                {
                    const symmTensor rotated(transform(q, sigma));

                    objectivityError = max
                    (
                        objectivityError,
                        max
                        (
                            mag(model.sigma(q & F, Fmolten) - rotated),
                            mag(model.sigma(q & F, q & Fmolten) - rotated)
                        )
                    );
                }
            }

            if (sigmaScale > 0)
            {
                objectivityError /= sigmaScale;
            }

            os  << ',' << objectivityError << nl;
        }

        Info<< "    Wrote " << file << endl;
    }

    // Blend of the solid stress at the largest stretch with sigmaMolten
    {
        const fileName file(outputDir/"solidStateBlend.csv");
        OFstream os(file);
        os.precision(15);

        os  << "X,component,solid,molten,blend" << nl;

        tensor Fs(tensor::I);
        Fs.xx() = lMax;
        const symmTensor solid(model.sigma(Fs & Fmolten, Fmolten));

        for (const scalar X : Xs)
        {
            const symmTensor blend
            (
                solidStateModel::blend(X, solid, sigmaMolten)
            );

            for (direction c = 0; c < symmTensor::nComponents; ++c)
            {
                os  << X << ',' << label(c) << ',' << solid.component(c)
                    << ',' << sigmaMolten.component(c) << ','
                    << blend.component(c) << nl;
            }
        }

        Info<< "    Wrote " << file << endl;
    }
}


// ************************************************************************* //
