/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    granulePack

Description
    Fill a sphere (the drop) with non-overlapping particles at a target
    solid volume fraction, reproducibly from a seed, with monodisperse or
    log-normal sizes, and write them as the positions file of a
    manualInjection model plus a diameters file:

        constant/<name>            vectorField of the centres [m]
        constant/<name>Diameters   scalarField of the diameters [m]

    Methods (see granuleGeometry/spherePacking.H): random (grow-and-relax
    with a cell list; reaches 0.6), sc and fcc lattices (touching spheres,
    fraction set by the lattice). -innerRadius makes a hollow shell.
    Fatal errors: a fraction above 0.64 (random close packing), a drop that
    does not fit the bounding box of constant/polyMesh/points (skipped with
    -noMeshCheck), a particle that does not fit the drop.

Usage
    \verbatim
    granulePack -radius 250e-6 -centre '(5e-4 5e-4 5e-4)' \
        -diameter 20e-6 -fraction 0.3 [-sigma 0.2] [-seed 1] \
        [-method random] [-innerRadius 0] [-name kinematicCloudPositions]
        [-diameter2 4e-6 -share2 0.1 [-name2 kinematicCloudPositions2]]
    \endverbatim

    With manualInjection, give the same diameter in its sizeDistribution
    (fixedValue) for a monodisperse packing: manualInjection draws sizes
    itself and cannot read the diameters file.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOField.H"
#include "pointIOField.H"
#include "polyMesh.H"
#include "boundBox.H"
#include "clockTime.H"
#include "spherePacking.H"
#include "DynamicList.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- constant/<name> (positions) and constant/<name>Diameters
void writePacking
(
    const Time& runTime,
    const word& name,
    pointField& positions,
    scalarField& diameters
)
{
    IOField<vector> posIO
    (
        IOobject
        (
            name,
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        std::move(positions)
    );
    IOField<scalar> dIO
    (
        IOobject
        (
            name + "Diameters",
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        std::move(diameters)
    );
    posIO.write();
    dIO.write();

    Info<< "Wrote " << posIO.objectPath() << nl
        << "      " << dIO.objectPath() << nl;
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fill a sphere with non-overlapping particles at a solid fraction;"
        " write constant/<name> (positions) and constant/<name>Diameters"
    );
    argList::noParallel();

    argList::addOption("radius", "R", "Drop radius [m] (required)");
    argList::addOption("centre", "(x y z)", "Drop centre [m] (default: 0)");
    argList::addOption("diameter", "d", "(Median) diameter [m] (required)");
    argList::addOption
    (
        "fraction", "phi", "Target solid fraction, <= 0.64 (default 0.3)"
    );
    argList::addOption
    (
        "sigma", "s", "Std. dev. of ln(d), log-normal sizes (default 0)"
    );
    argList::addOption
    (
        "diameter2", "d2", "Second diameter of a bimodal mixture [m]"
    );
    argList::addOption
    (
        "share2", "f", "Share of the solid volume in -diameter2 (default 0.5)"
    );
    argList::addOption
    (
        "name2", "word", "Positions file of -diameter2 (default <name>2)"
    );
    argList::addOption("innerRadius", "Ri", "Hollow core radius (default 0)");
    argList::addOption("method", "word", "random | jittered | sc | fcc (default random)");
    argList::addOption("seed", "label", "Random seed (default 1)");
    argList::addOption("maxSweeps", "label", "Relaxation limit (100000)");
    argList::addOption
    (
        "name", "word", "Positions file (default kinematicCloudPositions)"
    );
    argList::addBoolOption
    (
        "noMeshCheck", "Do not check the drop against the mesh bounds"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    granuleGeometry::packingSpec spec;
    spec.radius = args.get<scalar>("radius");
    spec.diameter = args.get<scalar>("diameter");
    spec.centre = args.getOrDefault<point>("centre", Zero);
    spec.solidFraction = args.getOrDefault<scalar>("fraction", 0.3);
    spec.sigmaLn = args.getOrDefault<scalar>("sigma", 0);
    spec.innerRadius = args.getOrDefault<scalar>("innerRadius", 0);
    spec.diameter2 = args.getOrDefault<scalar>("diameter2", 0);
    spec.volumeShare2 = args.getOrDefault<scalar>("share2", 0.5);
    if (args.found("diameter2") && spec.diameter2 <= 0)
    {
        FatalErrorInFunction
            << "-diameter2 must be > 0, got " << spec.diameter2
            << exit(FatalError);
    }
    if (args.found("share2") && !args.found("diameter2"))
    {
        FatalErrorInFunction
            << "-share2 without -diameter2" << exit(FatalError);
    }
    spec.method = args.getOrDefault<word>("method", "random");
    spec.seed = args.getOrDefault<label>("seed", 1);
    spec.maxSweeps = args.getOrDefault<label>("maxSweeps", 100000);
    const word name =
        args.getOrDefault<word>("name", "kinematicCloudPositions");
    const word name2 = args.getOrDefault<word>("name2", name + "2");
    if (spec.diameter2 > 0 && name2 == name)
    {
        FatalErrorInFunction
            << "-name2 must differ from -name (" << name << ")"
            << exit(FatalError);
    }

    if (spec.solidFraction > granuleGeometry::maxRandomFraction)
    {
        FatalErrorInFunction
            << "-fraction " << spec.solidFraction << " exceeds "
            << granuleGeometry::maxRandomFraction
            << ", the random close packing of spheres: not reachable"
            << exit(FatalError);
    }

    if (!args.found("noMeshCheck"))
    {
        // The drop must lie inside the mesh: injected parcels outside it
        // would be lost (manualInjection: FatalError or ignoreOutOfBounds)
        IOobject io
        (
            "points",
            runTime.findInstance(polyMesh::meshSubDir, "points"),
            polyMesh::meshSubDir,
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (!io.typeHeaderOk<pointIOField>(true))
        {
            FatalErrorInFunction
                << "No mesh points in " << io.objectPath()
                << ": run blockMesh first, or use -noMeshCheck"
                << exit(FatalError);
        }
        const boundBox meshBb(pointIOField(io), false);
        const boundBox dropBb
        (
            spec.centre - vector::one*spec.radius,
            spec.centre + vector::one*spec.radius
        );
        if (!meshBb.contains(dropBb))
        {
            FatalErrorInFunction
                << "The drop (centre " << spec.centre << ", radius "
                << spec.radius << ", bounds " << dropBb
                << ") does not fit the mesh bounds " << meshBb
                << exit(FatalError);
        }
    }

    Info<< "Packing a sphere of radius " << spec.radius << " at "
        << spec.centre;
    if (spec.innerRadius > 0)
    {
        Info<< " (hollow, inner radius " << spec.innerRadius << ")";
    }
    Info<< nl << "    method " << spec.method << ", diameter "
        << spec.diameter << ", sigma(ln d) " << spec.sigmaLn
        << ", target fraction " << spec.solidFraction << ", seed "
        << spec.seed << nl;
    if (spec.diameter2 > 0)
    {
        Info<< "    second diameter " << spec.diameter2 << ", share of the"
            << " solid volume " << spec.volumeShare2 << nl;
    }

    clockTime timer;
    pointField positions;
    scalarField diameters;
    const granuleGeometry::packingStats stats =
        granuleGeometry::packSphere(spec, positions, diameters);
    const scalar elapsed = timer.elapsedTime();

    Info<< "    particles         " << stats.nParticles << nl
        << "    achieved fraction " << stats.solidFraction << nl
        << "    smallest gap/d    " << stats.minGap << nl
        << "    relaxation sweeps " << stats.sweeps << nl
        << "    time              " << elapsed << " s" << nl;

    // Gaps are ~1e-4 d: the default 6 digits could round them into overlaps
    IOstream::defaultPrecision(max(IOstream::defaultPrecision(), 12u));

    // Bimodal: the second size into its own files (one size per
    // manualInjection model)
    pointField positions2;
    scalarField diameters2;
    if (spec.diameter2 > 0)
    {
        DynamicList<point> x1, x2;
        DynamicList<scalar> d1, d2;
        forAll(positions, i)
        {
            // Exact: packSphere assigns one of the two values, unchanged
            if (diameters[i] == spec.diameter2)
            {
                x2.append(positions[i]);
                d2.append(diameters[i]);
            }
            else
            {
                x1.append(positions[i]);
                d1.append(diameters[i]);
            }
        }
        positions.transfer(x1);
        diameters.transfer(d1);
        positions2.transfer(x2);
        diameters2.transfer(d2);
        Info<< "    of diameter " << spec.diameter << ": "
            << positions.size() << ", of diameter " << spec.diameter2
            << ": " << positions2.size() << nl;
    }

    // Every file is written only once the packing is complete
    writePacking(runTime, name, positions, diameters);
    if (spec.diameter2 > 0)
    {
        writePacking(runTime, name2, positions2, diameters2);
    }

    Info<< nl << "End" << nl;

    return 0;
}


// ************************************************************************* //
