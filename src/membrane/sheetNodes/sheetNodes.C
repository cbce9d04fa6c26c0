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

#include "sheetNodes.H"
#include "globalMeshData.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetNodes::sheetNodes
(
    const polyMesh& mesh,
    const labelList& meshPoints,
    const Map<label>& meshPointMap
)
:
    mesh_(mesh),
    meshPoints_(meshPoints),
    globalNumbering_(),
    globalNode_(),
    counted_(meshPoints.size(), true),
    countedNodes_(identity(meshPoints.size()))
{
    if (!parallel())
    {
        globalNumbering_.reset(new globalIndex(meshPoints.size()));
        globalNode_ = identity(meshPoints.size());
        return;
    }

    // The coupled points of the volume mesh: one master copy of each
    labelList uniqueMeshPoints;
    globalNumbering_ = mesh.globalData().mergePoints
    (
        meshPoints, meshPointMap, globalNode_, uniqueMeshPoints
    );

    const globalIndex& gi = globalNumbering_();
    label nCounted = 0;
    forAll(globalNode_, i)
    {
        counted_[i] = gi.isLocal(globalNode_[i]);
        if (counted_[i])
        {
            countedNodes_[gi.toLocal(globalNode_[i])] = i;
            ++nCounted;
        }
    }
    countedNodes_.setSize(nCounted);

    if (nCounted != gi.localSize())
    {
        FatalErrorInFunction
            << "The nodes of the sheet on processor " << Pstream::myProcNo()
            << ": " << nCounted << " counted of " << gi.localSize()
            << " numbered (globalMeshData::mergePoints)" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::faceList Foam::sheetNodes::globalFaces(const faceList& localFaces) const
{
    faceList faces(localFaces);
    for (face& f : faces)
    {
        for (label& a : f)
        {
            a = globalNode_[a];
        }
    }
    return faces;
}


// ************************************************************************* //
