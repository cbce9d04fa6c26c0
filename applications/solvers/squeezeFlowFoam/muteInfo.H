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
    Silences Info while it lives, when constructed active: the solver lines
    of the outer iterations (lduMatrix "Solving for", PIMPLE, MULES, the
    field ranges) of squeezeFlowFoam without verbose.

    Warnings are never hidden: the standard output (where Info writes) is
    sent to a null buffer and, for as long, Warning (and IOWarning, the
    same stream) writes to the standard error, which is not touched.
    FatalError writes to the standard error too and is not affected.  The
    standard output and the Warning stream are restored on destruction.

\*---------------------------------------------------------------------------*/

#ifndef muteInfo_H
#define muteInfo_H

#include "messageStream.H"
#include <iostream>
#include <streambuf>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class muteInfo
:
    private messageStream
{
    // Private Classes

        //- A stream buffer that discards what it is given
        class nullBuffer
        :
            public std::streambuf
        {
        protected:

            virtual int overflow(int c)
            {
                return traits_type::not_eof(c);
            }

            virtual std::streamsize xsputn(const char*, std::streamsize n)
            {
                return n;
            }
        };


    // Private Data

        //- Active (the output is muted)
        const bool active_;

        //- The discarding buffer
        nullBuffer null_;

        //- The buffer of the standard output on construction
        std::streambuf* coutBuffer_;

        //- The severity of Warning on construction
        errorSeverity warningSeverity_;


    // Private Member Functions

        //- The severity of a message stream (a protected member)
        static errorSeverity& severity(messageStream& ms)
        {
            return ms.*(&muteInfo::severity_);
        }


public:

    //- Silence Info if active; Warning goes to the standard error
    explicit muteInfo(const bool active)
    :
        messageStream("", INFO),
        active_(active),
        coutBuffer_(nullptr),
        warningSeverity_(severity(Warning))
    {
        if (active_)
        {
            std::cout.flush();
            coutBuffer_ = std::cout.rdbuf(&null_);
            severity(Warning) = INFO_STDERR;
        }
    }

    //- Restore the standard output and the Warning stream
    ~muteInfo()
    {
        if (active_)
        {
            std::cerr.flush();
            std::cout.rdbuf(coutBuffer_);
            severity(Warning) = warningSeverity_;
        }
    }

    muteInfo(const muteInfo&) = delete;
    void operator=(const muteInfo&) = delete;
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
