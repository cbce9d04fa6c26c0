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

Description
    Reader and writer of the sheet file: legacy VTK ASCII POLYDATA with
    CELL_DATA.  The reader is a small streaming tokeniser: it accepts
    versions 4.2 and 5.1 (OFFSETS/CONNECTIVITY), SCALARS, FIELD, VECTORS,
    NORMALS, TENSORS and TENSORS6 arrays, skips METADATA blocks and
    POINT_DATA, and stops with a FatalIOError naming the file and line on
    anything it cannot use.

\*---------------------------------------------------------------------------*/

#include "formingSheet.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OStringStream.H"
#include "HashTable.H"
#include "DynamicList.H"
#include "TimePaths.H"
#include "OSspecific.H"

#include <cerrno>
#include <cfenv>
#include <cmath>
#include <cstdlib>
#include <climits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- strtod with the floating-point traps held: a number beyond the range of
//  a double (1e999) raises FE_OVERFLOW, which sigFpe would turn into a
//  crash; it returns inf here, and the caller stops with a message
static double strtodHeld(const char* str, char** end)
{
    std::fenv_t env;
    std::feholdexcept(&env);
    const double v = std::strtod(str, end);
    std::feclearexcept(FE_ALL_EXCEPT);
    std::fesetenv(&env);
    return v;
}


//- Streaming whitespace tokeniser of a legacy VTK file
class vtkTokeniser
{
    IFstream& is_;
    DynamicList<std::string> words_;
    label wordi_;
    bool blank_;

    //- The number of the line last read (1 for the first)
    label lineNo_;

    //- The largest count the file can hold (two bytes a number)
    label maxCount_;

    //- Read the next line into words_; false at end of file
    bool readLine()
    {
        std::string line;
        if (!is_.good())
        {
            return false;
        }
        is_.getLine(line);
        if (!is_.good() && line.empty())
        {
            return false;
        }
        ++lineNo_;
        is_.lineNumber(lineNo_);
        words_.clear();
        wordi_ = 0;
        std::string::size_type pos = 0;
        while (true)
        {
            pos = line.find_first_not_of(" \t\r\n", pos);
            if (pos == std::string::npos)
            {
                break;
            }
            const std::string::size_type end =
                line.find_first_of(" \t\r\n", pos);
            words_.append(line.substr(pos, end - pos));
            pos = end;
        }
        blank_ = words_.empty();
        return true;
    }


public:

    vtkTokeniser(IFstream& is, const off_t nBytes)
    :
        is_(is),
        wordi_(0),
        blank_(false),
        lineNo_(0),
        maxCount_(label(min(off_t(labelMax), max(nBytes/2, off_t(1)))))
    {}

    //- Parse a number; false if w is not a number or not finite (nan,
    //  inf, or out of the range of a double such as 1e999)
    static bool parseScalar(const std::string& w, scalar& value)
    {
        char* end = nullptr;
        errno = 0;
        const double v = strtodHeld(w.c_str(), &end);
        if (end == w.c_str() || *end != '\0' || !std::isfinite(v))
        {
            return false;
        }
        value = v;
        return true;
    }

    //- Why w is not a usable number
    static const char* whyNotScalar(const std::string& w)
    {
        char* end = nullptr;
        const double v = strtodHeld(w.c_str(), &end);
        if (end == w.c_str() || *end != '\0')
        {
            return "is not a number";
        }
        if (std::isnan(v))
        {
            return "is not a number (nan)";
        }
        if (std::isinf(v))
        {
            return
                "is not finite (inf, or beyond the range of a double,"
                " about 1.8e308)";
        }
        return "is not a usable number";
    }

    IFstream& stream()
    {
        return is_;
    }

    label maxCount() const
    {
        return maxCount_;
    }

    //- The next token; false at end of file
    bool next(std::string& w)
    {
        while (wordi_ >= words_.size())
        {
            if (!readLine())
            {
                return false;
            }
        }
        w = words_[wordi_++];
        return true;
    }

    //- The next token, which must exist
    std::string get(const char* what)
    {
        std::string w;
        if (!next(w))
        {
            FatalIOErrorInFunction(is_)
                << "Unexpected end of file reading " << what
                << exit(FatalIOError);
        }
        return w;
    }

    //- The rest of the current line as one string
    std::string restOfLine()
    {
        std::string s;
        while (wordi_ < words_.size())
        {
            if (s.size())
            {
                s += ' ';
            }
            s += words_[wordi_++];
        }
        return s;
    }

    //- Read the next line whole (for the header lines)
    std::string line(const char* what)
    {
        if (!readLine())
        {
            FatalIOErrorInFunction(is_)
                << "Unexpected end of file reading " << what
                << exit(FatalIOError);
        }
        return restOfLine();
    }

    //- Skip a METADATA block: everything up to a blank line
    void skipMetadata()
    {
        wordi_ = words_.size();
        while (readLine())
        {
            if (blank_)
            {
                return;
            }
        }
    }

    //- The next token as a finite number; what and the index (-1: none)
    //  and the number of components of the value name it in messages
    scalar getScalar
    (
        const char* what,
        const label index = -1,
        const label nComponents = 1,
        const char* item = "face"
    )
    {
        const std::string w = get(what);
        scalar value = 0;
        if (!parseScalar(w, value))
        {
            OStringStream where;
            where << what;
            if (index >= 0)
            {
                where << ", " << item << ' ' << index/nComponents;
                if (nComponents > 1)
                {
                    where << " component " << index % nComponents;
                }
            }
            FatalIOErrorInFunction(is_)
                << where.str().c_str() << ": '" << w.c_str() << "' "
                << whyNotScalar(w) << exit(FatalIOError);
        }
        return value;
    }

    label getLabel(const char* what)
    {
        const std::string w = get(what);
        char* end = nullptr;
        errno = 0;
        const long value = std::strtol(w.c_str(), &end, 10);
        if
        (
            end == w.c_str() || *end != '\0' || errno == ERANGE
         || value > long(labelMax) || value < -long(labelMax)
        )
        {
            FatalIOErrorInFunction(is_)
                << "Expected an integer for " << what << ", found '"
                << w.c_str() << "'" << exit(FatalIOError);
        }
        return label(value);
    }

    //- A count of values (>= 0) that the file can hold at two bytes a
    //  value: a wrong or corrupt count stops here, not in an allocation
    label getCount(const char* what, const label perItem = 1)
    {
        const label n = getLabel(what);
        if (n < 0 || (perItem > 0 && n > maxCount_/perItem))
        {
            FatalIOErrorInFunction(is_)
                << "Impossible " << what << ' ' << n << ": "
                << (n < 0 ? "negative" : "more values than the file holds")
                << " (wrong count or truncated file)"
                << exit(FatalIOError);
        }
        return n;
    }
};


//- One CELL_DATA array: number of components and values, tuple-major
struct vtkArray
{
    label nComponents;
    scalarField values;
};


//- Read n*nComp numbers into an array; a bad number stops naming the
//  array, the face (or point) and the component
static vtkArray readArray
(
    vtkTokeniser& tok,
    const label nTuples,
    const label nComponents,
    const std::string& what,
    const bool pointData
)
{
    if (nComponents < 1 || nComponents > 1000)
    {
        FatalIOErrorInFunction(tok.stream())
            << what.c_str() << " has " << nComponents
            << " components (1 to 1000 expected)" << exit(FatalIOError);
    }
    vtkArray arr;
    arr.nComponents = nComponents;
    arr.values.setSize(nTuples*nComponents);
    forAll(arr.values, i)
    {
        arr.values[i] = tok.getScalar
        (
            what.c_str(), i, nComponents, pointData ? "point" : "face"
        );
    }
    return arr;
}


//- Symmetric tensors from 6 (xx xy xz yy yz zz) or 9 components
static symmTensorField toSymmTensor
(
    const vtkArray& arr,
    const word& name,
    const fileName& file,
    const bool vtkTensors6
)
{
    const label n = arr.nComponents;
    const label nTuples = (n ? arr.values.size()/n : 0);
    symmTensorField result(nTuples);
    const scalarField& v = arr.values;

    if (n == 6 && !vtkTensors6)
    {
        forAll(result, i)
        {
            result[i] = symmTensor
            (
                v[6*i], v[6*i + 1], v[6*i + 2],
                v[6*i + 3], v[6*i + 4], v[6*i + 5]
            );
        }
    }
    else if (n == 6)
    {
        // VTK's TENSORS6 order: xx yy zz xy yz xz
        forAll(result, i)
        {
            result[i] = symmTensor
            (
                v[6*i], v[6*i + 3], v[6*i + 5],
                v[6*i + 1], v[6*i + 4], v[6*i + 2]
            );
        }
    }
    else if (n == 9)
    {
        forAll(result, i)
        {
            const tensor t
            (
                v[9*i], v[9*i + 1], v[9*i + 2],
                v[9*i + 3], v[9*i + 4], v[9*i + 5],
                v[9*i + 6], v[9*i + 7], v[9*i + 8]
            );
            const scalar skew = cmptMax(cmptMag(t - t.T()));
            if (skew > formingSheet::tensorTolerance*max(scalar(1), mag(t)))
            {
                FatalErrorInFunction
                    << "Sheet " << file << ": CELL_DATA array " << name
                    << " of face " << i << " is not symmetric: "
                    << t << " (|T_ij - T_ji| up to " << skew
                    << ", tolerance " << formingSheet::tensorTolerance
                    << " x max(1, |T|))" << exit(FatalError);
            }
            result[i] = symm(t);
        }
    }
    else
    {
        FatalErrorInFunction
            << "Sheet " << file << ": CELL_DATA array " << name << " has "
            << n << " components (expected 6: xx xy xz yy yz zz, or 9)"
            << exit(FatalError);
    }
    return result;
}

} // End namespace Foam


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formingSheet::read(const fileName& file)
{
    name_ = file;

    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open sheet file " << file
            << exit(FatalError);
    }

    vtkTokeniser tok(is, Foam::fileSize(file));

    // Header: version line, title, ASCII, DATASET POLYDATA
    const std::string versionLine = tok.line("the version line");
    if (versionLine.find("vtk DataFile") == std::string::npos)
    {
        FatalIOErrorInFunction(is)
            << "Not a legacy VTK file (first line '" << versionLine.c_str()
            << "')" << exit(FatalIOError);
    }
    const bool v5 = (versionLine.find("Version 5") != std::string::npos);
    tok.line("the title");

    const std::string format = tok.get("the format");
    if (format != "ASCII")
    {
        FatalIOErrorInFunction(is)
            << "Only ASCII legacy VTK is supported, not " << format.c_str()
            << exit(FatalIOError);
    }
    if (tok.get("DATASET") != "DATASET" || tok.get("the type") != "POLYDATA")
    {
        FatalIOErrorInFunction(is)
            << "Expected DATASET POLYDATA" << exit(FatalIOError);
    }

    points_.clear();
    faces_.clear();
    h_.clear();
    T_.clear();
    theta_.clear();
    X_.clear();
    A_.clear();
    Emolten_.clear();
    Tlayers_.clear();

    HashTable<vtkArray> arrays;
    wordHashSet tensors6;

    enum sectionType { NONE, POINTDATA, CELLDATA };
    sectionType section = NONE;
    auto sectionName = [](const sectionType t)
    {
        return std::string(t == POINTDATA ? "POINT_DATA" : "CELL_DATA");
    };
    label nData = 0;

    std::string key;
    scalar dummy = 0;
    while (tok.next(key))
    {
        if (key == "METADATA")
        {
            tok.skipMetadata();
        }
        else if (key == "POINTS")
        {
            const label n = tok.getCount("the number of POINTS", 3);
            tok.get("the POINTS data type");
            points_.setSize(n);
            forAll(points_, pointi)
            {
                for (direction d = 0; d < 3; ++d)
                {
                    points_[pointi][d] =
                        tok.getScalar("POINTS", 3*pointi + d, 3, "point");
                }
            }
        }
        else if
        (
            key == "POLYGONS" || key == "VERTICES" || key == "LINES"
         || key == "TRIANGLE_STRIPS"
        )
        {
            const label a = tok.getCount("the cell count");
            const label b = tok.getCount("the cell list size");
            const label nCells = (v5 ? max(a - 1, label(0)) : a);

            if (key != "POLYGONS" && nCells > 0)
            {
                FatalIOErrorInFunction(is)
                    << "The sheet must consist of POLYGONS only; found "
                    << nCells << ' ' << key.c_str() << exit(FatalIOError);
            }

            if (v5)
            {
                labelList offsets(a);
                labelList connectivity(b);
                if (tok.get("OFFSETS") != "OFFSETS")
                {
                    FatalIOErrorInFunction(is)
                        << "Expected OFFSETS after " << key.c_str()
                        << exit(FatalIOError);
                }
                tok.get("the OFFSETS data type");
                forAll(offsets, i)
                {
                    offsets[i] = tok.getLabel("OFFSETS");
                }
                if (tok.get("CONNECTIVITY") != "CONNECTIVITY")
                {
                    FatalIOErrorInFunction(is)
                        << "Expected CONNECTIVITY after OFFSETS"
                        << exit(FatalIOError);
                }
                tok.get("the CONNECTIVITY data type");
                forAll(connectivity, i)
                {
                    connectivity[i] = tok.getLabel("CONNECTIVITY");
                }
                if (key == "POLYGONS")
                {
                    faces_.setSize(nCells);
                    forAll(faces_, facei)
                    {
                        const label start = offsets[facei];
                        const label end = offsets[facei + 1];
                        if (start < 0 || end > b || end < start)
                        {
                            FatalIOErrorInFunction(is)
                                << "Bad OFFSETS of polygon " << facei
                                << exit(FatalIOError);
                        }
                        face& f = faces_[facei];
                        f.setSize(end - start);
                        forAll(f, fp)
                        {
                            f[fp] = connectivity[start + fp];
                        }
                    }
                }
            }
            else
            {
                faces_.setSize(nCells);
                label nRead = 0;
                forAll(faces_, facei)
                {
                    const label nPts = tok.getLabel("a polygon size");
                    if (nPts < 0 || nRead + nPts + 1 > b)
                    {
                        FatalIOErrorInFunction(is)
                            << key.c_str() << ' ' << a << ' ' << b
                            << ": polygon " << facei << " of size " << nPts
                            << " runs past the list size " << b
                            << exit(FatalIOError);
                    }
                    face& f = faces_[facei];
                    f.setSize(nPts);
                    forAll(f, fp)
                    {
                        f[fp] = tok.getLabel("POLYGONS");
                    }
                    nRead += nPts + 1;
                }
                if (nRead != b)
                {
                    FatalIOErrorInFunction(is)
                        << key.c_str() << ' ' << a << ' ' << b
                        << ": the polygons hold " << nRead
                        << " values, not " << b << exit(FatalIOError);
                }
            }
        }
        else if (key == "POINT_DATA")
        {
            section = POINTDATA;
            nData = tok.getCount("the number of POINT_DATA");
            WarningInFunction
                << "Sheet " << file << ": POINT_DATA ignored (the sheet"
                << " fields are CELL_DATA; scripts/sheetImport averages"
                << " point data to faces)" << endl;
        }
        else if (key == "CELL_DATA")
        {
            section = CELLDATA;
            nData = tok.getCount("the number of CELL_DATA");
            if (nData != faces_.size())
            {
                FatalIOErrorInFunction(is)
                    << "CELL_DATA " << nData << " does not match the "
                    << faces_.size() << " POLYGONS" << exit(FatalIOError);
            }
        }
        else if (section == NONE || vtkTokeniser::parseScalar(key, dummy))
        {
            FatalIOErrorInFunction(is)
                << "Unexpected '" << key.c_str() << "' where a keyword is"
                << " expected (more values than the count before says?)"
                << exit(FatalIOError);
        }
        else
        {
            // An array of the current section
            DynamicList<word> names;
            DynamicList<label> nComps;

            if (key == "SCALARS")
            {
                names.append(word::validate(tok.get("a SCALARS name")));
                tok.get("the SCALARS data type");
                // Optional number of components, then LOOKUP_TABLE
                std::string w = tok.get("LOOKUP_TABLE");
                label nComp = 1;
                if (w != "LOOKUP_TABLE")
                {
                    nComp = std::atol(w.c_str());
                    if (nComp < 1 || nComp > 4)
                    {
                        FatalIOErrorInFunction(is)
                            << "SCALARS " << names.last() << ": '"
                            << w.c_str() << "' components (1 to 4)"
                            << exit(FatalIOError);
                    }
                    w = tok.get("LOOKUP_TABLE");
                }
                if (w != "LOOKUP_TABLE")
                {
                    FatalIOErrorInFunction(is)
                        << "Expected LOOKUP_TABLE after SCALARS "
                        << names.last() << exit(FatalIOError);
                }
                tok.get("the LOOKUP_TABLE name");
                nComps.append(nComp);
            }
            else if (key == "VECTORS" || key == "NORMALS")
            {
                names.append(word::validate(tok.get("an array name")));
                tok.get("the data type");
                nComps.append(3);
            }
            else if (key == "TENSORS" || key == "TENSORS6")
            {
                names.append(word::validate(tok.get("a TENSORS name")));
                tok.get("the TENSORS data type");
                nComps.append(key == "TENSORS" ? 9 : 6);
                if (key == "TENSORS6")
                {
                    tensors6.insert(names.last());
                }
            }
            else if (key == "FIELD")
            {
                tok.get("the FIELD name");
                const label nArrays = tok.getCount("the FIELD array count");
                for (label arrayi = 0; arrayi < nArrays; ++arrayi)
                {
                    std::string name = tok.get("a FIELD array name");
                    if (name == "METADATA")
                    {
                        tok.skipMetadata();
                        name = tok.get("a FIELD array name");
                    }
                    if (vtkTokeniser::parseScalar(name, dummy))
                    {
                        FatalIOErrorInFunction(is)
                            << "Unexpected '" << name.c_str() << "' where"
                            << " the name of FIELD array " << arrayi
                            << " is expected (more values than the count"
                            << " before says?)" << exit(FatalIOError);
                    }
                    const word arrayName(word::validate(name));
                    const label nComp = tok.getCount("components");
                    const label nTuples = tok.getCount("tuples");
                    tok.get("the FIELD array data type");
                    if (nTuples != nData)
                    {
                        FatalIOErrorInFunction(is)
                            << "FIELD array " << arrayName << " has "
                            << nTuples << " tuples, expected " << nData
                            << exit(FatalIOError);
                    }
                    if (nComp > 0 && nTuples > tok.maxCount()/nComp)
                    {
                        FatalIOErrorInFunction(is)
                            << "FIELD array " << arrayName << ": " << nComp
                            << " x " << nTuples << " values are more than"
                            << " the file holds" << exit(FatalIOError);
                    }
                    vtkArray arr = readArray
                    (
                        tok, nTuples, nComp,
                        sectionName(section) + " array " + arrayName,
                        section == POINTDATA
                    );
                    if (section == CELLDATA)
                    {
                        arrays.set(arrayName, arr);
                    }
                }
                continue;
            }
            else
            {
                FatalIOErrorInFunction(is)
                    << "Unsupported legacy VTK keyword '" << key.c_str()
                    << "'" << exit(FatalIOError);
            }

            vtkArray arr = readArray
            (
                tok, nData, nComps[0],
                sectionName(section) + " array " + names[0],
                section == POINTDATA
            );
            if (section == CELLDATA)
            {
                arrays.set(names[0], arr);
            }
        }
    }

    // Assign the known arrays
    const char* scalarNames[] = {"h", "T", "theta", "X"};
    for (const char* cname : scalarNames)
    {
        const word name(cname);
        if (arrays.found(name))
        {
            const vtkArray& arr = arrays[name];
            if (arr.nComponents != 1)
            {
                FatalErrorInFunction
                    << "Sheet " << file << ": CELL_DATA array " << name
                    << " has " << arr.nComponents
                    << " components, expected 1" << exit(FatalError);
            }
            setField(name, arr.values);
        }
    }

    const char* tensorNames[] = {"A", "Emolten"};
    for (const char* cname : tensorNames)
    {
        const word name(cname);
        if (arrays.found(name))
        {
            setField
            (
                name,
                toSymmTensor(arrays[name], name, file, tensors6.found(name))
            );
        }
    }

    if (arrays.found("Tlayers"))
    {
        const vtkArray& arr = arrays["Tlayers"];
        const label nLayers = arr.nComponents;
        if (nLayers < 2)
        {
            FatalErrorInFunction
                << "Sheet " << file << ": CELL_DATA array Tlayers has "
                << nLayers << " components, needs at least 2"
                << exit(FatalError);
        }
        List<scalarField> layers(nLayers, scalarField(faces_.size()));
        forAll(faces_, facei)
        {
            for (label layeri = 0; layeri < nLayers; ++layeri)
            {
                layers[layeri][facei] = arr.values[nLayers*facei + layeri];
            }
        }
        setTlayers(layers);
    }

    check();
    checkRanges();
}


Foam::fileName Foam::formingSheet::casePath
(
    const fileName& caseDir,
    const word& timeName
)
{
    return caseDir/"postProcessing"/"sheet"/timeName/"sheet.vtk";
}


Foam::fileName Foam::formingSheet::findInCase
(
    const fileName& caseDir,
    const word& timeName
)
{
    const fileName places[] =
    {
        casePath(caseDir, timeName),
        caseDir/timeName/"sheet.vtk"
    };
    for (const fileName& f : places)
    {
        if (isFile(f))
        {
            return f;
        }
    }
    return fileName::null;
}


Foam::instantList Foam::formingSheet::caseTimes(const fileName& caseDir)
{
    // Both places: a case of an earlier version keeps its sheets in the
    // time directories
    DynamicList<instant> times;
    for
    (
        const instant& t
      : TimePaths::findTimes(caseDir/"postProcessing"/"sheet")
    )
    {
        if (isFile(casePath(caseDir, t.name())))
        {
            times.append(t);
        }
    }
    for (const instant& t : TimePaths::findTimes(caseDir))
    {
        if
        (
            isFile(caseDir/t.name()/"sheet.vtk")
         && !isFile(casePath(caseDir, t.name()))
        )
        {
            times.append(t);
        }
    }
    instantList result(std::move(times));
    Foam::sort(result);
    return result;
}


void Foam::formingSheet::write(const fileName& file) const
{
    check();

    mkDir(file.path());
    OFstream os(file);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot write sheet file " << file << exit(FatalError);
    }
    os.precision(12);

    os  << "# vtk DataFile Version 4.2" << nl
        << "formFlowFoam forming sheet" << nl
        << "ASCII" << nl
        << "DATASET POLYDATA" << nl
        << "POINTS " << points_.size() << " double" << nl;
    forAll(points_, pointi)
    {
        const point& p = points_[pointi];
        os  << p.x() << ' ' << p.y() << ' ' << p.z() << nl;
    }

    label nEntries = 0;
    forAll(faces_, facei)
    {
        nEntries += faces_[facei].size() + 1;
    }
    os  << "POLYGONS " << faces_.size() << ' ' << nEntries << nl;
    forAll(faces_, facei)
    {
        const face& f = faces_[facei];
        os  << f.size();
        forAll(f, fp)
        {
            os  << ' ' << f[fp];
        }
        os  << nl;
    }

    const label nArrays =
        1 + hasT() + hasTheta() + hasX() + hasA() + hasEmolten()
      + hasTlayers();

    os  << "CELL_DATA " << faces_.size() << nl
        << "FIELD FieldData " << nArrays << nl;

    auto writeScalars = [&](const char* name, const scalarField& fld)
    {
        os  << name << " 1 " << fld.size() << " double" << nl;
        forAll(fld, i)
        {
            os  << fld[i] << nl;
        }
    };

    auto writeSymmTensors = [&](const char* name, const symmTensorField& fld)
    {
        os  << name << " 6 " << fld.size() << " double" << nl;
        forAll(fld, i)
        {
            const symmTensor& t = fld[i];
            os  << t.xx() << ' ' << t.xy() << ' ' << t.xz() << ' '
                << t.yy() << ' ' << t.yz() << ' ' << t.zz() << nl;
        }
    };

    writeScalars("h", h_);
    if (hasT())
    {
        writeScalars("T", T_);
    }
    if (hasTheta())
    {
        writeScalars("theta", theta_);
    }
    if (hasX())
    {
        writeScalars("X", X_);
    }
    if (hasA())
    {
        writeSymmTensors("A", A_);
    }
    if (hasEmolten())
    {
        writeSymmTensors("Emolten", Emolten_);
    }
    if (hasTlayers())
    {
        os  << "Tlayers " << Tlayers_.size() << ' ' << faces_.size()
            << " double" << nl;
        forAll(faces_, facei)
        {
            forAll(Tlayers_, layeri)
            {
                if (layeri)
                {
                    os  << ' ';
                }
                os  << Tlayers_[layeri][facei];
            }
            os  << nl;
        }
    }
}


// ************************************************************************* //
