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

Application
    mapFormingToFlow

Group
    grpFormFlowUtilities

Description
    Map a formed sheet (the result of membraneFormingFoam or of any other
    forming code, in the sheet exchange format of src/formingSheet) onto the mesh
    of a squeeze-flow case, as its initial state.  Run in the flow case:

        mapFormingToFlow <formingCase> [-sourceTime <time> | -latestTime]
            [-subdivision N] [-sheet <file>] [-writeSheet <file>]
            [-parallel]

    With -parallel (a decomposed flow case) every rank reads the whole
    sheet and maps its own cells; the sheet's volume outside the mesh and
    the mapped volume are of the whole mesh, so the result is the serial
    map's, cell by cell.

    It reads <formingCase>/postProcessing/sheet/<time>/sheet.vtk (or the
    <time>/sheet.vtk of earlier versions; default: the latest time of
    the forming case that has one) or the -sheet file, and writes into the
    flow case's start time:
    - alpha.melt: the volume fraction of each cell covered by the thick
      sheet, from an N^3 lattice of samples per cell (default N = 3);
    - T, theta, A (realised), Emolten: averages over the cell's samples
      weighted by their coverage; cells without melt get the air state of
      system/mapFormingToFlowDict.
    A field the sheet does not have is not written.  Existing field files
    keep their boundary conditions: only the internal field is replaced.

    The samples are the centres of the N^3 sub-boxes of the cell's bounding
    box; for a cell that is not its own bounding box only the samples
    inside the cell count (polyMesh::pointInCell).  A sample covers the
    fraction of its sub-box's extent along the sheet normal that lies
    within the thickness (|zeta| <= h/2), and carries the fields at the
    middle of that covered part, so a planar sheet parallel to the cell
    faces and a linear through-thickness profile are mapped exactly;
    subCellCoverage off uses the plain point test (1 inside, 0 outside,
    fields at the sample).

    Bad input stops, before any file is written, with an error naming the
    file and the entry (README.md): a sheet value that is not finite or out
    of range (formingSheet::read), a -sourceTime without a sheet file
    (relative tolerance 1e-6; the times that have one are listed), a sheet
    volume fraction outside the flow mesh above outsideTolerance (1e-3), a
    subdivision above 100 or nCells*N^3 above maxSamples (1e9).  Every
    mapped field is made before the first is written, so a failed map
    leaves the case unchanged.

SourceFiles
    mapFormingToFlow.C

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "formingSheet.H"
#include "formingSheetSearch.H"
#include "polymerMaterial.H"
#include "crystallisationModel.H"
#include "fibreOrientationModel.H"
#include "coefficients.H"
#include "numberScan.H"
#include "keywordCheck.H"
#include "caseLock.H"
#include "meshSearch.H"
#include "boundBox.H"
#include "clockTime.H"
#include "IFstream.H"

#include <cfenv>
#include <cmath>
#include <cstring>
#include "triPointRef.H"
#include "OStringStream.H"

using namespace Foam;

//- Relative tolerance of -sourceTime against the time names of the
//  forming case (their printed digits)
static const scalar timeTolerance = 1e-6;

//- Largest -subdivision: N^3 samples per cell stay far below labelMax and
//  a cell's samples below a second
static const label maxSubdivision = 100;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

//- Fraction of [zeta - w, zeta + w] inside [-h/2, h/2]; the point test
//  for w = 0
static scalar coverage(const scalar zeta, const scalar h, const scalar w)
{
    if (w <= 0)
    {
        return (mag(zeta) <= 0.5*h ? 1 : 0);
    }
    const scalar overlap = min(zeta + w, 0.5*h) - max(zeta - w, -0.5*h);
    return min(max(overlap/(2*w), scalar(0)), scalar(1));
}


//- The coupled patches' values from the new internal field: a processor
//  patch's value is its neighbour's cell, written for the flow solver's
//  start-up checks; the other patches keep what the case holds
template<class Type>
static void evaluateCoupled(GeometricField<Type, fvPatchField, volMesh>& fld)
{
    auto& bf = fld.boundaryFieldRef();
    const label nReq = Pstream::nRequests();
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled())
        {
            bf[patchi].initEvaluate(Pstream::commsTypes::nonBlocking);
        }
    }
    if (Pstream::parRun())
    {
        Pstream::waitRequests(nReq);
    }
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled())
        {
            bf[patchi].evaluate(Pstream::commsTypes::nonBlocking);
        }
    }
}


//- A mapped field ready to write: the existing field file read (keeping
//  its boundary conditions) with its internal field replaced, or a new one
//  with zeroGradient patches.  Nothing is written here, so that a bad
//  existing file stops the run before any file of the case is changed.
template<class Type>
static autoPtr<GeometricField<Type, fvPatchField, volMesh>> mappedField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims,
    const Field<Type>& values
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (io.typeHeaderOk<fieldType>(true))
    {
        autoPtr<fieldType> fld(new fieldType(io, mesh));
        fld->primitiveFieldRef() = values;
        evaluateCoupled(fld());
        Info<< "    " << name << ": internal field replaced in "
            << fld->objectPath() << endl;
        return fld;
    }
    else if (isFile(io.objectPath()))
    {
        FatalErrorInFunction
            << "The existing field file " << io.objectPath()
            << " is not a " << fieldType::typeName
            << ": correct or remove it" << exit(FatalError);
    }
    else
    {
        io.readOpt() = IOobject::NO_READ;
        autoPtr<fieldType> fld
        (
            new fieldType
            (
                io,
                mesh,
                dimensioned<Type>(dims, Zero),
                "zeroGradient"
            )
        );
        fld->primitiveFieldRef() = values;
        evaluateCoupled(fld());
        Info<< "    " << name << ": new file (zeroGradient patches) "
            << fld->objectPath() << endl;
        return fld;
    }
    return nullptr;
}


//- The number of a command-line option; stops naming the option unless
//  it is a finite number (an integer if integral)
static scalar optionNumber
(
    const argList& args,
    const word& option,
    const bool integral
)
{
    const std::string& w = args[option];
    char* end = nullptr;
    std::fenv_t env;
    std::feholdexcept(&env);
    const double v = std::strtod(w.c_str(), &end);
    std::feclearexcept(FE_ALL_EXCEPT);
    std::fesetenv(&env);
    if
    (
        end == w.c_str() || *end != '\0' || !std::isfinite(v)
     || (integral && (v != std::floor(v) || mag(v) > labelMax))
    )
    {
        FatalErrorInFunction
            << "-" << option.c_str() << " '" << w.c_str() << "' is not "
            << (integral ? "a usable integer" : "a finite number")
            << exit(FatalError);
    }
    return v;
}


//- The times of a list as names, the first and last ten of a long list
static string timeNames(const instantList& times)
{
    OStringStream os;
    forAll(times, i)
    {
        if (times.size() > 20 && i == 10)
        {
            os  << " ... (" << times.size() - 20 << " more)";
            i = times.size() - 10;
        }
        os  << ' ' << times[i].name();
    }
    return os.str();
}


//- The sheet file of a forming case: -sheet, else the sheet of
//  -sourceTime, -latestTime or (default) the latest time that has one
//  (formingSheet::caseTimes: postProcessing/sheet/<time>/sheet.vtk, or the
//  <time>/sheet.vtk of earlier versions)
static fileName sheetFile(const argList& args)
{
    fileName file;
    if (args.readIfPresent("sheet", file))
    {
        return file.expand();
    }

    if (args.size() < 2)
    {
        FatalErrorInFunction
            << "Give the forming case (or -sheet <file>)"
            << exit(FatalError);
    }
    const fileName formingCase(args[1]);
    const instantList times = formingSheet::caseTimes(formingCase);

    if (times.empty())
    {
        FatalErrorInFunction
            << "No time of the forming case " << formingCase
            << " has a sheet file ("
            << formingSheet::casePath(formingCase, "<time>") << ")"
            << exit(FatalError);
    }

    label timei = times.size() - 1;
    if (args.found("sourceTime"))
    {
        if (args.found("latestTime"))
        {
            FatalErrorInFunction
                << "Give -sourceTime or -latestTime, not both"
                << exit(FatalError);
        }
        // The time that has a sheet file, to within the printed digits of
        // a time name (relative timeTolerance)
        const scalar t = optionNumber(args, "sourceTime", false);
        timei = -1;
        forAll(times, i)
        {
            const scalar ti = times[i].value();
            if (mag(ti - t) <= timeTolerance*max(mag(ti), mag(t)))
            {
                timei = i;
                break;
            }
        }
        if (timei < 0)
        {
            FatalErrorInFunction
                << "-sourceTime " << args["sourceTime"].c_str()
                << ": no sheet file of the forming case " << formingCase
                << " at that time (relative tolerance " << timeTolerance
                << "); the times that have one ("
                << formingSheet::casePath(formingCase, "<time>")
                << " or <time>/sheet.vtk) are:" << timeNames(times).c_str()
                << exit(FatalError);
        }
    }
    return formingSheet::findInCase(formingCase, times[timei].name());
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Map a formed sheet (sheet.vtk of a forming case) onto the flow"
        " mesh: alpha.melt, T, theta, A and Emolten at the start time"
    );
    argList::noMandatoryArgs();
    argList::addArgument("formingCase");
    argList::addOption
    (
        "sourceTime",
        "time",
        "The forming case's time to map (default: latest with sheet.vtk)"
    );
    argList::addBoolOption
    (
        "latestTime",
        "Map the forming case's latest time"
    );
    argList::addOption
    (
        "subdivision",
        "N",
        "Samples per cell and direction (default 3, or the dictionary's)"
    );
    argList::addOption
    (
        "sheet",
        "file",
        "Map this sheet file instead of one of the forming case"
    );

    argList::addOption
    (
        "writeSheet",
        "file",
        "Also write the sheet as read (theta from X converted) to this file"
    );

    #include "setRootCase.H"

    // Numbers beyond a double in the case's files (a sigFpe in OpenFOAM's
    // reader), then the case's lock: no second run writes into it
    formFlow::numberScan::checkCase(args);
    formFlow::caseLock caseLock(args);
    #include "createTime.H"
    #include "createMesh.H"

    // The mapped state is written in full precision whatever the case's
    // writePrecision (trace of A = 1 to round-off)
    IOstream::defaultPrecision(max(IOstream::defaultPrecision(), 15u));

    // Settings
    IOdictionary mapDict
    (
        IOobject
        (
            "mapFormingToFlowDict",
            runTime.system(),
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        ),
        dictionary()
    );

    Info<< nl << "Settings (" << mapDict.objectPath() << ")" << endl;
    // An unknown entry (a typo) is an error naming the nearest one
    formFlow::keywordCheck::check
    (
        mapDict,
        {
            "subdivision", "maxSamples", "outsideTolerance", "interpolation",
            "subCellCoverage", "air"
        }
    );
    if (mapDict.isDict("air"))
    {
        formFlow::keywordCheck::check
        (
            mapDict.subDict("air"),
            {"T", "theta", "A", "Emolten"}
        );
    }
    label N = formFlow::readCount(mapDict, "subdivision", 3, 1);
    if (N > maxSubdivision)
    {
        formFlow::badCoeff
        (
            mapDict, "subdivision",
            "must be at most " + Foam::name(maxSubdivision)
          + " (N^3 samples per cell)"
        );
    }
    if (args.found("subdivision"))
    {
        N = label(optionNumber(args, "subdivision", true));
        Info<< "    subdivision " << N << " (command line)" << endl;
        if (N < 1 || N > maxSubdivision)
        {
            FatalErrorInFunction
                << "-subdivision must be from 1 to " << maxSubdivision
                << " (N^3 samples per cell), not " << N
                << exit(FatalError);
        }
    }
    // Estimated work: every cell's N^3 samples (cells far from the sheet
    // cost less)
    const scalar maxSamples =
        formFlow::readBoundedCoeff(mapDict, "maxSamples", 1, 1e15, 1e9);
    const label nCellsTotal = returnReduce(mesh.nCells(), sumOp<label>());
    const scalar nSamplesTotal = scalar(nCellsTotal)*pow3(scalar(N));
    if (nSamplesTotal > maxSamples)
    {
        FatalErrorInFunction
            << "subdivision " << N << " on " << nCellsTotal
            << " cells is " << nSamplesTotal << " samples, more than"
            << " maxSamples " << maxSamples << " of " << mapDict.objectPath()
            << " (about half an hour on one core at the measured 5e5 to"
            << " 1e6 samples a second): use a smaller subdivision or raise"
            << " maxSamples" << exit(FatalError);
    }
    const scalar outsideTolerance =
        formFlow::readBoundedCoeff(mapDict, "outsideTolerance", 0, 1, 1e-3);
    const word interpolation =
        formFlow::readEntry<word>(mapDict, "interpolation", "linear");
    if (interpolation != "linear" && interpolation != "faceValue")
    {
        formFlow::badCoeff
        (
            mapDict, "interpolation", "must be linear or faceValue"
        );
    }
    const bool subCellCoverage =
        formFlow::readEntry<Switch>(mapDict, "subCellCoverage", true);

    const dictionary& airDict = mapDict.subOrEmptyDict("air");
    Info<< "Air state (" << airDict.name() << ")" << endl;
    const scalar airT = formFlow::readPositiveCoeff(airDict, "T", 293.15);
    const scalar airTheta =
        formFlow::readNonNegativeCoeff(airDict, "theta", 0);
    const symmTensor airA
    (
        fibreOrientationModel::realise
        (
            formFlow::readEntry<symmTensor>
            (
                airDict, "A", symmTensor::I/3
            )
        )
    );
    const symmTensor airEmolten
    (
        formFlow::readEntry<symmTensor>(airDict, "Emolten", symmTensor::zero)
    );

    // The sheet
    const fileName file(sheetFile(args));
    Info<< nl << "Reading sheet " << file << endl;
    if (!isFile(file))
    {
        FatalErrorInFunction
            << "Sheet file " << file << " not found"
            << exit(FatalError);
    }
    formingSheet sheet(file);

    Info<< "    " << sheet.points().size() << " points, " << sheet.size()
        << " faces, h " << min(sheet.h()) << " to " << max(sheet.h())
        << " m; fields h";
    if (sheet.hasT()) Info<< " T";
    if (sheet.hasTheta()) Info<< " theta";
    if (sheet.hasX()) Info<< " X";
    if (sheet.hasA()) Info<< " A";
    if (sheet.hasEmolten()) Info<< " Emolten";
    if (sheet.hasTlayers()) Info<< " Tlayers(" << sheet.Tlayers().size()
        << ')';
    Info<< endl;

    if (sheet.hasX() && !sheet.hasTheta())
    {
        // theta from X with the card's Avrami index
        polymerMaterial material(runTime);
        const scalar n = material.crystallisation().n();
        Info<< "    theta from X with the card's Avrami index n = " << n
            << endl;
        sheet.setThetaFromX(n);
    }

    const formingSheetSearch search(sheet, interpolation == "linear");
    const scalar sheetVolume = sheet.volume();

    // Sheet parts outside the flow mesh: outside every rank's part of it
    {
        meshSearch ms(mesh);
        const pointField centres(sheet.faceCentres());
        labelList centreFound(centres.size(), 0);
        forAll(centres, facei)
        {
            centreFound[facei] = (ms.findCell(centres[facei]) >= 0);
        }
        Pstream::listCombineGather(centreFound, maxEqOp<label>());
        Pstream::listCombineScatter(centreFound);

        label nOutside = 0;
        forAll(centres, facei)
        {
            if (!centreFound[facei])
            {
                if (nOutside < 10)
                {
                    WarningInFunction
                        << "Sheet face " << facei << " centre "
                        << centres[facei] << " is outside the flow mesh"
                        << endl;
                }
                ++nOutside;
            }
        }
        if (nOutside)
        {
            WarningInFunction
                << nOutside << " of " << centres.size()
                << " sheet face centres are outside the flow mesh:"
                << " their melt is not mapped" << endl;
        }

        // The volume of the thick sheet outside the mesh, from samples at
        // the centroids of the faces' fan triangles at zeta = -h/3, 0, h/3
        // (the middles of three equal layers), each of a third of the
        // triangle's h*area
        const pointField& sp = sheet.points();
        const faceList& sf = sheet.faces();
        const vectorField normals(sheet.faceNormals());
        DynamicList<label> found;
        forAll(sf, facei)
        {
            const face& f = sf[facei];
            const scalar h = sheet.h()[facei];
            const scalar zetas[3] = {-h/3, 0, h/3};
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                const triPointRef tri(sp[f[0]], sp[f[k]], sp[f[k + 1]]);
                for (const scalar zeta : zetas)
                {
                    found.append
                    (
                        ms.findCell(tri.centre() + zeta*normals[facei]) >= 0
                    );
                }
            }
        }
        labelList sampleFound(std::move(found));
        Pstream::listCombineGather(sampleFound, maxEqOp<label>());
        Pstream::listCombineScatter(sampleFound);

        // The volumes summed in the same order on every rank
        scalar outsideVolume = 0;
        scalar sampledVolume = 0;
        label samplei = 0;
        forAll(sf, facei)
        {
            const face& f = sf[facei];
            const scalar h = sheet.h()[facei];
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                const triPointRef tri(sp[f[0]], sp[f[k]], sp[f[k + 1]]);
                const scalar v = tri.mag()*h/3;
                for (label layer = 0; layer < 3; ++layer)
                {
                    sampledVolume += v;
                    if (!sampleFound[samplei++])
                    {
                        outsideVolume += v;
                    }
                }
            }
        }
        const scalar outsideFraction =
            outsideVolume/max(sampledVolume, VSMALL);
        Info<< "    fraction of the sheet's volume not in the flow mesh: "
            << outsideFraction << " (outsideTolerance "
            << outsideTolerance << ")" << endl;
        if (outsideFraction > outsideTolerance)
        {
            FatalErrorInFunction
                << "Sheet " << file << ": a fraction " << outsideFraction
                << " of its volume lies outside the flow mesh of "
                << runTime.path()
                << " (more than outsideTolerance " << outsideTolerance
                << " of " << mapDict.objectPath() << ")" << nl
                << "    sheet mid-surface bounding box "
                << boundBox(sheet.points()) << nl
                << "    flow mesh bounding box         " << mesh.bounds()
                << nl << "    (the sheet in mm, or the cases' positions"
                << " not the same?)" << exit(FatalError);
        }
    }

    // Sample the cells
    const bool hasT = sheet.hasT() || sheet.hasTlayers();
    const bool hasTheta = sheet.hasTheta();
    const bool hasA = sheet.hasA();
    const bool hasEmolten = sheet.hasEmolten();

    scalarField alpha(mesh.nCells(), Zero);
    scalarField T(mesh.nCells(), airT);
    scalarField theta(mesh.nCells(), airTheta);
    symmTensorField A(mesh.nCells(), airA);
    symmTensorField Emolten(mesh.nCells(), airEmolten);

    const pointField& pts = mesh.points();
    const labelListList& cellPoints = mesh.cellPoints();
    const scalarField& V = mesh.V();
    const scalar halfH = 0.5*search.hMax();

    label nSheetCells = 0;
    formingSheetSearch::location loc;

    // Progress: every 10 % of the cells for a large map, and at least
    // every 5 s
    const bool reportSteps = (nSamplesTotal >= 1e7);
    clockTime clock;
    label nextPercent = 10;
    scalar lastReport = 0;
    if (reportSteps)
    {
        Info<< nl << "Sampling " << mesh.nCells() << " cells with " << N
            << "^3 samples each" << endl;
    }

    forAll(cellPoints, celli)
    {
        {
            const scalar elapsed = clock.elapsedTime();
            const label percent = label(100.0*celli/mesh.nCells());
            if
            (
                (reportSteps && percent >= nextPercent)
             || elapsed - lastReport >= 5
            )
            {
                Info<< "    " << percent << " % of the cells, "
                    << elapsed << " s" << endl;
                nextPercent = (percent/10 + 1)*10;
                lastReport = elapsed;
            }
        }

        boundBox bb(pts, cellPoints[celli], false);
        const vector span = bb.span();

        if (!search.near(bb.centre(), halfH + 0.5*mag(span)))
        {
            continue;
        }

        const bool isBox = mag(bb.volume() - V[celli]) <= 1e-9*V[celli];
        const vector s = span/N;
        const scalar searchDistance = halfH + 0.5*mag(s);

        label nIn = 0;
        scalar sumW = 0;
        scalar sumT = 0;
        scalar sumTheta = 0;
        symmTensor sumA = Zero;
        symmTensor sumE = Zero;

        for (label i = 0; i < N; ++i)
        {
            for (label j = 0; j < N; ++j)
            {
                for (label k = 0; k < N; ++k)
                {
                    const point x
                    (
                        bb.min().x() + (i + 0.5)*s.x(),
                        bb.min().y() + (j + 0.5)*s.y(),
                        bb.min().z() + (k + 0.5)*s.z()
                    );
                    if
                    (
                        !isBox
                     && !mesh.pointInCell(x, celli, polyMesh::FACE_DIAG_TRIS)
                    )
                    {
                        continue;
                    }
                    ++nIn;

                    if (!search.locate(x, searchDistance, loc))
                    {
                        continue;
                    }
                    const vector& n = loc.normal;
                    const scalar w =
                        subCellCoverage
                      ? 0.5
                       *(
                            mag(n.x())*s.x() + mag(n.y())*s.y()
                          + mag(n.z())*s.z()
                        )
                      : 0;
                    const scalar c = coverage(loc.zeta, loc.h, w);
                    if (c <= 0)
                    {
                        continue;
                    }
                    if (w > 0)
                    {
                        // Fields at the middle of the covered part of the
                        // sub-box's normal extent: exact cell averages of
                        // a linear through-thickness profile
                        loc.zeta =
                            0.5
                           *(
                                max(loc.zeta - w, -0.5*loc.h)
                              + min(loc.zeta + w, 0.5*loc.h)
                            );
                    }
                    sumW += c;
                    if (hasT) sumT += c*search.T(loc);
                    if (hasTheta) sumTheta += c*search.theta(loc);
                    if (hasA) sumA += c*search.A(loc);
                    if (hasEmolten) sumE += c*search.Emolten(loc);
                }
            }
        }

        if (nIn == 0 || sumW <= 0)
        {
            continue;
        }

        ++nSheetCells;
        alpha[celli] = min(sumW/nIn, scalar(1));
        if (hasT) T[celli] = sumT/sumW;
        if (hasTheta) theta[celli] = sumTheta/sumW;
        if (hasA) A[celli] = fibreOrientationModel::realise(sumA/sumW);
        if (hasEmolten) Emolten[celli] = sumE/sumW;
    }

    const scalar meltVolume = gSum(alpha*V);
    reduce(nSheetCells, sumOp<label>());
    Info<< nl << "Mapped " << nSheetCells << " of " << nCellsTotal
        << " cells with " << N << "^3 samples each" << nl
        << "    sheet volume       " << sheetVolume << " m3" << nl
        << "    mapped melt volume " << meltVolume << " m3" << nl
        << "    relative difference "
        << (meltVolume - sheetVolume)/max(sheetVolume, VSMALL) << nl
        << endl;

    if (!(meltVolume > 0))
    {
        FatalErrorInFunction
            << "Sheet " << file << ": no melt mapped onto the flow mesh"
            << " (sheet bounding box " << boundBox(sheet.points())
            << ", mesh bounding box " << mesh.bounds() << ")"
            << exit(FatalError);
    }

    // Every field made (and every existing field file read) before any is
    // written: a failure leaves the case as it was
    Info<< "Fields at time " << runTime.timeName() << endl;
    autoPtr<volScalarField> alphaFld
    (
        mappedField(mesh, "alpha.melt", dimless, alpha)
    );
    autoPtr<volScalarField> TFld;
    autoPtr<volScalarField> thetaFld;
    autoPtr<volSymmTensorField> AFld;
    autoPtr<volSymmTensorField> EFld;
    if (hasT)
    {
        TFld = mappedField(mesh, "T", dimTemperature, T);
    }
    else
    {
        Info<< "    T: not in the sheet, not written" << endl;
    }
    if (hasTheta)
    {
        thetaFld = mappedField(mesh, "theta", dimless, theta);
    }
    else
    {
        Info<< "    theta: not in the sheet, not written" << endl;
    }
    if (hasA)
    {
        AFld = mappedField(mesh, "A", dimless, A);
    }
    else
    {
        Info<< "    A: not in the sheet, not written" << endl;
    }
    if (hasEmolten)
    {
        EFld = mappedField(mesh, "Emolten", dimless, Emolten);
    }
    else
    {
        Info<< "    Emolten: not in the sheet, not written" << endl;
    }

    Info<< "Writing fields at time " << runTime.timeName() << endl;
    alphaFld->write();
    if (TFld.valid()) TFld->write();
    if (thetaFld.valid()) thetaFld->write();
    if (AFld.valid()) AFld->write();
    if (EFld.valid()) EFld->write();

    fileName copyFile;
    if (args.readIfPresent("writeSheet", copyFile) && Pstream::master())
    {
        sheet.write(copyFile.expand());
        Info<< "    sheet written to " << copyFile << endl;
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
