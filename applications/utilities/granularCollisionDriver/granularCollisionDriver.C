/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    granularCollisionDriver

Description
    Pure-DEM driver for the project's cloud (sprayGranuleCloud) in a carrier
    at rest, like OpenFOAM's icoUncoupledKinematicParcelFoam: no fluid
    solution, so the collision model (granularCollision, or pairCollision
    with granularContact or pairSpringSliderDashpot) is the whole cost. Used
    by validation/performance to compare the engine with the stock path on
    the same cloud type, and to time both.

    Reads constant/transportProperties (rhoInf [kg/m^3], nu [m^2/s]),
    constant/g and 0/U. Prints, every fluid step, one line
        DEM t <time> parcels <n> KE <linear kinetic energy [J]>
            contacts <pairs touching> xMean <mean position x y z [m]>
            evolve <wall-clock time in evolve() so far [s]>
            evolveCpu <CPU time of the process in evolve() so far [s]>
            cpuSum <the same summed over the processors [s]>
            mass <total mass of the parcels [kg]>
    (all summed over the processors, the times the largest of them)
    (the CPU time is the fair measure on a shared machine).
    (contacts: pairs with a collision record, i.e. touching at the last
    evaluation, as PairCollision and granularCollision both leave them) and
    at the end the wall-clock time spent in evolve() and the peak resident
    memory (VmHWM) summed over the processors.

Usage
    \verbatim
    granularCollisionDriver [-case dir] [-parallel]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sprayGranuleCloud.H"
#include "IFstream.H"
#include <chrono>
#include <string>
#include <ctime>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Pure-DEM driver of the sprayGranuleCloud in a carrier at rest"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "readGravitationalAcceleration.H"

    IOdictionary transportProperties
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    );

    const dimensionedScalar rhoInf("rhoInf", dimDensity, transportProperties);
    const dimensionedScalar nu("nu", dimViscosity, transportProperties);

    volVectorField U
    (
        IOobject
        (
            "U",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    );

    volScalarField rho
    (
        IOobject("rho", runTime.timeName(), mesh),
        mesh,
        rhoInf
    );

    volScalarField mu
    (
        IOobject("mu", runTime.timeName(), mesh),
        mesh,
        rhoInf*nu
    );

    sprayGranuleCloud cloud("kinematicCloud", rho, U, mu, g);

    scalar evolveTime = 0;
    scalar evolveCpu = 0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        cloud.evolve();
        evolveCpu += scalar(std::clock() - c0)/CLOCKS_PER_SEC;
        evolveTime +=
            std::chrono::duration<scalar>
            (
                std::chrono::steady_clock::now() - t0
            ).count();

        scalar KE = 0;
        scalar mass = 0;
        vector xSum(Zero);
        label nRecords = 0;
        for (const sprayGranuleCloud::parcelType& p : cloud)
        {
            KE += 0.5*p.mass()*magSqr(p.U());
            mass += p.nParticle()*p.mass();
            xSum += p.position();
            nRecords += p.collisionRecords().pairRecords().size();
        }

        // Over all processors: a pair across two has a record on each
        // side, as a pair on one
        label nParcels = cloud.size();
        reduce(nParcels, sumOp<label>());
        reduce(KE, sumOp<scalar>());
        reduce(mass, sumOp<scalar>());
        reduce(xSum, sumOp<vector>());
        reduce(nRecords, sumOp<label>());
        const scalar evolveMax = returnReduce(evolveTime, maxOp<scalar>());
        const scalar cpuMax = returnReduce(evolveCpu, maxOp<scalar>());
        const scalar cpuSum = returnReduce(evolveCpu, sumOp<scalar>());

        // Enough digits to compare two paths step by step; the times are
        // the largest over the processors, cpuSum their sum
        Info<< setprecision(12) << "DEM t " << runTime.value()
            << " parcels " << nParcels
            << " KE " << KE
            << " contacts " << nRecords/2
            << " xMean " << xSum.x()/max(nParcels, 1)
            << ' ' << xSum.y()/max(nParcels, 1)
            << ' ' << xSum.z()/max(nParcels, 1)
            << " evolve " << evolveMax
            << " evolveCpu " << cpuMax
            << " cpuSum " << cpuSum
            << " mass " << mass
            << setprecision(IOstream::defaultPrecision()) << endl;

        runTime.write();
    }

    // Peak resident memory of every processor (VmHWM, kB)
    label hwm = 0;
    {
        IFstream status("/proc/self/status");
        string line;
        while (status.good() && status.getLine(line))
        {
            if (line.find("VmHWM:") == 0)
            {
                hwm = std::stol(line.substr(6));
            }
        }
    }
    const label hwmSum = returnReduce(hwm, sumOp<label>());
    Info<< "VmHWM " << hwmSum << " kB over " << Pstream::nProcs()
        << " processors" << nl;

    Info<< "evolveTime " << evolveTime << " s" << nl
        << "ExecutionTime " << runTime.elapsedCpuTime() << " s" << nl
        << "End\n" << endl;

    return 0;
}


// ************************************************************************* //
