/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Convex hull of a point set through the reentrant qhull library
    (libqhull_r, Debian libqhull-dev). The option string "Qt" triangulates
    the output so that every facet is a triangle with its own area and
    plane; "FA" makes qhull compute the total area and volume.

\*---------------------------------------------------------------------------*/

#include "granuleGeometry.H"
#include "error.H"
#include "UIndirectList.H"

#include <cstdio>

// qhull is C: its headers declare everything extern "C" themselves
#include <libqhull_r/qhull_ra.h>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granuleGeometry::convexHull::insideDistance
(
    const point& x
) const
{
    scalar d = GREAT;
    forAll(normals, facei)
    {
        d = min(d, offsets[facei] - (normals[facei] & x));
    }
    return d;
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::granuleGeometry::convexHull Foam::granuleGeometry::computeHull
(
    const UList<point>& pts
)
{
    if (pts.size() < 4)
    {
        FatalErrorInFunction
            << "A convex hull in 3D needs at least 4 points, got "
            << pts.size() << exit(FatalError);
    }

    // qhull may keep a pointer to the coordinates: a contiguous copy
    std::vector<coordT> coords(3*pts.size());
    forAll(pts, i)
    {
        coords[3*i] = pts[i].x();
        coords[3*i + 1] = pts[i].y();
        coords[3*i + 2] = pts[i].z();
    }

    // qhull's diagnostics would go to the terminal; the FatalError below
    // says what matters
    FILE* errFile = std::fopen("/dev/null", "w");

    qhT qhData;
    qhT* qh = &qhData;
    qh_zero(qh, errFile);

    char options[] = "qhull Qt FA";
    const int exitCode = qh_new_qhull
    (
        qh, 3, int(pts.size()), coords.data(), False, options,
        nullptr, errFile
    );

    convexHull hull;

    if (exitCode == 0)
    {
        qh_getarea(qh, qh->facet_list);
        hull.volume = qh->totvol;
        hull.area = qh->totarea;

        label nFacets = 0;
        for (facetT* f = qh->facet_list; f && f->next; f = f->next)
        {
            ++nFacets;
        }

        hull.normals.setSize(nFacets);
        hull.offsets.setSize(nFacets);
        hull.facetAreas.setSize(nFacets);

        // Vertex normals: area-weighted sum over the incident triangles
        labelList vertexSlot(pts.size(), -1);
        DynamicList<label> verts(pts.size()/4 + 4);
        DynamicList<vector> vNormals(pts.size()/4 + 4);

        label facei = 0;
        for (facetT* f = qh->facet_list; f && f->next; f = f->next)
        {
            // qhull's plane is n.x + offset = 0, n outward
            const vector n(f->normal[0], f->normal[1], f->normal[2]);
            hull.normals[facei] = n;
            hull.offsets[facei] = -f->offset;
            hull.facetAreas[facei] = f->f.area;

            const int nv = qh_setsize(qh, f->vertices);
            for (int k = 0; k < nv; ++k)
            {
                vertexT* v = static_cast<vertexT*>(f->vertices->e[k].p);
                const label pi = qh_pointid(qh, v->point);
                if (vertexSlot[pi] < 0)
                {
                    vertexSlot[pi] = verts.size();
                    verts.append(pi);
                    vNormals.append(Zero);
                }
                vNormals[vertexSlot[pi]] += f->f.area*n;
            }
            ++facei;
        }

        hull.vertices.transfer(verts);
        hull.points = UIndirectList<point>(pts, hull.vertices)();
        hull.vertexNormals.transfer(vNormals);
        for (vector& n : hull.vertexNormals)
        {
            n /= max(mag(n), VSMALL);
        }
    }

    qh_freeqhull(qh, !qh_ALL);
    int curLong = 0, totLong = 0;
    qh_memfreeshort(qh, &curLong, &totLong);
    std::fclose(errFile);

    if (exitCode != 0 || hull.volume <= 0)
    {
        FatalErrorInFunction
            << "qhull could not build a 3D hull of " << pts.size()
            << " points (exit code " << exitCode << "): the points are"
            << " probably coplanar or collinear" << exit(FatalError);
    }

    return hull;
}


// ************************************************************************* //
