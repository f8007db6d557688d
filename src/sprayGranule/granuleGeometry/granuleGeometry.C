/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Packing density of a granule from the hull of its shifted centres (see
    granuleGeometry.H for the definition of the shifts).

\*---------------------------------------------------------------------------*/

#include "granuleGeometry.H"
#include "pointBins.H"
#include "mathematicalConstants.H"
#include "error.H"

#include <cmath>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::granuleGeometry::shiftMethod
Foam::granuleGeometry::shiftMethodFromName(const word& name)
{
    if (name == "normal")
    {
        return shiftMethod::normal;
    }
    if (name == "radial")
    {
        return shiftMethod::radial;
    }

    FatalErrorInFunction
        << "Unknown hull shift method " << name
        << ", valid methods: (normal radial)" << exit(FatalError);

    return shiftMethod::normal;
}


Foam::word Foam::granuleGeometry::shiftMethodName(const shiftMethod m)
{
    return (m == shiftMethod::radial ? "radial" : "normal");
}


Foam::point Foam::granuleGeometry::centreOfMass
(
    const UList<point>& centres,
    const UList<scalar>& radii
)
{
    point c(Zero);
    scalar w = 0;
    forAll(centres, i)
    {
        const scalar wi = pow3(radii[i]);
        c += wi*centres[i];
        w += wi;
    }
    return (w > 0 ? c/w : c);
}


Foam::scalar Foam::granuleGeometry::particleVolume
(
    const UList<scalar>& radii
)
{
    scalar v = 0;
    for (const scalar r : radii)
    {
        v += pow3(r);
    }
    return 4.0/3.0*constant::mathematical::pi*v;
}


Foam::granuleGeometry::packingResult Foam::granuleGeometry::packingDensity
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const scalar shiftFactor,
    const shiftMethod method
)
{
    if (centres.size() != radii.size())
    {
        FatalErrorInFunction
            << centres.size() << " centres but " << radii.size() << " radii"
            << exit(FatalError);
    }
    if (shiftFactor < 0)
    {
        FatalErrorInFunction
            << "shiftFactor >= 0 required, got " << shiftFactor
            << exit(FatalError);
    }

    packingResult res;
    res.nParticles = centres.size();
    res.particleVolume = particleVolume(radii);
    res.centre = centreOfMass(centres, radii);

    if (method == shiftMethod::radial)
    {
        pointField shifted(centres);
        forAll(shifted, i)
        {
            const vector d = centres[i] - res.centre;
            const scalar md = mag(d);
            if (md > VSMALL)
            {
                shifted[i] += shiftFactor*radii[i]*d/md;
            }
        }
        res.hull = computeHull(shifted);
    }
    else
    {
        // Only vertices of the centres' hull can reach the final hull: move
        // them out and keep the centres too, so that the result contains
        // the centres' hull even where two vertex normals diverge
        const convexHull h0 = computeHull(centres);

        pointField pts(centres.size() + h0.vertices.size());
        SubList<point>(pts, centres.size()) = centres;
        forAll(h0.vertices, k)
        {
            const label i = h0.vertices[k];
            pts[centres.size() + k] =
                centres[i] + shiftFactor*radii[i]*h0.vertexNormals[k];
        }
        res.hull = computeHull(pts);
    }

    res.hullVolume = res.hull.volume;
    res.density = res.particleVolume/res.hullVolume;

    return res;
}


Foam::granuleGeometry::analysisResult Foam::granuleGeometry::analyse
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const analysisOptions& opts
)
{
    if (centres.size() < 4)
    {
        FatalErrorInFunction
            << "The analysis needs at least 4 particles (a 3D hull), got "
            << centres.size() << exit(FatalError);
    }

    analysisResult res;
    res.packing =
        packingDensity(centres, radii, opts.shiftFactor, opts.method);
    const point& c = res.packing.centre;

    if (opts.sphereWall)
    {
        forAll(centres, i)
        {
            res.wallRadius = max
            (
                res.wallRadius,
                mag(centres[i] - c) + opts.shiftFactor*radii[i]
            );
        }
        res.cells = voronoiCells(centres, c, res.wallRadius);
    }
    else
    {
        res.cells = voronoiCells(centres, res.packing.hull);
    }

    scalar width = opts.shellWidth;
    if (width <= 0)
    {
        width = 2*sum(radii)/radii.size();
    }

    res.profile = computeProfile
    (
        centres, radii, res.cells, c, width, opts.includeBoundary
    );
    res.extents = shellAndCore
    (
        res.profile, centres, radii, res.cells, c, opts.threshold,
        opts.minCount
    );

    return res;
}




// * * * * * * * * * * * * * * * * * Clusters  * * * * * * * * * * * * * * * //

Foam::labelList Foam::granuleGeometry::largestCluster
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const scalar tolerance
)
{
    const label n = centres.size();
    if (n == 0)
    {
        return labelList();
    }
    if (tolerance < 0)
    {
        FatalErrorInFunction
            << "The contact tolerance must be >= 0, got " << tolerance
            << exit(FatalError);
    }

    // Union-find with path halving
    labelList parent(identity(n));
    const auto find = [&parent](label a)
    {
        while (parent[a] != a)
        {
            parent[a] = parent[parent[a]];
            a = parent[a];
        }
        return a;
    };

    // Bins of the largest contact distance: touching pairs lie in the same
    // or adjacent bins
    const scalar reachMax = 2*(1 + tolerance)*max(max(radii), VSMALL);
    pointBins bins(pointBins::covering(boundBox(centres, false), reachMax, n));
    bins.build(centres);
    bins.forAllPairsWithin
    (
        centres,
        [&](const label i, const label j)
        {
            return (1 + tolerance)*(radii[i] + radii[j]);
        },
        [&](const label i, const label j)
        {
            const label a = find(i);
            const label b = find(j);
            if (a != b)
            {
                parent[a] = b;
            }
        }
    );

    labelList size(n, Zero);
    forAll(centres, i)
    {
        ++size[find(i)];
    }
    // The largest cluster (ties: the one whose root comes first)
    label best = 0;
    label bestSize = 0;
    forAll(size, r)
    {
        if (size[r] > bestSize)
        {
            bestSize = size[r];
            best = r;
        }
    }

    labelList members(bestSize);
    label m = 0;
    forAll(centres, i)
    {
        if (find(i) == best)
        {
            members[m++] = i;
        }
    }
    return members;
}



Foam::granuleGeometry::clusterPacking
Foam::granuleGeometry::largestClusterPacking
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const scalar tolerance,
    const scalar shiftFactor,
    const shiftMethod method
)
{
    const labelList members(largestCluster(centres, radii, tolerance));
    clusterPacking res;
    res.nParticles = members.size();
    if (members.size() >= 4)
    {
        res.density = packingDensity
        (
            pointField(centres, members), scalarField(radii, members),
            shiftFactor, method
        ).density;
    }
    return res;
}

// ************************************************************************* //
