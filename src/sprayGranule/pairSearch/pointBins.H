/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::pointBins

Description
    The project's one neighbour search of points: a uniform grid of bins
    with a linked list of the points in each bin. Every point within a
    bin's width of p lies in the 27 bins around p's bin, so a search for
    all pairs closer than the bin width is O(N).

    The caller chooses the grid (origin, bin size, bins per direction) or
    takes covering(): bins no smaller than a range over a box, and no more
    than a few per point (a sparse cloud in a large box stays O(N) in
    memory; its bins then grow). Points outside the grid fall into its
    edge bins. The visiting order is fixed: bins by z, then y, then x,
    and within a bin by ascending or descending point index (build's
    argument), so that a caller whose result depends on the order of
    visits (a Gauss-Seidel sweep, a sum of forces) is reproducible.

    Used by the DEM engine's Verlet list, granulePack's packings, the
    granule's cluster analysis, the solver's overlap check and the checks
    of the injected positions.

Usage
    \verbatim
        pointBins bins(pointBins::covering(boundBox(x, false), range, x.size()));
        bins.build(x);
        bins.forAllPairsWithin
        (
            x,
            [&](const label i, const label j) { return range; },
            [&](const label i, const label j) { ... }   // i < j, closer than range
        );
    \endverbatim

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef sprayGranulePointBins_H
#define sprayGranulePointBins_H

#include "boundBox.H"
#include "labelList.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class pointBins Declaration
\*---------------------------------------------------------------------------*/

class pointBins
{
public:

    //- The order of the points within a bin when visited
    enum class order
    {
        ascending,      //!< by ascending point index
        descending      //!< by descending point index
    };


private:

    // Private data

        //- Lower corner of the grid [m]
        point origin_;

        //- Bin size in each direction [m]
        vector binSize_;

        //- Bins in each direction
        label n_[3];

        //- First point of each bin (-1: empty)
        labelList head_;

        //- Next point in the same bin (-1: last)
        labelList next_;


    // Private Member Functions

        //- The bin index along direction d of a position
        label index(const point& p, const direction d) const
        {
            return min
            (
                n_[d] - 1,
                max(label(0), label((p[d] - origin_[d])/binSize_[d]))
            );
        }


public:

    // Constructors

        //- A grid of nx*ny*nz bins of binSize from origin
        pointBins
        (
            const point& origin,
            const vector& binSize,
            const label nx,
            const label ny,
            const label nz
        )
        :
            origin_(origin),
            binSize_(binSize),
            n_{nx, ny, nz},
            head_(nx*ny*nz, -1)
        {}

        //- Bins no smaller than range over the box bb, and at most
        //  8 nPoints + 27 of them: while there are more, the bins per
        //  direction are halved
        static pointBins covering
        (
            const boundBox& bb,
            const scalar range,
            const label nPoints
        )
        {
            const vector span(bb.span());
            label nb[3];
            for (direction d = 0; d < 3; ++d)
            {
                nb[d] = max(label(1), label(span[d]/range));
            }
            while (scalar(nb[0])*nb[1]*nb[2] > 8.0*nPoints + 27)
            {
                for (direction d = 0; d < 3; ++d)
                {
                    nb[d] = max(label(1), nb[d]/2);
                }
            }
            return pointBins
            (
                bb.min(),
                vector
                (
                    span.x()/nb[0] + VSMALL,
                    span.y()/nb[1] + VSMALL,
                    span.z()/nb[2] + VSMALL
                ),
                nb[0], nb[1], nb[2]
            );
        }


    // Member Functions

        //- Bins in direction d
        label nBins(const direction d) const
        {
            return n_[d];
        }

        //- The bin of a position
        label binOf(const point& p) const
        {
            return index(p, 0) + n_[0]*(index(p, 1) + n_[1]*index(p, 2));
        }

        //- Sort the points into their bins
        void build(const UList<point>& x, const order o = order::ascending)
        {
            head_ = -1;
            next_.setSize(x.size());
            const label n = x.size();
            // A bin's list is visited from its head: the last point
            // inserted comes first
            for (label k = 0; k < n; ++k)
            {
                const label i = (o == order::ascending ? n - 1 - k : k);
                const label bi = binOf(x[i]);
                next_[i] = head_[bi];
                head_[bi] = i;
            }
        }

        //- Call visit(j) for every point j in the 27 bins around p (of the
        //  last build)
        template<class Visit>
        void forNeighbours(const point& p, Visit visit) const
        {
            const label ix = index(p, 0);
            const label iy = index(p, 1);
            const label iz = index(p, 2);
            for (label bz = max(label(0), iz - 1); bz <= min(n_[2] - 1, iz + 1); ++bz)
            {
                for (label by = max(label(0), iy - 1); by <= min(n_[1] - 1, iy + 1); ++by)
                {
                    for (label bx = max(label(0), ix - 1); bx <= min(n_[0] - 1, ix + 1); ++bx)
                    {
                        for
                        (
                            label j = head_[bx + n_[0]*(by + n_[1]*bz)];
                            j >= 0;
                            j = next_[j]
                        )
                        {
                            visit(j);
                        }
                    }
                }
            }
        }

        //- Call visit(i, j) for every pair i < j of the built points
        //  closer than reach(i, j) (<= the bin width), i ascending; pass
        //  the points the grid was built with
        template<class Reach, class Visit>
        void forAllPairsWithin
        (
            const UList<point>& x,
            Reach reach,
            Visit visit
        ) const
        {
            forAll(x, i)
            {
                forNeighbours
                (
                    x[i],
                    [&](const label j)
                    {
                        if (j > i)
                        {
                            const scalar cut = reach(i, j);
                            if (magSqr(x[i] - x[j]) < cut*cut)
                            {
                                visit(i, j);
                            }
                        }
                    }
                );
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
