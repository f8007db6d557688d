/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    granuleAnalysis

Description
    Morphology of the granule in a lagrangian cloud (section 2.6 of
    Breinlinger et al. 2015): packing density on the convex hull of the
    particle centres shifted outwards by s*r, Voronoi local solid fraction
    V_p/V_voronoi and local porosity V_voronoi/V_p, the radial profile of
    local solid fraction about the centre of mass, and the extents of the
    dense shell and the porous core. Definitions and the threshold rule:
    src/sprayGranule/granuleGeometry/granuleGeometry.H.

    Reads the cloud's positions and its field d (one particle per parcel,
    nParticle 1) at the selected times; with -parallel each processor reads
    its part and the master gathers and analyses them. -positions analyses a
    granulePack output (constant/<name>, constant/<name>Diameters) instead.

    Writes, per time, in postProcessing/granuleAnalysis/<time>/:
        summary.csv    N, packing density, hull volume, shell and core, and
                       the packing density of the largest cluster of
                       touching particles (the granule without the ones
                       that came off it; -clusterTolerance)
        profile.csv    shell radii, count, solid fraction, porosity
        particles.csv  per particle: radius from the centre, d, Voronoi
                       volume, local solid fraction, local porosity, wall cut
        profile.png    the radial profile (python3 matplotlib)
    and postProcessing/granuleAnalysis/timeSeries.csv (+ packingDensity.png)
    from all the times analysed so far.

    Without -time or -latestTime every time is analysed and times without
    the cloud (before the injection) are skipped; a time chosen explicitly
    must have it. All times are read and analysed before anything is
    written, and each time's folder is written under a temporary name and
    then renamed: a bad input (no cloud, fewer than 4 particles, a
    decomposed case without -parallel) stops the run with a message, a
    non-zero exit and no output.

Usage
    \verbatim
    granuleAnalysis [-latestTime | -time '0.1:0.2'] [-parallel]
        [-cloud kinematicCloud] [-shift 0.5] [-shiftMethod normal]
        [-wall hull] [-width <m>] [-threshold 0.75] [-minCount 10]
        [-includeBoundary] [-clusterTolerance 0.02] [-positions <name>]
        [-noPlot]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "timeSelector.H"
#include "Time.H"
#include "polyMesh.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "clockTime.H"
#include "ListListOps.H"
#include "mathematicalConstants.H"
#include "granuleGeometry.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- One granule to analyse: its label (time name) and particles
struct granuleCase
{
    word name;
    scalar time = 0;
    pointField x;
    scalarField d;
    granuleGeometry::analysisResult res;
    scalar runTimeSec = 0;

    //- The largest cluster of touching particles and its packing density
    //  (granuleGeometry::largestCluster)
    label nCluster = 0;
    scalar clusterDensity = 0;
};


//- Read the cloud at the current time; gathered on the master
bool readCloud
(
    const polyMesh& mesh,
    const word& cloudName,
    pointField& x,
    scalarField& d
)
{
    const fileName cloudDir =
        mesh.time().timePath()/cloud::prefix/cloudName;
    const bool found = returnReduce(isDir(cloudDir), orOp<bool>());
    if (!found)
    {
        return false;
    }

    passiveParticleCloud cloud(mesh, cloudName, false);
    IOField<scalar> dField
    (
        cloud.fieldIOobject("d", IOobject::READ_IF_PRESENT),
        cloud.size() > 0
    );

    if (dField.size() != cloud.size())
    {
        FatalErrorInFunction
            << "Cloud " << cloudName << " at time " << mesh.time().timeName()
            << " has " << cloud.size() << " parcels but " << dField.size()
            << " diameters (field d in " << cloudDir << ")"
            << exit(FatalError);
    }

    pointField localX(cloud.size());
    label i = 0;
    for (const passiveParticle& p : cloud)
    {
        localX[i++] = p.position();
    }

    List<pointField> allX(Pstream::nProcs());
    List<scalarField> allD(Pstream::nProcs());
    allX[Pstream::myProcNo()] = localX;
    allD[Pstream::myProcNo()] = dField;
    Pstream::gatherList(allX);
    Pstream::gatherList(allD);

    if (Pstream::master())
    {
        x = ListListOps::combine<pointField>(allX, accessOp<pointField>());
        d = ListListOps::combine<scalarField>(allD, accessOp<scalarField>());
    }

    return true;
}


void writeSummary
(
    const fileName& file,
    const granuleCase& g,
    const granuleGeometry::analysisOptions& opts
)
{
    const granuleGeometry::analysisResult& r = g.res;
    OFstream os(file);
    os.precision(10);
    os  << "time,nParticles,packingDensity,particleVolume,hullVolume,"
        << "shiftFactor,shiftMethod,wall,shellWidth,threshold,phiRef,"
        << "outerRadius,coreRadius,shellThickness,nBoundaryCells,"
        << "meanLocalSolidFraction,centreX,centreY,centreZ,runtime_s,"
        << "nCluster,packingDensityCluster,clusterTolerance" << nl;

    // Mean of V_p/V_voronoi over interior cells
    scalar meanPhi = 0;
    label n = 0;
    forAll(g.x, i)
    {
        if (!r.cells.boundary[i] && r.cells.volume[i] > 0)
        {
            meanPhi +=
                constant::mathematical::pi/6*pow3(g.d[i])/r.cells.volume[i];
            ++n;
        }
    }
    meanPhi /= max(n, 1);

    const point& c = r.packing.centre;
    os  << g.name << ',' << g.x.size() << ',' << r.packing.density << ','
        << r.packing.particleVolume << ',' << r.packing.hullVolume << ','
        << opts.shiftFactor << ','
        << granuleGeometry::shiftMethodName(opts.method) << ','
        << (opts.sphereWall ? "sphere" : "hull") << ','
        << r.profile.width << ',' << opts.threshold << ','
        << r.extents.reference << ',' << r.extents.outerRadius << ','
        << r.extents.coreRadius << ',' << r.extents.shellThickness << ','
        << r.cells.nBoundary << ',' << meanPhi << ','
        << c.x() << ',' << c.y() << ',' << c.z() << ','
        << g.runTimeSec << ',' << g.nCluster << ',' << g.clusterDensity << ','
        << opts.clusterTolerance << nl;
}


void writeProfile(const fileName& file, const granuleCase& g)
{
    const granuleGeometry::radialProfile& p = g.res.profile;
    OFstream os(file);
    os.precision(10);
    os  << "rInner,rOuter,rMid,nParticles,solidFraction,porosity" << nl;
    forAll(p.rMid, k)
    {
        os  << k*p.width << ',' << (k + 1)*p.width << ',' << p.rMid[k] << ','
            << p.count[k] << ',' << p.solidFraction[k] << ','
            << (p.solidFraction[k] > 0 ? 1/p.solidFraction[k] : 0) << nl;
    }
}


void writeParticles(const fileName& file, const granuleCase& g)
{
    const granuleGeometry::analysisResult& r = g.res;
    OFstream os(file);
    os.precision(10);
    os  << "x,y,z,d,radius,voronoiVolume,localSolidFraction,"
        << "localPorosity,boundary" << nl;
    forAll(g.x, i)
    {
        const scalar vp = constant::mathematical::pi/6*pow3(g.d[i]);
        const scalar vv = r.cells.volume[i];
        os  << g.x[i].x() << ',' << g.x[i].y() << ',' << g.x[i].z() << ','
            << g.d[i] << ',' << mag(g.x[i] - r.packing.centre) << ','
            << vv << ',' << (vv > 0 ? vp/vv : 0) << ',' << vv/vp << ','
            << (r.cells.boundary[i] ? 1 : 0) << nl;
    }
}


//- timeSeries.csv from every <time>/summary.csv below dir
void writeTimeSeries(const fileName& dir)
{
    const fileNameList subDirs = readDir(dir, fileName::DIRECTORY);
    List<Tuple2<scalar, string>> rows;
    string header;
    for (const fileName& sub : subDirs)
    {
        scalar t = 0;
        if (!readScalar(sub, t) || !isFile(dir/sub/"summary.csv"))
        {
            continue;
        }
        IFstream is(dir/sub/"summary.csv");
        string line;
        is.getLine(header);
        is.getLine(line);
        rows.append(Tuple2<scalar, string>(t, line));
    }
    if (rows.empty())
    {
        return;
    }
    Foam::sort
    (
        rows,
        [](const Tuple2<scalar, string>& a, const Tuple2<scalar, string>& b)
        {
            return a.first() < b.first();
        }
    );
    OFstream os(dir/"timeSeries.csv");
    os  << header.c_str() << nl;
    for (const auto& r : rows)
    {
        os  << r.second().c_str() << nl;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Packing density (hull of shifted centres), Voronoi local solid"
        " fraction, radial profile, dense shell and porous core of the"
        " granule in a lagrangian cloud; CSV and PNG per time in"
        " postProcessing/granuleAnalysis"
    );
    timeSelector::addOptions(true, false);
    argList::addOption("cloud", "name", "Cloud name (default kinematicCloud)");
    argList::addOption
    (
        "shift", "s", "Hull points move out by s*r (default 0.5)"
    );
    argList::addOption
    (
        "shiftMethod", "word", "normal (hull vertex normals) | radial"
    );
    argList::addOption("wall", "word", "Voronoi wall: hull (default) | sphere");
    argList::addOption
    (
        "width", "m", "Shell width of the profile (default: mean diameter)"
    );
    argList::addOption
    (
        "threshold", "t",
        "Dense where the shell's solid fraction >= t times the densest"
        " shell's (default 0.75)"
    );
    argList::addOption
    (
        "minCount", "n", "Fewest particles of a shell in the rule (10)"
    );
    argList::addBoolOption
    (
        "includeBoundary", "Count wall-cut Voronoi cells in the profile"
    );
    argList::addOption
    (
        "positions", "name",
        "Analyse constant/<name> and constant/<name>Diameters (granulePack)"
        " instead of a cloud"
    );
    argList::addOption
    (
        "clusterTolerance", "f",
        "Particles touch (largest cluster) when their gap is below f times"
        " the sum of their radii (default 0.02)"
    );
    argList::addBoolOption("noPlot", "Do not make the PNG plots");

    #include "setRootCase.H"
    #include "createTime.H"

    granuleGeometry::analysisOptions opts;
    opts.shiftFactor = args.getOrDefault<scalar>("shift", 0.5);
    opts.method = granuleGeometry::shiftMethodFromName
    (
        args.getOrDefault<word>("shiftMethod", "normal")
    );
    const word wall = args.getOrDefault<word>("wall", "hull");
    if (wall != "hull" && wall != "sphere")
    {
        FatalErrorInFunction
            << "-wall " << wall << ": valid walls are (hull sphere)"
            << exit(FatalError);
    }
    opts.sphereWall = (wall == "sphere");
    opts.shellWidth = args.getOrDefault<scalar>("width", 0);
    opts.threshold = args.getOrDefault<scalar>("threshold", 0.75);
    opts.minCount = args.getOrDefault<label>("minCount", 10);
    opts.includeBoundary = args.found("includeBoundary");
    opts.clusterTolerance = args.getOrDefault<scalar>("clusterTolerance", 0.02);
    if (opts.shiftFactor < 0 || opts.threshold <= 0 || opts.threshold >= 1)
    {
        FatalErrorInFunction
            << "-shift >= 0 and 0 < -threshold < 1 required, got "
            << opts.shiftFactor << " and " << opts.threshold
            << exit(FatalError);
    }

    const word cloudName =
        args.getOrDefault<word>("cloud", "kinematicCloud");

    DynamicList<granuleCase> cases;

    // 1. Read everything: a bad input stops before anything is written
    if (args.found("positions"))
    {
        if (Pstream::parRun())
        {
            FatalErrorInFunction
                << "-positions reads constant/ of the undecomposed case:"
                << " run it without -parallel" << exit(FatalError);
        }
        const word name = args.get<word>("positions");
        granuleCase g;
        g.name = name;
        for (const word& f : wordList({name, word(name + "Diameters")}))
        {
            if (!isFile(runTime.path()/runTime.constant()/f))
            {
                FatalErrorInFunction
                    << "No file " << runTime.path()/runTime.constant()/f
                    << " (run granulePack first)" << exit(FatalError);
            }
        }
        IOobject io
        (
            name, runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        g.x = IOField<vector>(io);
        io.rename(name + "Diameters");
        g.d = IOField<scalar>(io);
        cases.append(g);
    }
    else
    {
        instantList timeDirs = timeSelector::select0(runTime, args);

        const bool decomposed =
            !Pstream::parRun() && isDir(args.path()/"processor0");

        // Times the user chose must have the cloud
        bool explicitTimes = false;
        for (const word opt : {"time", "latestTime", "constant", "withZero"})
        {
            explicitTimes = explicitTimes || args.found(opt);
        }

        // A polyMesh is all the particle tracking needs
        Info<< "Create polyMesh for time = " << runTime.timeName() << nl;
        polyMesh mesh
        (
            IOobject
            (
                polyMesh::defaultRegion,
                runTime.timeName(),
                runTime,
                IOobject::MUST_READ
            )
        );

        for (const instant& inst : timeDirs)
        {
            runTime.setTime(inst, 0);
            Info<< "Time = " << runTime.timeName() << nl;
            mesh.readUpdate();

            granuleCase g;
            g.name = runTime.timeName();
            g.time = runTime.value();
            const bool found = readCloud(mesh, cloudName, g.x, g.d);
            if (!found && !explicitTimes)
            {
                // All times by default: those before the injection have
                // no cloud and are not an error
                Info<< "    no cloud " << cloudName << ": skipped" << nl;
                continue;
            }
            if (!found)
            {
                FatalErrorInFunction
                    << "No cloud " << cloudName << " at time "
                    << runTime.timeName() << " (no folder "
                    << runTime.timePath()/cloud::prefix/cloudName << ")";
                if (decomposed)
                {
                    FatalError
                        << nl << "    The case is decomposed (processor0/"
                        << " exists): run with -parallel, e.g. mpirun -np N"
                        << " granuleAnalysis -parallel, or reconstructPar"
                        << " first";
                }
                FatalError << exit(FatalError);
            }
            if (Pstream::master() && g.x.size() < 4)
            {
                FatalErrorInFunction
                    << "Cloud " << cloudName << " at time "
                    << runTime.timeName() << " has " << g.x.size()
                    << " particles: the analysis needs at least 4"
                    << exit(FatalError);
            }
            cases.append(g);
        }
        if (cases.empty())
        {
            FatalErrorInFunction
                << "No selected time has a cloud " << cloudName
                << " (see -time, -latestTime, -cloud)";
            if (decomposed)
            {
                FatalError
                    << nl << "    The case is decomposed (processor0/"
                    << " exists): run with -parallel, or reconstructPar"
                    << " first";
            }
            FatalError << exit(FatalError);
        }
    }

    if (!Pstream::master())
    {
        Info<< "End" << nl;
        return 0;
    }

    // 2. Analyse
    for (granuleCase& g : cases)
    {
        clockTime timer;
        const scalarField radii(0.5*g.d);
        g.res = granuleGeometry::analyse(g.x, radii, opts);

        // The granule without the particles that came off it
        const granuleGeometry::clusterPacking cluster
        (
            granuleGeometry::largestClusterPacking
            (
                g.x, radii, opts.clusterTolerance, opts.shiftFactor,
                opts.method
            )
        );
        g.nCluster = cluster.nParticles;
        g.clusterDensity = cluster.density;
        g.runTimeSec = timer.elapsedTime();

        Info<< g.name << ": N " << g.x.size()
            << ", packing density " << g.res.packing.density
            << " (hull " << g.res.packing.hullVolume << " m^3, shift "
            << opts.shiftFactor << " r "
            << granuleGeometry::shiftMethodName(opts.method) << ")" << nl
            << "    largest cluster of touching particles (gap < "
            << opts.clusterTolerance << " of the contact distance): "
            << g.nCluster << " of " << g.x.size() << ", packing density "
            << g.clusterDensity << nl
            << "    outer radius " << g.res.extents.outerRadius
            << ", core radius " << g.res.extents.coreRadius
            << ", shell thickness " << g.res.extents.shellThickness
            << " (threshold " << g.res.extents.threshold << " = "
            << opts.threshold << " x " << g.res.extents.reference << ")"
            << nl << "    " << g.res.cells.nBoundary
            << " wall-cut Voronoi cells, analysed in " << g.runTimeSec
            << " s" << nl;
    }

    // 3. Write: each folder complete under a temporary name, then renamed
    const fileName outDir =
        runTime.globalPath()/functionObject::outputPrefix/"granuleAnalysis";
    mkDir(outDir);

    const fileName script =
        getEnv("SPRAYGRANULE_DIR")
       /"applications/utilities/granuleAnalysis/plotGranuleAnalysis.py";
    const bool plot = !args.found("noPlot");
    if (plot && !isFile(script))
    {
        WarningInFunction
            << "No plot script " << script << " (is etc/bashrc sourced?):"
            << " writing the CSV files only" << nl;
    }

    for (const granuleCase& g : cases)
    {
        const fileName final = outDir/g.name;
        const fileName tmp = outDir/("." + g.name + ".tmp");
        rmDir(tmp, true);
        mkDir(tmp);
        writeSummary(tmp/"summary.csv", g, opts);
        writeProfile(tmp/"profile.csv", g);
        writeParticles(tmp/"particles.csv", g);
        if (isDir(final))
        {
            rmDir(final);
        }
        if (!mv(tmp, final))
        {
            FatalErrorInFunction
                << "Could not rename " << tmp << " to " << final
                << exit(FatalError);
        }
        Info<< "Wrote " << final << nl;

        if (plot && isFile(script))
        {
            const string cmd =
                "python3 '" + script + "' '" + final + "' > '"
              + final + "/plot.log' 2>&1";
            if (Foam::system(cmd) != 0)
            {
                WarningInFunction
                    << "Plot failed: see " << final/"plot.log" << nl;
            }
        }
    }

    writeTimeSeries(outDir);
    if (plot && isFile(script) && isFile(outDir/"timeSeries.csv"))
    {
        Foam::system
        (
            "python3 '" + script + "' --series '" + outDir/"timeSeries.csv"
          + "' > /dev/null 2>&1"
        );
    }

    Info<< nl << "End" << nl;

    return 0;
}


// ************************************************************************* //
