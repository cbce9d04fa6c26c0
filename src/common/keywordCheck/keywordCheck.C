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

#include "keywordCheck.H"
#include "error.H"
#include "OSspecific.H"
#include "FlatOutput.H"

#include <fstream>
#include <sstream>

#include <algorithm>
#include <cctype>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Is key used as a macro ($key, ${key}) in the file of dict?  Such an
//  entry is the user's variable (pMax in (1 $pMax)), not a typo.
bool isMacroVariable(const Foam::dictionary& dict, const std::string& key)
{
    const Foam::fileName file(dict.topDict().name());
    if (!Foam::isFile(file))
    {
        return false;
    }
    std::ifstream is(file.c_str());
    std::stringstream buf;
    buf << is.rdbuf();
    const std::string text(buf.str());
    for (const std::string& ref : {"$" + key, "${" + key + "}"})
    {
        for
        (
            auto pos = text.find(ref);
            pos != std::string::npos;
            pos = text.find(ref, pos + 1)
        )
        {
            const auto end = pos + ref.size();
            if
            (
                end >= text.size()
             || !(std::isalnum(text[end]) || text[end] == '_')
            )
            {
                return true;
            }
        }
    }
    return false;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::label Foam::formFlow::keywordCheck::distance
(
    const std::string& a,
    const std::string& b
)
{
    std::vector<label> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
    {
        prev[j] = j;
    }
    for (size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j)
        {
            cur[j] = std::min
            (
                std::min(prev[j] + 1, cur[j - 1] + 1),
                prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)
            );
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}


Foam::word Foam::formFlow::keywordCheck::nearest
(
    const word& key,
    const wordList& valid
)
{
    word best;
    label bestDist = labelMax;
    for (const word& w : valid)
    {
        const label d = distance(key, w);
        if (d < bestDist)
        {
            best = w;
            bestDist = d;
        }
    }
    return best;
}


Foam::wordList Foam::formFlow::keywordCheck::function1s
(
    const wordList& names
)
{
    wordList all(2*names.size());
    forAll(names, i)
    {
        all[2*i] = names[i];
        all[2*i + 1] = names[i] + "Coeffs";
    }
    return all;
}


void Foam::formFlow::keywordCheck::check
(
    const dictionary& dict,
    const wordList& valid,
    const wordList& deprecated
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (valid.found(key) || isMacroVariable(dict, key))
        {
            continue;
        }
        if (deprecated.found(key))
        {
            WarningInFunction
                << "Entry '" << key << "' of dictionary " << dict.name()
                << " is deprecated" << endl;
            continue;
        }

        FatalIOErrorInFunction(dict)
            << "unknown entry '" << key << "' in dictionary "
            << dict.name();
        if (!valid.empty())
        {
            FatalIOError
                << " (did you mean '" << nearest(key, valid) << "'?)"
                << nl << "Valid entries: " << flatOutput(valid);
        }
        else
        {
            FatalIOError << ", which takes no entries";
        }
        FatalIOError << nl << exit(FatalIOError);
    }
}


void Foam::formFlow::keywordCheck::checkModel
(
    const dictionary& dict,
    const word& modelType,
    const wordList& coeffs,
    const wordList& familyEntries
)
{
    const word coeffsName(modelType + "Coeffs");
    wordList valid(familyEntries);
    valid.append("model");
    valid.append(coeffsName);
    valid.append(coeffs);
    // The Coeffs of other models of the family may stay in the card
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if
        (
            e.isDict() && key.size() > 6
         && key.compare(key.size() - 6, 6, "Coeffs") == 0
        )
        {
            valid.append(key);
        }
    }
    check(dict, valid);

    if (dict.isDict(coeffsName))
    {
        check(dict.subDict(coeffsName), coeffs);
    }
}


// ************************************************************************* //
