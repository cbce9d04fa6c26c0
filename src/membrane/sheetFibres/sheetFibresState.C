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
    Foam::sheetFibresState

Description
    The owner (see sheetState) of the restart entries of sheetFibres (the
    orientation tensor A of every face, the deformation gradients of its
    last update FOld and the time since), there when membraneProperties
    has a fibreOrientation sub-dictionary.  A refinement event lets the
    children inherit their parent's.

\*---------------------------------------------------------------------------*/

#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"
#include "symmTensorField.H"
#include "tensorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sheetFibresState Declaration
\*---------------------------------------------------------------------------*/

class sheetFibresState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("sheetFibres");

    //- Construct from the case's membraneProperties
    explicit sheetFibresState(const dictionary& properties)
    :
        sheetState(properties)
    {}

    virtual wordList keys() const
    {
        if (!properties_.found("fibreOrientation"))
        {
            return wordList();
        }
        return wordList({"A", "FOld", "fibrePending"});
    }

    virtual void map(dictionary& state, const sheetStateMap& m) const
    {
        if (!properties_.found("fibreOrientation"))
        {
            return;
        }
        mapFaceEntry<symmTensor>(state, "A", m);
        mapFaceEntry<tensor>(state, "FOld", m);
    }
};

defineTypeNameAndDebug(sheetFibresState, 0);
addToRunTimeSelectionTable(sheetState, sheetFibresState, dictionary);

} // End namespace Foam


// ************************************************************************* //
