/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    sprayGranuleFoam

Description
    Drying of a droplet of ceramic suspension (Breinlinger, Hashibon, Kraft,
    J. Am. Ceram. Soc. 98 (2015) 1778): two incompressible phases with VoF
    interface capturing and CSF surface tension (interFoam's PISO loop), the
    evaporation source of eq. 5 in the alpha equation, and a colliding DEM
    cloud whose coupling forces act back on the momentum equation as cell
    averages (eq. 11).

    One time step:
    1. time-step control (Courant, interface Courant, capillary waves,
       evaporating interface speed);
    2. the cloud: parcels take alpha at their position, then DEM sub-cycles
       with the contact law and the coupling forces;
    3. alpha with the evaporation source (MULES, bounded), mixture update;
    4. PISO: momentum with surface tension and the cloud's source, pressure.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "profiling.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "sprayGranuleCloud.H"
#include "evaporationModel.H"
#include "interfaceCurvature.H"
#include "cloudCoupling.H"
#include "stabilityChecks.H"
#include "granuleMotion.H"
#include "rigidLiquidCorrection.H"
#include "checkInjectionPositions.H"
#include "checkedRead.H"
#include "heapSettings.H"
#include <chrono>
#include <ctime>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    // Before the first field: the fluid step's temporaries reuse the heap
    const bool heapKept = sprayGranule::keepFreedMemory();

    argList::addNote
    (
        "Drying of a droplet of ceramic suspension: VoF two-phase flow with"
        " an evaporation source, coupled to a colliding DEM cloud"
        " (Breinlinger et al. 2015)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    Info<< "Allocator: "
        << (
               heapKept
             ? "freed memory kept for reuse (heapSettings.H)"
             : "glibc's defaults (SPRAYGRANULE_MALLOC_DEFAULTS)"
           )
        << nl << endl;
    #include "checkStartTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "initContinuityErrs.H"
    #include "createFields.H"
    #include "createAlphaFluxes.H"
    #include "createEvaporation.H"
    #include "createCloud.H"
    #include "createTimeStepLimits.H"
    #include "createSurfaceTension.H"

    turbulence->validate();

    if (!LTS)
    {
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
    }

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "alphaCourantNo.H"
        #include "setDeltaT.H"

        ++runTime;
        #include "writeCompleteClear.H"

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // Each part's time in <time>/uniform/profiling (controlDict
        // 'profiling { active true; }'): the tutorial README's profile
        {
            addProfiling(cloud, "sprayGranuleFoam::cloud");
            #include "evolveCloud.H"
        }
        {
            addProfiling(evaporation, "sprayGranuleFoam::evaporation");
            #include "evaporationCorrect.H"
        }

        while (pimple.loop())
        {
            {
                addProfiling(alpha, "sprayGranuleFoam::alpha");
                #include "alphaControls.H"
                #include "alphaEqnSubCycle.H"

                mixture.correct();
                mu = mixture.mu();
            }

            if (pimple.frozenFlow())
            {
                continue;
            }

            {
                addProfiling(surfaceTension, "sprayGranuleFoam::surfaceTension");
                #include "surfaceTensionForce.H"
            }

            {
                addProfiling(momentum, "sprayGranuleFoam::UEqn");
                #include "UEqn.H"

                while (pimple.correct())
                {
                    addProfiling(pressure, "sprayGranuleFoam::pEqn");
                    #include "pEqn.H"
                }
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        {
            addProfiling(reports, "sprayGranuleFoam::reportsAndChecks");

            // The particles' share of the carrier's velocity change under
            // the semi-implicit drag coupling (exact momentum exchange)
            if (cloudPtr.valid())
            {
                coupling.correctParticles(cloudPtr(), U);
            }

            #include "evaporationReport.H"
            #include "momentumReport.H"
            stability.check(alpha1, U, cloudPtr.get(), sigmaConst.value());
        }

        {
            addProfiling(write, "sprayGranuleFoam::write");
            runTime.write();
            #include "writeCompleteMark.H"
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
