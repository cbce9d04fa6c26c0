/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

#include "formFlowMonitor.H"

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class Type>
const Type& Foam::functionObjects::formFlowMonitor::lookupRequired
(
    const word& objectName,
    const string& provider
) const
{
    const Type* ptr = mesh_.findObject<Type>(objectName);

    if (!ptr)
    {
        FatalIOErrorInFunction(dict_)
            << "functionObject " << name() << " (" << type() << "): no "
            << Type::typeName << " " << objectName << " in the registry of "
            << mesh_.name() << " mesh: " << provider.c_str()
            << exit(FatalIOError);
    }

    return *ptr;
}


// ************************************************************************* //
