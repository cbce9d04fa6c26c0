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

#include "numberScan.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "TimePaths.H"
#include "dictionary.H"
#include "stringOps.H"

#include <cfenv>
#include <cmath>
#include <cstring>
#include <fstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- A binary file: a NUL byte or 'format binary' in its first 4 kB
bool isBinary(const fileName& file)
{
    std::ifstream is(file.c_str(), std::ios::binary);
    char buf[4096];
    is.read(buf, sizeof(buf));
    const std::string head(buf, is.gcount());
    if (head.find('\0') != std::string::npos)
    {
        return true;
    }
    const auto pos = head.find("format");
    return
        pos != std::string::npos
     && head.find("binary", pos) != std::string::npos
     && head.find("binary", pos) < head.find(';', pos);
}


//- The file name of an #include line, empty if none
fileName includedFile(const std::string& line, const fileName& dir)
{
    const auto pos = line.find_first_not_of(" \t");
    if (pos == std::string::npos || line.compare(pos, 8, "#include") != 0)
    {
        return fileName();
    }
    if (line.compare(pos, 11, "#includeEtc") == 0)
    {
        return fileName();
    }
    const auto q0 = line.find('"', pos);
    const auto q1 = (q0 == std::string::npos ? q0 : line.find('"', q0 + 1));
    if (q1 == std::string::npos)
    {
        return fileName();
    }
    fileName name(line.substr(q0 + 1, q1 - q0 - 1));
    name.expand();
    if (!name.isAbsolute())
    {
        name = dir/name;
    }
    return name;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formFlow::numberScan::scanFile(const fileName& file)
{
    if (!isFile(file) || scanned_.found(file) || isBinary(file))
    {
        return;
    }
    scanned_.insert(file);

    std::ifstream is(file.c_str());
    std::string line;
    label lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;

        const fileName inc(includedFile(line, file.path()));
        if (!inc.empty())
        {
            scanFile(inc);
            continue;
        }

        std::string::size_type pos = 0;
        while
        (
            (pos = line.find_first_of("0123456789", pos))
         != std::string::npos
        )
        {
            std::string::size_type start = pos;
            while (start > 0 && std::strchr("+-.", line[start - 1]))
            {
                --start;
            }
            const char* begin = line.c_str() + start;
            char* end = nullptr;
            std::fenv_t env;
            std::feholdexcept(&env);
            const double v = std::strtod(begin, &end);
            std::feclearexcept(FE_ALL_EXCEPT);
            std::fesetenv(&env);
            if (end > begin && !std::isfinite(v))
            {
                FatalErrorInFunction
                    << "File \"" << file.c_str() << "\", line " << lineNo
                    << ": '" << std::string(begin, end - begin).c_str()
                    << "' is beyond the range of a double (about 1.8e308)"
                    << exit(FatalError);
            }
            pos = (end > line.c_str() + pos ? end - line.c_str() : pos + 1);
        }
    }
}


void Foam::formFlow::numberScan::scanDir
(
    const fileName& dir,
    const bool recursive
)
{
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        const word ext(f.ext());
        if (ext != "stl" && ext != "STL" && ext != "gz" && ext != "vtk")
        {
            scanFile(dir/f);
        }
    }
    if (recursive)
    {
        for (const fileName& d : readDir(dir, fileName::DIRECTORY))
        {
            if (d != "polyMesh" && d != "triSurface" && d != "faMesh")
            {
                scanDir(dir/d, true);
            }
        }
    }
}


void Foam::formFlow::numberScan::scanCase(const argList& args)
{
    const fileName casePath(args.globalPath());
    scanDir(casePath/"system", true);
    scanDir(casePath/"constant", true);

    // The start time (system/controlDict is known to be readable now)
    word startFrom("startTime");
    scalar startTime = 0;
    const fileName controlDictPath(casePath/"system"/"controlDict");
    if (isFile(controlDictPath))
    {
        IFstream is(controlDictPath);
        const dictionary controlDict(is);
        controlDict.readIfPresent("startFrom", startFrom);
        controlDict.readIfPresent("startTime", startTime);
    }

    // The time directories of this process (a processor directory in a
    // parallel run)
    const fileName timesPath(args.path());
    const instantList times(TimePaths::findTimes(timesPath));
    if (times.empty())
    {
        return;
    }
    fileName startDir;
    if (startFrom == "latestTime")
    {
        startDir = timesPath/times.last().name();
    }
    else if (startFrom == "firstTime")
    {
        startDir = timesPath/times.first().name();
    }
    else
    {
        const label i = TimePaths::findClosestTimeIndex(times, startTime);
        if (i >= 0)
        {
            startDir = timesPath/times[i].name();
        }
    }
    if (!startDir.empty())
    {
        scanDir(startDir, false);
        if (isDir(startDir/"uniform"))
        {
            scanDir(startDir/"uniform", true);
        }
    }
}


void Foam::formFlow::numberScan::checkFile(const fileName& file)
{
    numberScan().scanFile(file);
}


void Foam::formFlow::numberScan::checkCase(const argList& args)
{
    numberScan().scanCase(args);
}


// ************************************************************************* //
