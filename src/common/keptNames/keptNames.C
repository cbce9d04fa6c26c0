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

#include "keptNames.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::formFlow::keptNames::freeName(const fileName& path)
{
    if (!exists(path, false, false))
    {
        return path;
    }
    for (label i = 1; ; ++i)
    {
        const fileName p(path + "." + Foam::name(i));
        if (!exists(p, false, false))
        {
            return p;
        }
    }
    return path;
}


Foam::fileName Foam::formFlow::keptNames::moveAside
(
    const fileName& dir,
    const word& suffix
)
{
    const fileName aside(freeName(dir + suffix));
    mv(dir, aside);
    return aside;
}


Foam::fileName Foam::formFlow::keptNames::writeLastGood(Time& runTime)
{
    if (runTime.timeIndex() <= runTime.startTimeIndex())
    {
        const fileName dir
        (
            freeName(runTime.path()/runTime.timeName() + ".failedStart")
        );
        runTime.setTime
        (
            instant(runTime.value(), dir.name()),
            runTime.timeIndex()
        );
    }
    runTime.writeNow();
    return runTime.timePath();
}


// ************************************************************************* //
