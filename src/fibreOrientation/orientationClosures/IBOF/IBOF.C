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

#include "IBOF.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace orientationClosures
{
    defineTypeNameAndDebug(IBOF, 0);

    addToRunTimeSelectionTable
    (
        orientationClosure,
        IBOF,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * Local Constants * * * * * * * * * * * * * * //

namespace
{

//- Number of terms of the polynomials in II and III
const int nTerms = 21;

//- Fitted coefficients of b3 (Chung and Kwon 2002), term by term
const Foam::scalar beta3[nTerms] =
{
     0.24940908165786E+02,   // 1
    -0.435101153160329E+03,  // II
     0.372389335663877E+04,  // II^2
     0.703443657916476E+04,  // III
     0.823995187366106E+06,  // III^2
    -0.133931929894245E+06,  // II III
     0.880683515327916E+06,  // II^2 III
    -0.991630690741981E+07,  // II III^2
    -0.159392396237307E+05,  // II^3
     0.800970026849796E+07,  // III^3
    -0.237010458689252E+07,  // II^3 III
     0.379010599355267E+08,  // II^2 III^2
    -0.337010820273821E+08,  // II III^3
     0.322219416256417E+05,  // II^4
    -0.257258805870567E+09,  // III^4
     0.214419090344474E+07,  // II^4 III
    -0.449275591851490E+08,  // II^3 III^2
    -0.213133920223355E+08,  // II^2 III^3
     0.157076702372204E+10,  // II III^4
    -0.232153488525298E+05,  // II^5
    -0.395769398304473E+10   // III^5
};

//- Fitted coefficients of b4 (Chung and Kwon 2002), term by term
const Foam::scalar beta4[nTerms] =
{
    -0.497217790110754E+00,  // 1
     0.234980797511405E+02,  // II
    -0.391044251397838E+03,  // II^2
     0.153965820593506E+03,  // III
     0.152772950743819E+06,  // III^2
    -0.213755248785646E+04,  // II III
    -0.400138947092812E+04,  // II^2 III
    -0.185949305922308E+07,  // II III^2
     0.296004865275814E+04,  // II^3
     0.247717810054366E+07,  // III^3
     0.101013983339062E+06,  // II^3 III
     0.732341494213578E+07,  // II^2 III^2
    -0.147919027644202E+08,  // II III^3
    -0.104092072189767E+05,  // II^4
    -0.635149929624336E+08,  // III^4
    -0.247435106210237E+06,  // II^4 III
    -0.902980378929272E+07,  // II^3 III^2
     0.724969796807399E+07,  // II^2 III^3
     0.487093452892595E+09,  // II III^4
     0.138088690964946E+05,  // II^5
    -0.160162178614234E+10   // III^5
};

//- Fitted coefficients of b6 (Chung and Kwon 2002), term by term
const Foam::scalar beta6[nTerms] =
{
     0.234146291570999E+02,  // 1
    -0.412048043372534E+03,  // II
     0.319553200392089E+04,  // II^2
     0.573259594331015E+04,  // III
    -0.485212803064813E+05,  // III^2
    -0.605006113515592E+05,  // II III
    -0.477173740017567E+05,  // II^2 III
     0.599066486689836E+07,  // II III^2
    -0.110656935176569E+05,  // II^3
    -0.460543580680696E+08,  // III^3
     0.203042960322874E+07,  // II^3 III
    -0.556606156734835E+08,  // II^2 III^2
     0.567424911007837E+09,  // II III^3
     0.128967058686204E+05,  // II^4
    -0.152752854956514E+10,  // III^4
    -0.499321746092534E+07,  // II^4 III
     0.132124828143333E+09,  // II^3 III^2
    -0.162359994620983E+10,  // II^2 III^3
     0.792526849882218E+10,  // II III^4
     0.466767581292985E+04,  // II^5
    -0.128050778279459E+11   // III^5
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::orientationClosures::IBOF::IBOF(const dictionary& dict)
:
    orientationClosure(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::symmTensor Foam::orientationClosures::IBOF::contract
(
    const symmTensor& A,
    const symmTensor& D
) const
{
    const symmTensor A2(innerSqr(A));

    // Invariants of A
    const scalar II = 0.5*(sqr(tr(A)) - tr(A2));
    const scalar III = det(A);

    // The 21 monomials of the fitted polynomials, in the table's order
    const scalar II2 = II*II;
    const scalar II3 = II2*II;
    const scalar II4 = II3*II;
    const scalar III2 = III*III;
    const scalar III3 = III2*III;
    const scalar III4 = III3*III;

    const scalar term[nTerms] =
    {
        1,
        II,
        II2,
        III,
        III2,
        II*III,
        II2*III,
        II*III2,
        II3,
        III3,
        II3*III,
        II2*III2,
        II*III3,
        II4,
        III4,
        II4*III,
        II3*III2,
        II2*III3,
        II*III4,
        II4*II,
        III4*III
    };

    scalar b3 = 0;
    scalar b4 = 0;
    scalar b6 = 0;
    for (int i = 0; i < nTerms; ++i)
    {
        b3 += beta3[i]*term[i];
        b4 += beta4[i]*term[i];
        b6 += beta6[i]*term[i];
    }

    // The remaining coefficients follow from the symmetry and
    // normalisation conditions (A4_ijkk = A_ij)
    const scalar b1 =
        (3.0/5.0)
       *(
          - 1.0/7.0
          + (1.0/5.0)*b3*(1.0/7.0 + (4.0/7.0)*II + (8.0/3.0)*III)
          - b4*(1.0/5.0 - (8.0/15.0)*II - (14.0/15.0)*III)
          - b6
           *(
                1.0/35.0
              - (24.0/105.0)*III
              - (4.0/35.0)*II
              + (16.0/15.0)*II*III
              + (8.0/35.0)*II2
            )
        );

    const scalar b2 =
        (6.0/7.0)
       *(
            1
          - (1.0/5.0)*b3*(1 + 4*II)
          + (7.0/5.0)*b4*(1.0/6.0 - II)
          - b6*(-1.0/5.0 + (2.0/3.0)*III + (4.0/5.0)*II - (8.0/5.0)*II2)
        );

    const scalar b5 =
      - (4.0/5.0)*b3
      - (7.0/5.0)*b4
      - (6.0/5.0)*b6*(1 - (4.0/3.0)*II);

    return
        b1*symmetrisedII(D)
      + b2*symmetrisedIP(A, D)
      + b3*symmetrisedPP(A, D)
      + b4*symmetrisedIP(A2, D)
      + b5*symmetrisedPQ(A, A2, D)
      + b6*symmetrisedPP(A2, D);
}


// ************************************************************************* //
