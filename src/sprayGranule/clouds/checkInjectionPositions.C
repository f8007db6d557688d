/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "checkInjectionPositions.H"
#include "volFields.H"
#include "globalIOFields.H"
#include "distributionModel.H"
#include "Random.H"
#include "SortableList.H"
#include "checkedRead.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- One manualInjection model's positions
struct injectorFile
{
    word model;
    fileName path;
    pointField x;
    scalar rMin;
    bool injects;
};


//- The position file's path for messages: the case's constant/ also in
//  parallel (manualInjection reads the undecomposed file)
fileName globalFile(const Time& runTime, const word& name)
{
    return runTime.globalPath()/runTime.constant()/name;
}


//- Up to nShow indices of a list, for a message
Ostream& writeSome(Ostream& os, const labelUList& idx, const label nShow = 5)
{
    for (label k = 0; k < min(idx.size(), nShow); ++k)
    {
        os  << (k ? ", " : "") << idx[k];
    }
    if (idx.size() > nShow)
    {
        os  << ", ...";
    }
    return os;
}


//- Per cell, the largest alpha of the cell and its face neighbours, those
//  across coupled patches included: mesh.cellCells() holds the internal
//  faces' neighbours only, so a drop edge on a processor patch looked dry
//  on one side and particles the serial run accepts were refused
scalarField nearestLiquid(const volScalarField& alpha)
{
    const fvMesh& mesh = alpha.mesh();
    scalarField aNear(alpha.primitiveField());

    const labelUList& own = mesh.faceOwner();
    const labelUList& nei = mesh.faceNeighbour();
    forAll(nei, facei)
    {
        const scalar a = max(alpha[own[facei]], alpha[nei[facei]]);
        aNear[own[facei]] = max(aNear[own[facei]], a);
        aNear[nei[facei]] = max(aNear[nei[facei]], a);
    }

    // The cell across each boundary face (processor and cyclic patches;
    // the face's own cell elsewhere)
    scalarField aAcross;
    syncTools::swapBoundaryCellList(mesh, alpha.primitiveField(), aAcross);
    const label nInternal = mesh.nInternalFaces();
    forAll(aAcross, bFacei)
    {
        const label celli = own[nInternal + bFacei];
        aNear[celli] = max(aNear[celli], aAcross[bFacei]);
    }

    return aNear;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::sprayGranule::cloudActive(const dictionary& cloudProperties)
{
    const dictionary* solutionPtr =
        cloudProperties.findDict("solution", keyType::LITERAL);
    return !solutionPtr || readBoolOrDefault(*solutionPtr, "active", true);
}


void Foam::sprayGranule::checkInjectionPositions
(
    const dictionary& cloudProperties,
    const volScalarField& alpha,
    const scalar maxOverlap
)
{
    const fvMesh& mesh = alpha.mesh();
    const Time& runTime = mesh.time();

    // A case that leaves the particles out must not need their file
    if (!cloudActive(cloudProperties))
    {
        return;
    }

    const dictionary* subModelsPtr =
        cloudProperties.findDict("subModels", keyType::LITERAL);
    const dictionary* injDictsPtr =
        subModelsPtr
      ? subModelsPtr->findDict("injectionModels", keyType::LITERAL)
      : nullptr;
    if (!injDictsPtr)
    {
        return;
    }

    // Liquid anywhere? Dry fields (DEM-only cases) skip the drop check
    const bool wet = gMax(alpha.primitiveField()) > outsideAlpha;
    const scalarField aNearCell(nearestLiquid(alpha));

    DynamicList<injectorFile> files;

    for (const entry& e : *injDictsPtr)
    {
        if (!e.isDict())
        {
            continue;
        }
        const dictionary& d = e.dict();

        // Anything else (and a missing positionsFile) is for the model's
        // own checks when the cloud is built
        if
        (
            d.getOrDefault<word>("type", word::null) != "manualInjection"
         || !d.found("positionsFile")
        )
        {
            continue;
        }

        const word name(d.get<word>("positionsFile"));
        const fileName path(globalFile(runTime, name));
        const bool ignoreOutOfBounds
        (
            readBoolOrDefault(d, "ignoreOutOfBounds", false)
        );
        // Tests that place particles in the gas on purpose say so
        const bool requireInLiquid
        (
            readBoolOrDefault(d, "requireInLiquid", true)
        );
        const scalar SOI
        (
            runTime.userTimeToTime(d.getOrDefault<scalar>("SOI", 0))
        );

        IOobject io
        (
            name,
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        // Global, as manualInjection reads it: the undecomposed case's
        // constant/ also in parallel
        if (!io.typeHeaderOk<vectorGlobalIOField>(false))
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
                << "Cannot read the positions file " << path
                << " (positionsFile of manualInjection model '"
                << e.keyword() << "' in " << d.name() << "):"
                << " missing, empty or without a FoamFile header." << nl
                << "    Write it with granulePack, or as a vectorField of"
                << " particle centres [m]." << nl << exit(FatalIOError);
        }

        vectorGlobalIOField x(io);

        if (x.empty())
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
                << "The positions file " << path << " (positionsFile of"
                << " manualInjection model '" << e.keyword() << "' in "
                << d.name() << ") holds no particle position: the granule"
                << " would have no particles." << nl
                << "    Write it with granulePack, or remove the injection"
                << " model." << nl << exit(FatalIOError);
        }

        // The cell of each centre and the most liquid of it and its face
        // neighbours; -1 where no processor holds the centre
        scalarField aNear(x.size(), -1);
        forAll(x, i)
        {
            const label celli = mesh.findCell(x[i]);
            if (celli >= 0)
            {
                aNear[i] = max(aNearCell[celli], scalar(0));
            }
        }
        Pstream::listCombineGather(aNear, maxEqOp<scalar>());
        Pstream::listCombineScatter(aNear);

        DynamicList<label> outsideMesh;
        DynamicList<label> outsideDrop;
        forAll(aNear, i)
        {
            if (aNear[i] < 0)
            {
                outsideMesh.append(i);
            }
            else if (aNear[i] <= outsideAlpha)
            {
                outsideDrop.append(i);
            }
        }

        if (outsideMesh.size() && !ignoreOutOfBounds)
        {
            OSstream& os = FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path);
            os  << outsideMesh.size() << " of " << x.size()
                << " particle centres in the positions file " << path
                << " lie outside the mesh (bounds " << mesh.bounds()
                << "): particle ";
            writeSome(os, outsideMesh)
                << " (first at " << x[outsideMesh[0]] << ")." << nl
                << "    Move them into the mesh, or set 'ignoreOutOfBounds"
                << " true' in " << d.name() << " to drop them."
                << nl << exit(FatalIOError);
        }

        const bool injects = runTime.value() <= SOI;
        if (injects && wet && requireInLiquid && outsideDrop.size())
        {
            OSstream& os = FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path);
            os  << outsideDrop.size() << " of " << x.size()
                << " particle centres in the positions file " << path
                << " lie outside the drop: neither their cell nor a face"
                << " neighbour holds liquid (" << alpha.name() << " > "
                << outsideAlpha << "): particle ";
            writeSome(os, outsideDrop)
                << " (first at " << x[outsideDrop[0]] << ")." << nl
                << "    The particles must start in the drop (granulePack"
                << " -radius and -centre as in setAlphaFieldDict), or set"
                << " 'requireInLiquid false' in " << d.name()
                << " for particles placed in the gas on purpose."
                << nl << exit(FatalIOError);
        }

        // Smallest diameter the model can draw: a pair closer than the
        // sum of the smallest radii overlaps whatever sizes are drawn
        scalar rMin = 0;
        if (d.isDict("sizeDistribution"))
        {
            Random rnd(0);
            rMin = 0.5*distributionModel::New
            (
                d.subDict("sizeDistribution"),
                rnd
            )->minValue();
        }

        files.append
        (
            injectorFile{e.keyword(), path, std::move(x), rMin, injects}
        );
    }

    // Overlaps between the centres of all injected files (demContact has
    // a model per particle): sort and sweep along x
    label n = 0;
    scalar rMax = 0;
    for (const injectorFile& f : files)
    {
        if (f.injects)
        {
            n += f.x.size();
            rMax = max(rMax, f.rMin);
        }
    }
    if (n < 2 || rMax <= 0)
    {
        return;
    }

    pointField x(n);
    scalarField r(n);
    labelList fileOf(n);
    labelList indexOf(n);
    SortableList<scalar> xs(n);
    {
        label k = 0;
        forAll(files, fi)
        {
            const injectorFile& f = files[fi];
            if (!f.injects)
            {
                continue;
            }
            forAll(f.x, i)
            {
                x[k] = f.x[i];
                r[k] = f.rMin;
                fileOf[k] = fi;
                indexOf[k] = i;
                xs[k] = f.x[i].x();
                ++k;
            }
        }
    }
    xs.sort();
    const labelList& order = xs.indices();

    const scalar f = 1 - maxOverlap;
    label nOverlaps = 0;
    scalar worst = 0;
    label worstA = -1;
    label worstB = -1;
    forAll(order, a)
    {
        const label i = order[a];
        for (label b = a + 1; b < n; ++b)
        {
            const label j = order[b];
            if (xs[b] - xs[a] >= f*(r[i] + rMax))
            {
                break;
            }
            const scalar dist = mag(x[j] - x[i]);
            const scalar reach = r[i] + r[j];
            if (dist < f*reach)
            {
                ++nOverlaps;
                const scalar overlap = 1 - dist/reach;
                if (overlap > worst)
                {
                    worst = overlap;
                    worstA = min(i, j);
                    worstB = max(i, j);
                }
            }
        }
    }

    if (nOverlaps)
    {
        const injectorFile& fa = files[fileOf[worstA]];
        const injectorFile& fb = files[fileOf[worstB]];
        OSstream& os =
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, fa.path);
        os  << nOverlaps << " pair(s) of particles in the positions file "
            << fa.path;
        if (fileOf[worstA] != fileOf[worstB])
        {
            os  << " and " << fb.path;
        }
        os  << " overlap by more than " << maxOverlap << " of their mean"
            << " diameter (smallest diameters of the sizeDistribution);"
            << " the worst, by " << worst << ": particle " << indexOf[worstA]
            << " at " << x[worstA] << " (model '" << fa.model
            << "') and particle " << indexOf[worstB] << " at " << x[worstB]
            << " (model '" << fb.model << "')." << nl
            << "    Overlaps that large are outside the Hertz law's range;"
            << " a repeated line overlaps fully. Pack with granulePack."
            << nl << exit(FatalIOError);
    }
}


// ************************************************************************* //
