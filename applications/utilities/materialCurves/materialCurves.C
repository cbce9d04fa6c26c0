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
    materialCurves

Group
    grpFormFlowUtilities

Description
    Check a material card before a run: evaluate every model family of
    constant/materialProperties outside any CFD loop and write the curves a
    user compares with data sheets, as CSV tables in
    postProcessing/materialCurves/, then plot them (PNG) with
    scripts/plotMaterialCurves.

    - density.csv, moltenForm.csv:       rho(p, T), psi; Tait's molten form
    - viscosity.csv, zeroShearViscosity.csv: eta(T, shear rate, p)
    - crystallisation*.csv:              K(T), X(t) isothermal and cooling
    - thermal.csv:                       Cp(T), kappa(T)
    - fibreShear.csv, closureStates.csv: A(t) in simple shear, closures
    - solidState.csv:                    uniaxial stretch response
    - hyperelastic.csv:                  uniaxial/equibiaxial/planar stress

    The sampling of each family is set in the optional
    system/materialCurvesDict, one sub-dictionary per family (see the
    README of each library); every entry has a default.

Usage
    \b materialCurves [OPTION]

    Options:
      - \par -dict \<file\>
        Alternative materialCurvesDict

      - \par -noPlot
        Write the CSV tables only

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "numberScan.H"
#include "caseLock.H"
#include "keywordCheck.H"
#include "HashTable.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "polymerMaterial.H"
#include "materialCurves.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write CSV tables and plots of every model of the material card"
        " constant/materialProperties"
    );
    argList::noParallel();
    argList::addOption("dict", "file", "Alternative materialCurvesDict");
    argList::addBoolOption("noPlot", "Write the CSV tables only");

    #include "setRootCase.H"

    // Numbers beyond a double in the case's files (a sigFpe in OpenFOAM's
    // reader), then the case's lock: no second run writes into it
    formFlow::numberScan::checkCase(args);
    formFlow::caseLock caseLock(args);
    #include "createTime.H"

    const word dictName("materialCurvesDict");
    #include "setSystemRunTimeDictionaryIO.H"

    IOobject curvesIO(dictIO);
    curvesIO.readOpt() = IOobject::READ_IF_PRESENT;
    const IOdictionary curvesDict(curvesIO);

    // An unknown entry (a typo) is an error naming the nearest one
    {
        const HashTable<wordList> families
        {
            {"equationOfState", {"Tmin", "Tmax", "points", "pressures"}},
            {
                "viscosity",
                {
                    "Tmin", "Tmax", "TPoints", "points", "pressure",
                    "shearRateMin", "shearRateMax", "temperatures"
                }
            },
            {
                "crystallisation",
                {
                    "Tstart", "Tend", "coolingRates", "isothermalDuration",
                    "isothermalTemperatures", "points", "steps"
                }
            },
            {"thermal", {"Tmin", "Tmax", "points"}},
            {
                "fibreOrientation",
                {"A0", "duration", "shearRate", "steps", "velocityGradient"}
            },
            {
                "solidState",
                {
                    "Fmolten", "X", "points", "sigmaMolten", "stretchMin",
                    "stretchMax"
                }
            },
            {"hyperelastic", {"angles", "points", "states", "stretchMax"}}
        };
        formFlow::keywordCheck::check(curvesDict, families.sortedToc());
        forAllConstIters(families, iter)
        {
            if (curvesDict.isDict(iter.key()))
            {
                formFlow::keywordCheck::check
                (
                    curvesDict.subDict(iter.key()),
                    iter.val()
                );
            }
        }
    }

    const polymerMaterial material(runTime);

    // Every family of the card constructed (its entries checked) before
    // anything is written
    if (material.has("equationOfState"))
    {
        material.eos();
    }
    if (material.has("viscosity"))
    {
        material.viscosity();
    }
    if (material.has("crystallisation"))
    {
        material.crystallisation();
    }
    if (material.has("thermal"))
    {
        material.thermal();
    }
    if (material.has("fibreOrientation"))
    {
        material.fibreOrientation();
    }
    if (material.has("solidState"))
    {
        material.solidState();
    }
    if (material.has("hyperelastic"))
    {
        material.hyperelastic();
    }

    // Density and viscosity over the curves' grids, before anything is
    // written
    if (material.has("equationOfState"))
    {
        materialCurves::checkEquationOfState
        (
            material.eos(),
            material,
            curvesDict.subOrEmptyDict("equationOfState")
        );
    }
    if (material.has("viscosity"))
    {
        materialCurves::checkViscosity
        (
            material.viscosity(),
            material,
            curvesDict.subOrEmptyDict("viscosity")
        );
    }
    materialCurves::checkFibreOrientation
    (
        curvesDict.subOrEmptyDict("fibreOrientation")
    );

    const fileName outputDir
    (
        runTime.globalPath()/"postProcessing"/"materialCurves"
    );
    mkDir(outputDir);

    Info<< nl << "Material card " << material.objectPath() << nl
        << "Writing curves to " << outputDir << nl << endl;

    label nFamilies = 0;

    if (material.has("equationOfState"))
    {
        materialCurves::writeEquationOfState
        (
            material.eos(),
            curvesDict.subOrEmptyDict("equationOfState"),
            outputDir
        );
        ++nFamilies;
    }

    if (material.has("viscosity"))
    {
        materialCurves::writeViscosity
        (
            material.viscosity(),
            curvesDict.subOrEmptyDict("viscosity"),
            outputDir
        );
        ++nFamilies;
    }

    if (material.has("crystallisation"))
    {
        materialCurves::writeCrystallisation
        (
            material.crystallisation(),
            curvesDict.subOrEmptyDict("crystallisation"),
            outputDir
        );
        ++nFamilies;
    }

    if (material.has("thermal"))
    {
        materialCurves::writeThermal
        (
            material.thermal(),
            curvesDict.subOrEmptyDict("thermal"),
            outputDir
        );
        ++nFamilies;
    }

    if (material.has("fibreOrientation"))
    {
        materialCurves::writeFibreOrientation
        (
            material.fibreOrientation(),
            curvesDict.subOrEmptyDict("fibreOrientation"),
            outputDir
        );
        ++nFamilies;
    }

    if (material.has("solidState"))
    {
        materialCurves::writeSolidState
        (
            material.solidState(),
            curvesDict.subOrEmptyDict("solidState"),
            outputDir
        );
        ++nFamilies;
    }

    if (material.has("hyperelastic"))
    {
        materialCurves::writeHyperelastic
        (
            material.hyperelastic(),
            curvesDict.subOrEmptyDict("hyperelastic"),
            outputDir
        );
        ++nFamilies;
    }

    if (!nFamilies)
    {
        FatalIOErrorInFunction(material)
            << "No model family found in " << material.objectPath() << nl
            << "    Expected one or more of: equationOfState viscosity"
            << " crystallisation thermal fibreOrientation solidState"
            << " hyperelastic" << nl
            << exit(FatalIOError);
    }

    Info<< nl << "Wrote the curves of " << nFamilies << " model families"
        << endl;

    if (!args.found("noPlot"))
    {
        const fileName plotter
        (
            getEnv("FORMFLOW_DIR")/"scripts"/"plotMaterialCurves"
        );
        if (isFile(plotter))
        {
            const string command
            (
                "python3 '" + plotter + "' '" + outputDir + "'"
            );
            Info<< "Plotting: " << command.c_str() << endl;
            if (Foam::system(command) != 0)
            {
                WarningInFunction
                    << "Plotting failed; the CSV tables are written" << endl;
            }
        }
        else
        {
            WarningInFunction
                << "No plotter at " << plotter
                << " (source etc/bashrc); CSV tables only" << endl;
        }
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
