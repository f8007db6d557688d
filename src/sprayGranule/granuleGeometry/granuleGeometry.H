/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Namespace
    Foam::granuleGeometry

Description
    Geometry of a granule given as particle centres and radii (section 2.6 of
    Breinlinger et al. 2015). No mesh, no cloud: plain lists of points and
    radii, so the same code serves the granuleAnalysis utility, the
    packingDensity cloud function and the unit tests.

    Packing density
        phi = sum(V_p) / V_hull, V_p = 4/3 pi r^3, where V_hull is the volume
        of the convex hull (libqhull_r, "Qt FA") of the particle centres
        shifted outwards by s*r (shiftFactor s, default 0.5: "shifted
        outwards by half their radius", paper-notes.md). Two shifts:
        - normal (default): the hull H0 of the centres is computed first;
          each hull vertex i moves by s*r_i along its vertex normal (the
          area-weighted mean of the outward normals of the triangles that
          meet at it); the result is the hull of the centres together with
          the moved vertices. Only hull vertices can lie on the final hull,
          so interior particles need not move. This does not depend on a
          centre, works for any convex shape, and agrees with the radial
          shift on a sphere.
        - radial: every centre moves by s*r_i along (x_i - c)/|x_i - c|, c
          the volume-weighted centre of mass; a literal reading of the paper,
          too small a shift on the flat sides of non-spherical granules.
        The hull of the centres lies about one half particle spacing inside
        the granule's "owned" volume, so phi is biased high by roughly
        3*(a/2 - s*r)/R for a ball of radius R and spacing a; the bias falls
        as 1/R (quantified in applications/test/granuleGeometry and
        validation/granuleAnalysis).

    Voronoi cells (voro++)
        Cells of the original (unshifted) centres in a non-periodic box that
        contains the wall, then clipped by the wall: the shifted hull's
        planes (default; the cells then tile the hull exactly, so the sum of
        the cell volumes is V_hull) or a sphere. A cell that a wall plane
        cuts is a boundary cell: its volume is finite, but set by the choice
        of wall rather than by neighbours; it is flagged, kept in the
        per-particle output and, by default, left out of the radial profile.
        Local solid fraction is V_p/V_voronoi; the paper's "local porosity"
        is its inverse V_voronoi/V_p.

    Radial profile
        Shells of width w about the centre of mass; a particle belongs to the
        shell that holds its centre. The shell's solid fraction is
        sum(V_p)/sum(V_voronoi) over its (non-boundary) particles: a ratio of
        sums, which weights cells by volume and stays finite in sparse
        shells.

    Shell and core (figs. 6 and 8)
        Threshold rule: phiRef is the largest shell value among shells with
        at least minCount particles, the threshold is t*phiRef (t default
        0.75). Walking inwards from the outermost shell with data, shells
        with fewer than minCount particles are skipped (an empty shell is a
        void without cells, not a measurement); the first shell below the
        threshold ends the dense shell. The core ends at the inner surface
        of the porous particles of that shell (V_p/V_voronoi below the
        threshold): coreRadius is the mean of |x_i - c| - r_i over them (if
        there are none: the radius where the profile crosses the threshold,
        linear between shell mid-radii, minus the mean particle radius).
        No crossing: coreRadius = 0 (a fully dense granule). outerRadius is
        max(|x_i - c| + r_i), shellThickness = outerRadius - coreRadius.

SourceFiles
    convexHull.C
    granuleGeometry.C
    voronoiCells.C
    radialProfile.C

\*---------------------------------------------------------------------------*/

#ifndef granuleGeometry_H
#define granuleGeometry_H

#include "pointField.H"
#include "scalarField.H"
#include "boolList.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granuleGeometry
{

//- Convex hull of a point set, as planes n.x = offset with outward n
struct convexHull
{
    //- Enclosed volume [m^3]
    scalar volume = 0;

    //- Surface area [m^2]
    scalar area = 0;

    //- Outward unit normals of the (triangulated) facets
    vectorField normals;

    //- Plane offsets: the facet plane is n.x = offset [m]
    scalarField offsets;

    //- Facet areas [m^2]
    scalarField facetAreas;

    //- Indices (into the input) of the hull vertices
    labelList vertices;

    //- Coordinates of the hull vertices [m]
    pointField points;

    //- Area-weighted outward normal of each hull vertex (unit)
    vectorField vertexNormals;

    //- Signed distance of x from the boundary, positive inside [m]
    scalar insideDistance(const point& x) const;
};


//- How the centres are moved outwards before the hull is taken
enum class shiftMethod
{
    normal,     //!< hull vertices along their vertex normals
    radial      //!< every centre away from the centre of mass
};

//- Parse "normal" or "radial"; FatalError naming the valid words otherwise
shiftMethod shiftMethodFromName(const word& name);

//- Name of a shift method
word shiftMethodName(const shiftMethod m);


//- Hull of a point set (qhull). FatalError for fewer than 4 points or a
//  degenerate (flat) set.
convexHull computeHull(const UList<point>& pts);

//- Volume-weighted centre of mass (weights r^3)
point centreOfMass(const UList<point>& centres, const UList<scalar>& radii);

//- Sum of the particle volumes [m^3]
scalar particleVolume(const UList<scalar>& radii);


//- Result of the packing-density analysis
struct packingResult
{
    label nParticles = 0;
    scalar particleVolume = 0;
    scalar hullVolume = 0;
    scalar density = 0;
    point centre = Zero;

    //- The hull of the shifted centres (the Voronoi wall)
    convexHull hull;
};

//- Packing density: sum of particle volumes over the hull of the shifted
//  centres (see the description above)
packingResult packingDensity
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const scalar shiftFactor = 0.5,
    const shiftMethod method = shiftMethod::normal
);


//- The largest cluster of touching particles: i and j touch when
//  |x_i - x_j| < (1 + tolerance)(r_i + r_j); clusters are the connected
//  components of that relation. Returns the members' indices (ascending).
//  Why: a particle that has come off the granule (it has no contact left,
//  so no cohesion holds it) is not part of "the granule" whose hull the
//  paper takes, but a single one 300 um out doubles the hull. The packing
//  density of this cluster is reported next to that of all particles.
labelList largestCluster
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const scalar tolerance = 0.02
);

//- Size of the largest cluster and its packing density (packingDensity of
//  its members; 0 with fewer than 4)
struct clusterPacking
{
    label nParticles = 0;
    scalar density = 0;
};

clusterPacking largestClusterPacking
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const scalar tolerance,
    const scalar shiftFactor,
    const shiftMethod method
);


//- Voronoi cell of each particle
struct voronoiResult
{
    //- Cell volumes, in input order [m^3]
    scalarField volume;

    //- Cell cut by the wall
    boolList boundary;

    //- Number of boundary cells
    label nBoundary = 0;
};

//- Voronoi cells of the centres clipped by a convex hull
voronoiResult voronoiCells
(
    const UList<point>& centres,
    const convexHull& wall
);

//- Voronoi cells of the centres clipped by a sphere
voronoiResult voronoiCells
(
    const UList<point>& centres,
    const point& sphereCentre,
    const scalar sphereRadius
);


//- Radial profile of local solid fraction in shells [k w, (k+1) w)
struct radialProfile
{
    scalar width = 0;
    scalarField rMid;
    scalarField solidFraction;
    //- Sum of particle volumes in the shell [m^3]
    scalarField solidVolume;
    //- Sum of Voronoi volumes in the shell [m^3]
    scalarField voronoiVolume;
    labelList count;
};

radialProfile computeProfile
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const voronoiResult& cells,
    const point& centre,
    const scalar width,
    const bool includeBoundary = false
);


//- Extents of the dense shell and the porous core
struct shellCore
{
    scalar outerRadius = 0;
    scalar coreRadius = 0;
    scalar shellThickness = 0;
    scalar reference = 0;
    scalar threshold = 0;
};

shellCore shellAndCore
(
    const radialProfile& profile,
    const UList<point>& centres,
    const UList<scalar>& radii,
    const voronoiResult& cells,
    const point& centre,
    const scalar relThreshold = 0.75,
    const label minCount = 10
);


//- Settings of the whole analysis
struct analysisOptions
{
    //- Outward shift of the hull points in particle radii [-]
    scalar shiftFactor = 0.5;

    shiftMethod method = shiftMethod::normal;

    //- Clip the Voronoi cells by a sphere about the centre of mass of
    //  radius max(|x_i - c| + s r_i) instead of the hull
    bool sphereWall = false;

    //- Shell width of the profile; <= 0: the mean particle diameter [m]
    scalar shellWidth = 0;

    //- Dense-shell threshold, a fraction of the densest shell [-]
    scalar threshold = 0.75;

    //- Fewest particles for a shell to count in the threshold rule
    label minCount = 10;

    //- Count wall-cut (boundary) cells in the profile
    bool includeBoundary = false;

    //- Touching within this fraction of r_i + r_j (largestCluster) [-]
    scalar clusterTolerance = 0.02;
};

//- Everything the analysis finds for one granule
struct analysisResult
{
    packingResult packing;
    voronoiResult cells;
    radialProfile profile;
    shellCore extents;
    //- Radius of the sphere wall, when used [m]
    scalar wallRadius = 0;
};

//- Packing density, Voronoi cells, profile, shell and core.
//  FatalError for fewer than 4 particles.
analysisResult analyse
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const analysisOptions& opts
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granuleGeometry
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
