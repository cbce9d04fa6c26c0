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

Class
    Foam::formFlow::keywordCheck

Description
    Unknown entries of the project's own dictionaries are errors: a typo
    (thermall, dampnig) is never silently ignored.  The check is given the
    dictionary and the entries it may hold; the first entry outside the
    list stops with a FatalIOError naming the entry, the dictionary's file
    and the nearest valid entry (Levenshtein distance):

        unknown entry 'thermall' in dictionary .../squeezeFlowProperties
        (did you mean 'thermal'?)

    Entries listed as deprecated are accepted with a warning.  Entries of
    the named sub-dictionaries are left to their owner's check.

    A Function1 entry (pressure table (...);) may bring its <name>Coeffs
    (function1s lists both); the entries of a Function1 (type, file,
    values, ...) are left to OpenFOAM.

    For a model family of the material card (model plus <model>Coeffs or
    the coefficients inline), checkModel allows model, <model>Coeffs and
    the model's coefficients in the family dictionary, and only the
    coefficients in <model>Coeffs.

SourceFiles
    keywordCheck.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowKeywordCheck_H
#define formFlowKeywordCheck_H

#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                         Class keywordCheck Declaration
\*---------------------------------------------------------------------------*/

class keywordCheck
{
public:

    // Static Functions

        //- The edit (Levenshtein) distance of two words
        static label distance(const std::string& a, const std::string& b);

        //- The entry of valid nearest to key (empty if valid is empty)
        static word nearest(const word& key, const wordList& valid);

        //- The names of Function1 entries with their <name>Coeffs: a
        //  Function1 given by its type (displacement tableFile;) reads
        //  its coefficients from <name>Coeffs; one given as a dictionary
        //  (pressure { type table; ... }) is OpenFOAM's to check
        static wordList function1s(const wordList& names);

        //- Stop at the first entry of dict not in valid (nor deprecated,
        //  which gives a warning)
        static void check
        (
            const dictionary& dict,
            const wordList& valid,
            const wordList& deprecated = wordList()
        );

        //- Check a model family dictionary (model, <model>Coeffs, the
        //  coefficients inline) and its <model>Coeffs, given the model's
        //  coefficients and any further entries of the family dictionary
        static void checkModel
        (
            const dictionary& dict,
            const word& modelType,
            const wordList& coeffs,
            const wordList& familyEntries = wordList()
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
