/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Voronoi cells of particle centres with voro++ (Debian voro++-dev),
    clipped by a convex wall.

    voro++ applies a container's walls to every cell before the neighbour
    cuts, which for a hull of thousands of planes costs O(N*F). Here the
    cells are computed in a plain box and the wall planes are applied
    afterwards, and only to cells that can reach them: a cell whose
    farthest vertex is closer to its particle than the distance from the
    particle to the wall cannot be cut. The distance is bounded below by
    R_in - |x - c|, R_in the radius of the largest ball about c inside the
    wall, so deep cells skip the plane loop entirely.

\*---------------------------------------------------------------------------*/

#include "granuleGeometry.H"
#include "boundBox.H"
#include "error.H"

#include <functional>
#include <voro++/voro++.hh>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- Applies the wall to the cell of the particle at x; the cell is in units
//  of L about the particle. Sets wasCut when the wall removed volume;
//  returns false when it removed the whole cell.
typedef std::function
<
    bool(voro::voronoicell&, const point& x, const scalar L, bool& wasCut)
> wallCutter;


granuleGeometry::voronoiResult computeCells
(
    const UList<point>& centres,
    const boundBox& box,
    const wallCutter& cutWall
)
{
    const label n = centres.size();

    granuleGeometry::voronoiResult res;
    res.volume.setSize(n, 0);
    res.boundary.setSize(n, false);

    if (n == 0)
    {
        return res;
    }

    // About five particles per block: voro++'s recommended occupancy
    const vector span = box.span();
    const scalar blockLength =
        std::cbrt(max(span.x()*span.y()*span.z(), VSMALL)*5.0/n);
    const int nx = max(1, int(span.x()/blockLength));
    const int ny = max(1, int(span.y()/blockLength));
    const int nz = max(1, int(span.z()/blockLength));

    // voro++ works with an absolute tolerance (1e-11): in metres it would
    // be a relative 1e-6 of a 20 um cell and leave slivers uncut. Cells are
    // computed about the box centre in units of the mean spacing L.
    const point o = box.centre();
    const scalar L = blockLength/cbrt(5.0);
    const point bMin = (box.min() - o)/L;
    const point bMax = (box.max() - o)/L;

    voro::container con
    (
        bMin.x(), bMax.x(),
        bMin.y(), bMax.y(),
        bMin.z(), bMax.z(),
        nx, ny, nz,
        false, false, false,
        8
    );

    forAll(centres, i)
    {
        const point p = (centres[i] - o)/L;
        con.put(int(i), p.x(), p.y(), p.z());
    }
    const scalar L3 = pow3(L);

    voro::c_loop_all loop(con);
    voro::voronoicell cell;
    if (loop.start())
    {
        do
        {
            if (con.compute_cell(cell, loop))
            {
                const label id = loop.pid();
                double x, y, z;
                loop.pos(x, y, z);
                bool wasCut = false;
                const bool kept =
                    cutWall(cell, o + L*point(x, y, z), L, wasCut);
                res.volume[id] = kept ? L3*cell.volume() : 0;
                res.boundary[id] = wasCut;
            }
        } while (loop.inc());
    }

    res.nBoundary = 0;
    for (const bool b : res.boundary)
    {
        if (b)
        {
            ++res.nBoundary;
        }
    }

    return res;
}


//- Apply the plane n.x = offset (n unit, outward) to the cell of the
//  particle at x. rSqr is the cell's largest squared vertex distance,
//  updated after a cut (voro++ computes it by a loop over the vertices).
//  Returns false when the cut removed the cell.
inline bool cutPlane
(
    voro::voronoicell& cell,
    const point& x,
    const vector& n,
    const scalar offset,
    const scalar L,
    scalar& rSqr,
    bool& wasCut
)
{
    // In the cell's units
    const scalar dist = (offset - (n & x))/L;
    if (sqr(dist) >= rSqr)
    {
        return true;
    }

    // voro++ cuts with the plane r.n = rsq/2, r relative to the particle
    if (!cell.plane_intersects(n.x(), n.y(), n.z(), 2*dist))
    {
        return true;
    }
    wasCut = true;
    if (!cell.nplane(n.x(), n.y(), n.z(), 2*dist, -1))
    {
        return false;
    }
    rSqr = cell.max_radius_squared();
    return true;
}


//- A box around the centres with room for the wall's outward shift
boundBox containingBox(const UList<point>& centres, const boundBox& wallBox)
{
    boundBox box(centres, false);
    box.add(wallBox);
    const scalar margin = 1e-3*max(mag(box.span()), SMALL);
    box.min() -= vector::one*margin;
    box.max() += vector::one*margin;
    return box;
}

} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::granuleGeometry::voronoiResult Foam::granuleGeometry::voronoiCells
(
    const UList<point>& centres,
    const convexHull& wall
)
{
    // Largest ball about the centres' mean that the wall contains
    point c(Zero);
    for (const point& p : centres)
    {
        c += p;
    }
    c /= max(centres.size(), 1);
    const scalar rIn = wall.insideDistance(c);

    // The hull's vertices bound it
    const boundBox wallBox(wall.points, false);

    return computeCells
    (
        centres,
        containingBox(centres, wallBox),
        [&]
        (
            voro::voronoicell& cell,
            const point& x,
            const scalar L,
            bool& wasCut
        )
        {
            scalar rSqr = cell.max_radius_squared();
            if (rIn - mag(x - c) > L*sqrt(rSqr))
            {
                return true;
            }
            forAll(wall.normals, facei)
            {
                if
                (
                    !cutPlane
                    (
                        cell, x, wall.normals[facei], wall.offsets[facei],
                        L, rSqr, wasCut
                    )
                )
                {
                    return false;
                }
            }
            return true;
        }
    );
}


Foam::granuleGeometry::voronoiResult Foam::granuleGeometry::voronoiCells
(
    const UList<point>& centres,
    const point& sphereCentre,
    const scalar sphereRadius
)
{
    const boundBox wallBox
    (
        sphereCentre - vector::one*sphereRadius,
        sphereCentre + vector::one*sphereRadius
    );

    // As voro++'s wall_sphere: one plane per cell, tangent to the sphere
    // where the ray from its centre through the particle meets it. The cells
    // then tile a polyhedron slightly larger than the sphere.
    return computeCells
    (
        centres,
        containingBox(centres, wallBox),
        [&]
        (
            voro::voronoicell& cell,
            const point& x,
            const scalar L,
            bool& wasCut
        )
        {
            const vector d = x - sphereCentre;
            const scalar md = mag(d);
            if (md < VSMALL)
            {
                return true;
            }
            const vector n = d/md;
            scalar rSqr = cell.max_radius_squared();
            return cutPlane
            (
                cell, x, n, sphereRadius + (n & sphereCentre), L, rSqr,
                wasCut
            );
        }
    );
}


// ************************************************************************* //
