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

#include "rigidTool.H"
#include "coefficients.H"
#include "keywordCheck.H"
#include "triSurfaceTools.H"
#include "IFstream.H"
#include "OStringStream.H"
#include <fstream>
#include <sstream>
#include <cstdint>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::rigidTool::checkedFile
(
    const fileName& file,
    const dictionary& dict
)
{
    auto fail = [&](const string& reason)
    {
        FatalIOErrorInFunction(dict)
            << "Tool surface " << file << " (entry file of "
            << dict.name() << "): " << reason.c_str()
            << exit(FatalIOError);
    };

    if (file.hasExt("gz") || !file.hasExt("stl"))
    {
        // Other formats: read by triSurface, checked on the surface
        return file;
    }

    std::ifstream is(file.c_str(), std::ios::binary);
    if (!is.good())
    {
        fail("cannot be opened");
    }
    const std::string bytes
    (
        (std::istreambuf_iterator<char>(is)),
        std::istreambuf_iterator<char>()
    );
    const std::size_t size = bytes.size();

    if (size == 0)
    {
        fail("the file is empty");
    }

    // Binary: an 80-byte header, the triangle count (uint32), 50 bytes a
    // triangle.  An ASCII file starts with "solid" and holds "facet"
    uint32_t nBinary = 0;
    bool binary = false;
    if (size >= 84)
    {
        const unsigned char* c =
            reinterpret_cast<const unsigned char*>(bytes.data()) + 80;
        nBinary =
            uint32_t(c[0]) | (uint32_t(c[1]) << 8)
          | (uint32_t(c[2]) << 16) | (uint32_t(c[3]) << 24);
        binary = (84 + 50*std::size_t(nBinary) == size);
    }
    const bool asciiStart =
        bytes.compare(0, 5, "solid") == 0
     && bytes.find('\0') == std::string::npos;

    if (binary && !(asciiStart && bytes.find("facet") != std::string::npos))
    {
        if (nBinary == 0)
        {
            fail("the binary STL declares no triangle: an empty surface");
        }
        return file;
    }
    if (!asciiStart)
    {
        std::ostringstream os;
        os  << "a binary STL whose header declares " << nBinary
            << " triangles (" << 84 + 50*std::size_t(nBinary)
            << " bytes), but the file has " << size
            << " bytes: truncated or not an STL file";
        fail(os.str());
    }

    // ASCII: solid <name> { facet normal n n n outer loop
    // (vertex x y z){3} endloop endfacet } endsolid [name], repeatable
    std::istringstream ss(bytes);
    std::string w;
    label nFacets = 0;
    label line = 1;
    bool inSolid = false;
    bool ended = false;

    auto next = [&](std::string& word) -> bool
    {
        char ch;
        word.clear();
        while (ss.get(ch))
        {
            if (ch == '\n')
            {
                if (word.size())
                {
                    ss.unget();
                    return true;
                }
                ++line;
            }
            else if (std::isspace(static_cast<unsigned char>(ch)))
            {
                if (word.size())
                {
                    return true;
                }
            }
            else
            {
                word += ch;
            }
        }
        return word.size() > 0;
    };
    auto expect = [&](const char* key)
    {
        if (!next(w) || w != key)
        {
            std::ostringstream os;
            os  << "facet " << nFacets << " (line " << line << ") is cut"
                << " short or malformed: '" << key << "' expected, found '"
                << (w.size() ? w : std::string("end of file")) << "'";
            fail(os.str());
        }
    };
    auto numbers = [&](const char* what)
    {
        for (int k = 0; k < 3; ++k)
        {
            char* end = nullptr;
            const bool got = next(w);
            const double v = got ? std::strtod(w.c_str(), &end) : 0;
            if (!got || end == w.c_str() || *end != '\0' || !std::isfinite(v))
            {
                std::ostringstream os;
                os  << "facet " << nFacets << " (line " << line << "): "
                    << what << " component " << k << " '"
                    << (got ? w : std::string("end of file"))
                    << "' is not a finite number";
                fail(os.str());
            }
        }
    };

    while (next(w))
    {
        if (w == "solid")
        {
            // The rest of the line is the name
            std::string rest;
            std::getline(ss, rest);
            ++line;
            inSolid = true;
            ended = false;
        }
        else if (w == "endsolid")
        {
            std::string rest;
            std::getline(ss, rest);
            ++line;
            inSolid = false;
            ended = true;
        }
        else if (w == "facet" && inSolid)
        {
            expect("normal");
            numbers("normal");
            expect("outer");
            expect("loop");
            for (int k = 0; k < 3; ++k)
            {
                expect("vertex");
                numbers("vertex");
            }
            expect("endloop");
            expect("endfacet");
            ++nFacets;
        }
        else
        {
            std::ostringstream os;
            os  << "unexpected '" << w << "' at line " << line
                << " after facet " << nFacets;
            fail(os.str());
        }
    }

    if (!ended || inSolid)
    {
        std::ostringstream os;
        os  << "ASCII STL without its closing 'endsolid' after " << nFacets
            << " facets: truncated";
        fail(os.str());
    }
    if (nFacets == 0)
    {
        fail("no facet: an empty surface");
    }

    return file;
}


void Foam::rigidTool::checkSurface
(
    const dictionary& dict,
    const fileName& file
)
{
    auto fail = [&](const string& reason)
    {
        FatalIOErrorInFunction(dict)
            << "Tool surface " << file
            << " (entry file of " << dict.name() << "): " << reason.c_str()
            << exit(FatalIOError);
    };

    const pointField& pts = surface_.points();
    forAll(pts, pointi)
    {
        const point& p = pts[pointi];
        if
        (
            !std::isfinite(p.x()) || !std::isfinite(p.y())
         || !std::isfinite(p.z())
        )
        {
            fail("point " + Foam::name(pointi) + " is not finite");
        }
    }

    // Degenerate (zero-area) triangles: no normal
    forAll(surface_, facei)
    {
        const labelledTri& f = surface_[facei];
        const scalar a = f.mag(pts);
        scalar lSqr = 0;
        for (label k = 0; k < 3; ++k)
        {
            lSqr = max(lSqr, magSqr(pts[f[(k + 1) % 3]] - pts[f[k]]));
        }
        if (!(a > 1e-12*lSqr))
        {
            OStringStream os;
            os  << "triangle " << facei << " (vertices " << pts[f[0]] << " "
                << pts[f[1]] << " " << pts[f[2]] << ") is degenerate: area "
                << a;
            fail(os.str());
        }
    }

    // Orientation and closure: an interior edge is used by two triangles
    // in opposite directions
    const edgeList& edges = surface_.edges();
    const labelListList& edgeFaces = surface_.edgeFaces();
    const List<labelledTri>& localFaces = surface_.localFaces();
    const pointField& localPoints = surface_.localPoints();
    label nOpen = 0;
    forAll(edgeFaces, edgei)
    {
        const labelList& ef = edgeFaces[edgei];
        const edge& e = edges[edgei];
        if (ef.size() > 2)
        {
            OStringStream os;
            os  << "edge " << localPoints[e[0]] << " " << localPoints[e[1]]
                << " is shared by " << ef.size()
                << " triangles: not a manifold surface";
            fail(os.str());
        }
        if (ef.size() == 1)
        {
            ++nOpen;
        }
        else if
        (
            localFaces[ef[0]].edgeDirection(e)
         == localFaces[ef[1]].edgeDirection(e)
        )
        {
            OStringStream os;
            os  << "triangles " << ef[0] << " and " << ef[1] << " use their"
                << " common edge " << localPoints[e[0]] << " "
                << localPoints[e[1]] << " in the same direction: the normals"
                << " are inconsistent (the surface is not oriented)";
            fail(os.str());
        }
    }

    open_ = nOpen > 0;
    if (open_ && dict.getOrDefault<bool>("closed", false))
    {
        fail
        (
            "the surface is open (" + Foam::name(nOpen) + " rim edges), but"
            " entry closed is true"
        );
    }
    Info<< "    surface " << (open_ ? "open" : "closed")
        << (open_ ? ": one-sided contact, on the side its normals point to"
            : "") << endl;
}


Foam::word Foam::rigidTool::checkedName
(
    const word& name,
    const dictionary& dict
)
{
    // The entries read by the constructor, checkSurface and the contact
    // law (frictionCoeff, or its former name mu, by Coulomb only, accepted
    // and unused with the other laws as before; displacement a Function1)
    wordList valid
    ({
        "file", "contactLaw", "frictionCoeff", "mu", "searchDistance",
        "heatTransferCoeff", "T", "closed"
    });
    valid.append(formFlow::keywordCheck::function1s({"displacement"}));
    formFlow::keywordCheck::check(dict, valid);
    return name;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidTool::rigidTool
(
    const word& name,
    const dictionary& dict,
    const Time& runTime
)
:
    name_(checkedName(name, dict)),
    surface_
    (
        checkedFile
        (
            // The whole tool on every processor: the undecomposed case's
            // constant/triSurface
            runTime.globalPath()/runTime.constant()/"triSurface"
           /dict.get<fileName>("file"),
            dict
        )
    ),
    search_(surface_),
    displacement_(),
    law_(contactLaw::New(dict)),
    searchDistance_(0),
    heatTransferCoeff_(0),
    T_(0),
    open_(false)
{
    Info<< "Tool " << name_ << ": " << surface_.size() << " triangles, "
        << "contact law " << law_->type() << endl;

    if (surface_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "The surface of tool " << name_ << " (entry file) is empty"
            << exit(FatalIOError);
    }

    checkSurface
    (
        dict,
        runTime.globalPath()/runTime.constant()/"triSurface"
       /dict.get<fileName>("file")
    );

    const boundBox bb(surface_.points(), false);
    searchDistance_ =
        formFlow::readPositiveCoeff(dict, "searchDistance", 0.1*bb.mag());

    heatTransferCoeff_ =
        formFlow::readNonNegativeCoeff(dict, "heatTransferCoeff", 0);
    T_ = formFlow::readPositiveCoeff(dict, "T", 293.15);

    if (dict.found("displacement"))
    {
        displacement_ = Function1<vector>::New("displacement", dict);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::rigidTool::displacement(const scalar t) const
{
    if (displacement_.valid())
    {
        return displacement_->value(t);
    }
    return Zero;
}


bool Foam::rigidTool::nearest
(
    const point& x,
    const scalar t,
    point& xs,
    vector& n
) const
{
    scalar distance;
    return nearest(x, t, xs, n, distance);
}


bool Foam::rigidTool::nearest
(
    const point& x,
    const scalar t,
    point& xs,
    vector& n,
    scalar& distance
) const
{
    const vector d(displacement(t));

    const pointIndexHit hit =
        search_.tree().findNearest(x - d, sqr(searchDistance_));

    if (!hit.hit())
    {
        distance = searchDistance_;
        return false;
    }

    // Euclidean distance to the surface; 0 when inside (set below)
    distance = mag(x - d - hit.hitPoint());

    const label facei = hit.index();
    const point xLocal = x - d;

    // Where on its triangle is the nearest point?
    label nearType = -1;
    label nearLabel = -1;
    surface_[facei].nearestPointClassify
    (
        xLocal,
        surface_.points(),
        nearType,
        nearLabel
    );

    xs = hit.hitPoint() + d;

    if (nearType == triPointRef::NONE)
    {
        // Interior of the triangle: its normal
        n = surface_.faceNormals()[facei];
        if (((x - xs) & n) < 0)
        {
            distance = 0;
        }
        return true;
    }

    // On an edge or a vertex: on the rim of an open surface the point is
    // beside the tool, not in contact
    bool rim = false;
    if (nearType == triPointRef::EDGE)
    {
        const label edgei = surface_.faceEdges()[facei][nearLabel];
        rim = (surface_.edgeFaces()[edgei].size() < 2);
    }
    else
    {
        const label pointi = surface_.localFaces()[facei][nearLabel];
        for (const label edgei : surface_.pointEdges()[pointi])
        {
            if (surface_.edgeFaces()[edgei].size() < 2)
            {
                rim = true;
            }
        }
    }

    if (rim)
    {
        return false;
    }

    // An interior edge or vertex: the side from the surface's own test,
    // the normal along the line to the nearest point
    const vector r = xLocal - hit.hitPoint();
    const scalar magR = mag(r);
    if (magR < VSMALL)
    {
        n = surface_.faceNormals()[facei];
        distance = 0;
        return true;
    }

    const bool isInside =
        triSurfaceTools::surfaceSide(surface_, xLocal, facei)
     == triSurfaceTools::INSIDE;

    n = (isInside ? -r : r)/magR;
    if (isInside)
    {
        distance = 0;
    }
    return true;
}


bool Foam::rigidTool::inside
(
    const point& x,
    const scalar t,
    const scalar tol
) const
{
    point xs;
    vector n;
    return nearest(x, t, xs, n) && ((x - xs) & n) < -tol;
}


// ************************************************************************* //
