/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

// Fibre orientation: every fibreDeltaT, the velocity gradient of each face
// from its deformation gradients F0 (last update) and F1 (now), by the
// Cayley (mid-point) form L = (F1 - F0) [(F1 + F0)/2]^-1/dt, exact for
// the increment F1 F0^-1 = (I + L dt/2)(I - L dt/2)^-1
if (APtr.valid())
{
    fibrePending += dt;

    if (fibrePending >= fibreDeltaT*(1 - SMALL))
    {
        const tensorField F1(sheet.faceDeformationGradients());
        symmTensorField& Ai = APtr().primitiveFieldRef();

        forAll(Ai, facei)
        {
            const tensor L =
                ((F1[facei] - FOld[facei]) & inv(0.5*(F1[facei] + FOld[facei])))
               /fibrePending;
            Ai[facei] = fibresPtr->advance(Ai[facei], L, fibrePending);
        }

        FOld = F1;
        fibrePending = 0;
    }
}
