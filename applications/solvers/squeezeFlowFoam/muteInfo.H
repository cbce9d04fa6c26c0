/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Class
    muteInfo

Description
    Silences Info (and Warning) while it lives, when constructed active:
    the solver lines of the outer iterations (lduMatrix "Solving for",
    PIMPLE, MULES, the field ranges) of squeezeFlowFoam without verbose.
    FatalError is not affected.  The previous message level is restored on
    destruction.

\*---------------------------------------------------------------------------*/

#ifndef muteInfo_H
#define muteInfo_H

#include "messageStream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class muteInfo
{
    //- Message level on construction
    const int level_;

public:

    //- Silence Info if active
    explicit muteInfo(const bool active)
    :
        level_(messageStream::level)
    {
        if (active)
        {
            messageStream::level = 0;
        }
    }

    //- Restore the message level
    ~muteInfo()
    {
        messageStream::level = level_;
    }

    muteInfo(const muteInfo&) = delete;
    void operator=(const muteInfo&) = delete;
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
