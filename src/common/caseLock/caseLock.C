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

#include "caseLock.H"
#include "OSspecific.H"
#include "Pstream.H"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <string>
#include <unistd.h>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const char* const Foam::formFlow::caseLock::lockName = ".formFlowFoam.lock";


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The held lock file, for the exit and signal handlers (a fixed buffer:
//  the handlers must not allocate)
char heldLock[4096] = {0};

//- Remove the held lock if this process wrote it
void removeHeldLock()
{
    if (heldLock[0])
    {
        ::unlink(heldLock);
        heldLock[0] = 0;
    }
}

void atExitHandler()
{
    removeHeldLock();
}

void signalHandler(int sig)
{
    removeHeldLock();
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

bool handlersInstalled = false;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formFlow::caseLock::caseLock(const argList& args)
{
    if (Pstream::master())
    {
        take(args.globalPath(), args.executable());
    }
}


Foam::formFlow::caseLock::caseLock
(
    const fileName& casePath,
    const word& app
)
{
    if (Pstream::master())
    {
        take(casePath, app);
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::formFlow::caseLock::~caseLock()
{
    release();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formFlow::caseLock::take
(
    const fileName& casePath,
    const word& app
)
{
    const fileName file(casePath/lockName);
    const std::string host(Foam::hostName());
    const pid_t myPid = Foam::pid();

    for (int attempt = 0; attempt < 2; ++attempt)
    {
        // Atomic creation: of two runs starting together only one wins
        const int fd = ::open(file.c_str(), O_WRONLY|O_CREAT|O_EXCL, 0644);
        if (fd >= 0)
        {
            const std::string text
            (
                std::to_string(myPid) + " " + host + " " + app + "\n"
            );
            const ssize_t n = ::write(fd, text.c_str(), text.size());
            ::close(fd);
            if (n != ssize_t(text.size()))
            {
                ::unlink(file.c_str());
                FatalErrorInFunction
                    << "Cannot write the lock file " << file
                    << exit(FatalError);
            }
            file_ = file;
            std::strncpy(heldLock, file.c_str(), sizeof(heldLock) - 1);
            if (!handlersInstalled)
            {
                std::atexit(atExitHandler);
                std::signal(SIGINT, signalHandler);
                std::signal(SIGTERM, signalHandler);
                std::signal(SIGHUP, signalHandler);
                handlersInstalled = true;
            }
            return;
        }
        if (errno != EEXIST)
        {
            // A read-only case or the like: not the lock's business
            WarningInFunction
                << "Cannot create the lock file " << file << ": "
                << std::strerror(errno) << endl;
            return;
        }

        // Held: by a live run?
        long otherPid = -1;
        char otherHost[256] = {0};
        char otherApp[256] = {0};
        if (FILE* fp = std::fopen(file.c_str(), "r"))
        {
            const int nRead = std::fscanf
            (
                fp, "%ld %255s %255s", &otherPid, otherHost, otherApp
            );
            std::fclose(fp);
            if (nRead < 1)
            {
                otherPid = -1;
            }
        }

        const bool sameHost = (host == otherHost);
        const bool alive =
            otherPid > 0
         && (::kill(pid_t(otherPid), 0) == 0 || errno == EPERM);

        if (otherPid > 0 && (alive || !sameHost))
        {
            FatalErrorInFunction
                << "Case " << casePath << " is in use by another run: "
                << (otherApp[0] ? otherApp : "a formFlowFoam application")
                << " (pid " << otherPid << " on host " << otherHost
                << ") holds the lock file " << file << "." << nl
                << "Wait for that run to end, or remove the lock file if"
                << " that process no longer runs."
                << exit(FatalError);
        }

        WarningInFunction
            << "Taking over the stale lock file " << file << " of pid "
            << otherPid << " on host " << otherHost
            << " (that process no longer runs)" << endl;
        ::unlink(file.c_str());
    }

    FatalErrorInFunction
        << "Cannot take the lock file " << file << exit(FatalError);
}


void Foam::formFlow::caseLock::release()
{
    if (!file_.empty())
    {
        if (heldLock[0] && file_ == heldLock)
        {
            heldLock[0] = 0;
        }
        ::unlink(file_.c_str());
        file_.clear();
    }
}


// ************************************************************************* //
