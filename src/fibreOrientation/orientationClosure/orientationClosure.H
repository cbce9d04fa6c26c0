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

Namespace

Class
    Foam::orientationClosure

Description
    Abstract base class of the closure approximations of the fourth-order
    fibre orientation tensor A4 in terms of the second-order tensor A
    (Advani and Tucker, J. Rheol. 31 (1987) 751-784).

    A closure is point-wise: it returns the contraction
    \f[
        (A4 : D)_{ij} = A4_{ijkl} D_{kl}
    \f]
    of the closed A4 with a symmetric tensor D (in the orientation
    equation D is the rate of deformation, 1/s; the result then has the
    unit of D).  A4 itself is never formed.  Its components follow from
    contractions with unit tensors, e.g. A4_1111 = (A4 : e1e1)_11 and
    A4_1212 = (A4 : (e1e2 + e2e1)/2)_12.

    The closures assume tr(A) = 1 (A is an orientation tensor, see
    fibreOrientationModel::realise).

    Models, in namespace Foam::orientationClosures:
    - linear:    Hand's linear closure, exact for isotropic orientation
    - quadratic: A4 = A A, exact for a single fibre (unidirectional)
    - hybrid:    Advani-Tucker hybrid, (1 - f) linear + f quadratic with
                 f = 1 - 27 det(A)
    - IBOF:      Chung and Kwon's invariant based optimal fitting closure
                 (J. Rheol. 46 (2002) 169-194)

    The closure is selected in the dictionary of the orientation model by
    \verbatim
    closure     IBOF;    // default when absent
    \endverbatim

    The protected helpers give the contraction with D of the full
    symmetrisations S(.) of dyadic products, the building blocks of all
    the closures:
    \f[
        S(I I) : D = (I tr(D) + 2 D)/3
    \f]
    \f[
        S(P Q) : D = (P (Q:D) + Q (P:D) + 2 (P.D.Q + Q.D.P))/6
    \f]
    for symmetric P and Q, with S(T)_ijkl the mean of T over the 24
    permutations of its indices.

SourceFiles
    orientationClosure.C
    orientationClosureNew.C

\*---------------------------------------------------------------------------*/

#ifndef orientationClosure_H
#define orientationClosure_H

#include "dictionary.H"
#include "symmTensor.H"
#include "tensor.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class orientationClosure Declaration
\*---------------------------------------------------------------------------*/

class orientationClosure
{
protected:

    // Protected Member Functions

        //- S(I I) : D, unit of D
        static inline symmTensor symmetrisedII(const symmTensor& D)
        {
            return (tr(D)*symmTensor::I + 2*D)/3;
        }

        //- S(I P) : D for symmetric P, unit of D times P
        static inline symmTensor symmetrisedIP
        (
            const symmTensor& P,
            const symmTensor& D
        )
        {
            return
            (
                (P && D)*symmTensor::I + tr(D)*P + 2*twoSymm(D & P)
            )/6;
        }

        //- S(P P) : D for symmetric P, unit of D times P squared
        static inline symmTensor symmetrisedPP
        (
            const symmTensor& P,
            const symmTensor& D
        )
        {
            return ((P && D)*P + twoSymm(P & D & P))/3;
        }

        //- S(P Q) : D for symmetric P and Q, unit of D times P times Q
        static inline symmTensor symmetrisedPQ
        (
            const symmTensor& P,
            const symmTensor& Q,
            const symmTensor& D
        )
        {
            return
            (
                (Q && D)*P + (P && D)*Q + 2*twoSymm(P & D & Q)
            )/6;
        }


public:

    //- Runtime type information
    TypeName("orientationClosure");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            orientationClosure,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Selectors

        //- Select the closure named by the entry "closure" of dict
        //  (IBOF when absent)
        static autoPtr<orientationClosure> New(const dictionary& dict);


    // Constructors

        //- Construct from the dictionary of the orientation model
        explicit orientationClosure(const dictionary& dict);

        //- No copy construct
        orientationClosure(const orientationClosure&) = delete;

        //- No copy assignment
        void operator=(const orientationClosure&) = delete;


    //- Destructor
    virtual ~orientationClosure() = default;


    // Member Functions

        //- The closed contraction (A4 : D)_ij = A4_ijkl D_kl of the
        //  orientation tensor A (dimensionless, tr(A) = 1) with the
        //  symmetric tensor D; the result has the unit of D
        virtual symmTensor contract
        (
            const symmTensor& A,
            const symmTensor& D
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
