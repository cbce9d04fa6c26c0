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
    Foam::refinedSheetMesh

Description
    The sheet of a refinement event (see sheetRefinement; the utility
    refineSheet): marks the faces of the sheet at the positions of a time,
    splits them and rebuilds, in that time directory,

    - polyMesh (points: the current configuration; points0: the
      reference one): the one-cell thick volume mesh from the refined
      mid-surface, the side faces in the patch of their parent's (the
      clamp stays clamped), the backs in the patch of their parent's;
    - faMesh (faceLabels, faBoundary from constant/faMesh/faMeshDefinition,
      faceLevel: the refinement level of every face);
    - every area field of the time, mapped (children inherit).

    The map of the event (stateMap) serves the owners of the restart state
    (sheetState::mapAll).

SourceFiles
    refinedSheetMesh.C

\*---------------------------------------------------------------------------*/

#ifndef refinedSheetMesh_H
#define refinedSheetMesh_H

#include "sheetRefinement.H"
#include "sheetStateMap.H"
#include "fvMesh.H"
#include "faMesh.H"
#include "IOobjectList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class refinedSheetMesh Declaration
\*---------------------------------------------------------------------------*/

class refinedSheetMesh
{
    // Private Data

        //- The sheet before the event
        const fvMesh& mesh_;
        const faMesh& aMesh_;

        //- Reference and current positions of its nodes [m]
        const pointField X0_;
        const pointField x_;

        //- Refinement level of every face before the event
        labelList level_;

        //- Faces marked for splitting
        boolList marked_;
        label nMarked_;

        //- The refined sheet (nodes numbered as by sheetRefinement::refine)
        faceList newFaces_;
        labelList newLevel_;
        labelList faceParent_;
        List<sheetRefinement::nodeWeightList> weights_;
        label nSplit_;
        pointField X0n_;
        pointField xn_;

        //- The rebuilt meshes
        autoPtr<polyMesh> newMeshPtr_;
        autoPtr<faMesh> newAMeshPtr_;

        //- Sheet volumes sum(h0 A0) and sum(h A) before and after [m^3]
        scalar V0Before_, V0After_, VBefore_, VAfter_;


    // Private Member Functions

        //- Map the area fields of one type onto the refined faMesh, write
        template<class Type>
        void mapAreaFields(const IOobjectList& objects) const;


public:

    // Constructors

        //- Mark the faces of the sheet at the reference and current
        //  positions of its nodes
        refinedSheetMesh
        (
            const fvMesh& mesh,
            const faMesh& aMesh,
            const sheetRefinement& refinement,
            const pointField& X0,
            const pointField& x
        );

        //- No copy construct
        refinedSheetMesh(const refinedSheetMesh&) = delete;

        //- No copy assignment
        void operator=(const refinedSheetMesh&) = delete;


    // Member Functions

        //- Number of marked faces
        label nMarked() const
        {
            return nMarked_;
        }

        //- Split the marked faces; the sheet volumes with the faces'
        //  reference thickness h0 and the thickness field h of the time
        void refine(const sheetRefinement& refinement, const scalarField& h0);

        //- Rebuild and write the volume mesh, the faMesh and the area
        //  fields into the time of the mesh
        void write();

        //- The map of the event for the restart state (after write)
        sheetStateMap stateMap() const;

        //- Append the line of the event to dir/faces.dat
        void writeEvent(const fileName& dir) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
