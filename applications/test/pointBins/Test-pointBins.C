/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    Test-pointBins

Description
    Unit tests of the project's one neighbour search (pairSearch/pointBins):
    - forAllPairsWithin finds exactly the pairs closer than their reach
      that a brute-force O(N^2) search finds, for random points with
      random radii, in a dense box and in a sparse cloud of a large box
      (whose bins grow under covering()'s cap), each pair once with i < j;
    - covering() keeps at most 8 N + 27 bins and bins no smaller than the
      range;
    - the visiting order within a bin is ascending or descending point
      index as asked, bins by z, then y, then x;
    - points outside the grid fall into its edge bins and are still found.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "pointBins.H"
#include "Random.H"
#include <set>
#include <utility>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

typedef std::set<std::pair<label, label>> pairSet;

//- n random points in a box of edge L with radii in [r, 2r]
void randomCloud
(
    const label n,
    const scalar L,
    const scalar r,
    const label seed,
    pointField& x,
    scalarField& radii
)
{
    Random rnd(seed);
    x.setSize(n);
    radii.setSize(n);
    forAll(x, i)
    {
        x[i] = L*rnd.sample01<vector>();
        radii[i] = r*(1 + rnd.sample01<scalar>());
    }
}


pairSet bruteForce(const pointField& x, const scalarField& radii)
{
    pairSet s;
    forAll(x, i)
    {
        for (label j = i + 1; j < x.size(); ++j)
        {
            const scalar reach = radii[i] + radii[j];
            if (magSqr(x[i] - x[j]) < reach*reach)
            {
                s.insert({i, j});
            }
        }
    }
    return s;
}


pairSet binned(const pointField& x, const scalarField& radii, label& nVisits)
{
    pointBins bins
    (
        pointBins::covering(boundBox(x, false), 2*max(radii), x.size())
    );
    bins.build(x);
    pairSet s;
    nVisits = 0;
    bins.forAllPairsWithin
    (
        x,
        [&](const label i, const label j) { return radii[i] + radii[j]; },
        [&](const label i, const label j)
        {
            EXPECT_LT(i, j);
            const bool fresh = s.insert({i, j}).second;
            EXPECT_TRUE(fresh) << "pair " << i << " " << j << " visited twice";
            ++nVisits;
        }
    );
    return s;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

TEST(pointBins, allPairsAsBruteForceDense)
{
    pointField x;
    scalarField r;
    randomCloud(2000, 1.0, 0.01, 1, x, r);
    label nVisits = 0;
    const pairSet a(binned(x, r, nVisits));
    const pairSet b(bruteForce(x, r));
    EXPECT_GT(b.size(), 100u);
    EXPECT_EQ(a, b);
    EXPECT_EQ(size_t(nVisits), b.size());
}


TEST(pointBins, allPairsAsBruteForceSparse)
{
    // A few clusters far apart in a large box: covering() halves the bins
    // until at most 8 N + 27 remain, the search stays exact
    pointField x;
    scalarField r;
    randomCloud(300, 0.05, 0.01, 2, x, r);
    x[0] = point(100, 100, 100);
    x[1] = point(100.01, 100, 100);
    label nVisits = 0;
    EXPECT_EQ(binned(x, r, nVisits), bruteForce(x, r));
}


TEST(pointBins, coveringCapsTheBins)
{
    const boundBox bb(point::zero, point(1000, 1000, 1000));
    const pointBins bins(pointBins::covering(bb, 1.0, 10));
    const scalar nBins =
        scalar(bins.nBins(0))*bins.nBins(1)*bins.nBins(2);
    EXPECT_LE(nBins, 8.0*10 + 27);
    EXPECT_GE(bins.nBins(0), 1);

    // Dense: one bin per range
    const pointBins fine(pointBins::covering(bb, 100.0, 100000));
    EXPECT_EQ(fine.nBins(0), 10);
}


TEST(pointBins, visitingOrder)
{
    // Five points in one bin, one in the next bin along x and one along z
    pointField x(7);
    for (label i = 0; i < 5; ++i)
    {
        x[i] = point(0.1 + 0.1*i, 0.5, 0.5);
    }
    x[5] = point(1.5, 0.5, 0.5);
    x[6] = point(0.5, 0.5, 1.5);
    pointBins bins(point::zero, vector::one, 2, 1, 2);

    for (const bool ascending : {true, false})
    {
        bins.build
        (
            x,
            ascending
          ? pointBins::order::ascending
          : pointBins::order::descending
        );
        DynamicList<label> seen;
        bins.forNeighbours(x[0], [&](const label j) { seen.append(j); });
        const labelList expected
        (
            ascending
          ? labelList({0, 1, 2, 3, 4, 5, 6})
          : labelList({4, 3, 2, 1, 0, 5, 6})
        );
        EXPECT_EQ(labelList(seen), expected);
    }
}


TEST(pointBins, outsidePointsInEdgeBins)
{
    pointField x(2);
    x[0] = point(-5, 0.5, 0.5);
    x[1] = point(-5.2, 0.5, 0.5);
    pointBins bins(point::zero, vector::one, 3, 3, 3);
    bins.build(x);
    label n = 0;
    bins.forAllPairsWithin
    (
        x,
        [](const label, const label) { return 1.0; },
        [&](const label, const label) { ++n; }
    );
    EXPECT_EQ(n, 1);
}


// * * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * //

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}


// ************************************************************************* //
