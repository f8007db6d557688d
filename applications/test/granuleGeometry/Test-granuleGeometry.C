/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    Test-granuleGeometry

Description
    Unit tests of src/sprayGranule/granuleGeometry on packings with known
    answers:
    - lattice balls (simple cubic pi/6 = 0.5236, FCC pi/(3 sqrt 2) = 0.7405)
      of radius 4 to 16 d, averaged over lattice offsets: the finite-size
      bias of the hull density must fall below 30% of its value at 4 d and
      below 2% at 16 d;
    - Voronoi cells: interior simple-cubic cells are cubes of volume d^3,
      and the cells clipped by the hull tile it exactly;
    - a hollow shell of known radii: the shell and core extents within one
      particle diameter; a full ball: no core;
    - the largest cluster of touching particles: a touching simple-cubic
      ball is one cluster; stragglers, a pair and a gap of 3 % (beyond the
      2 % tolerance) are left out; the cluster's hull density is the
      ball's, while one straggler 3 radii out lowers that of all;
    - the packing generator: 30 vol% of 20 um particles in a 500 um drop,
      no overlap, reproducible from its seed, FatalError above 0.64.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "granuleGeometry.H"
#include "spherePacking.H"
#include "mathematicalConstants.H"
#include "IOstreams.H"

using namespace Foam;
using namespace Foam::granuleGeometry;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const scalar pi = constant::mathematical::pi;

//- A lattice or random ball of particles of diameter d
void makeBall
(
    const word& method,
    const scalar R,
    const scalar d,
    pointField& x,
    scalarField& radii,
    const scalar phi = 0.3,
    const scalar Ri = 0,
    const label seed = 1
)
{
    packingSpec spec;
    spec.radius = R;
    spec.innerRadius = Ri;
    spec.diameter = d;
    spec.method = method;
    spec.solidFraction = phi;
    spec.seed = seed;
    scalarField ds;
    packSphere(spec, x, ds);
    radii = 0.5*ds;
}


//- The finite-size study of one lattice: ball radii 4..16 d, each the
//  mean over four random lattice offsets. Returns the relative biases.
scalarField latticeBias(const word& method, const scalar phiExact)
{
    const scalar d = 1;
    const scalarField sizes({4, 6, 8, 12, 16});
    const label nOffsets = 4;
    scalarField bias(sizes.size()), bias0(sizes.size());

    Info<< method << " lattice, bulk " << phiExact
        << " (mean of " << nOffsets << " lattice offsets):" << nl;
    forAll(sizes, k)
    {
        scalar phi = 0, phi0 = 0;
        label n = 0;
        for (label seed = 1; seed <= nOffsets; ++seed)
        {
            pointField x;
            scalarField r;
            makeBall(method, sizes[k]*d, d, x, r, 0.3, 0, seed);
            phi += packingDensity(x, r).density/nOffsets;
            phi0 += packingDensity(x, r, 0).density/nOffsets;
            n += x.size();
        }
        bias[k] = phi/phiExact - 1;
        bias0[k] = phi0/phiExact - 1;
        Info<< "    R/d " << sizes[k] << " N " << n/nOffsets
            << " phi(s=0.5) " << phi << " bias " << 100*bias[k] << " %"
            << "  phi(s=0) " << phi0 << " bias " << 100*bias0[k] << " %"
            << nl;
    }
    return bias;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST(convexHull, cubeVolumeAndArea)
{
    pointField pts;
    for (label i = 0; i < 2; ++i)
    {
        for (label j = 0; j < 2; ++j)
        {
            for (label k = 0; k < 2; ++k)
            {
                pts.append(point(2*i, 3*j, 5*k));
            }
        }
    }
    pts.append(point(1, 1.5, 2.5));   // interior point: not a vertex

    const convexHull h = computeHull(pts);
    EXPECT_NEAR(h.volume, 30, 1e-10);
    EXPECT_NEAR(h.area, 2*(6 + 10 + 15), 1e-10);
    EXPECT_EQ(h.vertices.size(), 8);
    EXPECT_NEAR(h.insideDistance(point(1, 1.5, 2.5)), 1, 1e-12);
}


TEST(convexHull, flatSetIsAnError)
{
    pointField pts({point(0, 0, 0), point(1, 0, 0), point(0, 1, 0),
        point(1, 1, 0)});
    EXPECT_THROW(computeHull(pts), Foam::error);
    EXPECT_THROW(computeHull(SubList<point>(pts, 3)), Foam::error);
}


TEST(packingDensity, shiftOfSingleSphereHull)
{
    // Points on a sphere of radius 1, radii 0.2, s = 0.5: both shifts give
    // a hull of radius ~1.1 (polyhedral: slightly less than the sphere)
    pointField x;
    const label n = 2000;
    for (label i = 0; i < n; ++i)
    {
        // Fibonacci sphere
        const scalar z = 1 - 2*(i + 0.5)/n;
        const scalar phi = i*pi*(3 - Foam::sqrt(5.0));
        const scalar rho = Foam::sqrt(1 - sqr(z));
        x.append(point(rho*Foam::cos(phi), rho*Foam::sin(phi), z));
    }
    const scalarField r(n, 0.2);
    const scalar vExact = 4.0/3.0*pi*pow3(1.1);
    const packingResult a = packingDensity(x, r, 0.5, shiftMethod::normal);
    const packingResult b = packingDensity(x, r, 0.5, shiftMethod::radial);
    EXPECT_NEAR(a.hullVolume/vExact, 1, 3e-3);
    EXPECT_NEAR(b.hullVolume/vExact, 1, 3e-3);
    EXPECT_NEAR(a.hullVolume/b.hullVolume, 1, 1e-5);
}


TEST(packingDensity, simpleCubicFiniteSizeBias)
{
    // The bias is O(d/R) and of either sign (faceting of the centres' hull
    // against the outward shift): it must shrink, and be small at R = 16 d
    const scalarField bias = latticeBias("sc", pi/6);
    EXPECT_LT(mag(bias.last()), 0.3*mag(bias.first()));
    EXPECT_LT(mag(bias.last()), 0.02);
}


TEST(packingDensity, fccFiniteSizeBias)
{
    const scalarField bias = latticeBias("fcc", pi/(3*Foam::sqrt(2.0)));
    EXPECT_LT(mag(bias.last()), 0.3*mag(bias.first()));
    EXPECT_LT(mag(bias.last()), 0.02);
}


TEST(cluster, latticeBallWithStragglers)
{
    // A simple-cubic ball of touching unit spheres (spacing = d = 1)
    pointField x;
    scalarField r;
    makeBall("sc", 6, 1, x, r);
    const label nBall = x.size();
    const labelList ball(largestCluster(x, r));
    ASSERT_EQ(ball.size(), nBall);

    const scalar phiBall = packingDensity(x, r).density;

    // Off the ball: a lone sphere 3 ball radii out, a touching pair further
    // out, and a sphere 3 % of a contact distance off the ball's +x pole
    scalar xMax = -GREAT;
    label pole = 0;
    forAll(x, i)
    {
        if (x[i].x() > xMax + SMALL)
        {
            xMax = x[i].x();
            pole = i;
        }
    }
    const point pPole(x[pole]);
    DynamicList<point> xs(x);
    DynamicList<scalar> rs(r);
    xs.append(point(18, 0, 0)); rs.append(0.5);
    xs.append(point(0, 30, 0)); rs.append(0.5);
    xs.append(point(0, 31, 0)); rs.append(0.5);
    xs.append(pPole + vector(1.03, 0, 0)); rs.append(0.5);
    const pointField xAll(xs);
    const scalarField rAll(rs);

    const labelList c(largestCluster(xAll, rAll, 0.02));
    EXPECT_EQ(c.size(), nBall);
    EXPECT_EQ(c.last(), nBall - 1);

    // A larger tolerance takes the near one in
    EXPECT_EQ(largestCluster(xAll, rAll, 0.05).size(), nBall + 1);

    // The cluster is the ball; all particles' hull is inflated
    const scalar phiCluster = packingDensity
    (
        pointField(xAll, c), scalarField(rAll, c)
    ).density;
    const scalar phiAll = packingDensity(xAll, rAll).density;
    EXPECT_NEAR(phiCluster, phiBall, 1e-12);
    EXPECT_LT(phiAll, 0.8*phiBall);
    Info<< "cluster: ball " << nBall << " phi " << phiBall << ", with "
        << "stragglers phi(all) " << phiAll << ", phi(cluster) "
        << phiCluster << nl;
}


TEST(cluster, emptyAndTwoApart)
{
    EXPECT_EQ(largestCluster(pointField(), scalarField()).size(), 0);
    // Two apart: either is a largest cluster of one
    const pointField x({point(0, 0, 0), point(5, 0, 0)});
    const scalarField r(2, 0.5);
    EXPECT_EQ(largestCluster(x, r).size(), 1);
}


TEST(voronoi, simpleCubicCellsAndTiling)
{
    const scalar d = 1;
    pointField x;
    scalarField r;
    makeBall("sc", 8*d, d, x, r);
    const packingResult res = packingDensity(x, r);
    const voronoiResult cells = voronoiCells(x, res.hull);

    // The clipped cells tile the hull
    EXPECT_NEAR(sum(cells.volume)/res.hullVolume, 1, 1e-9);

    // Interior cells are unit cubes: local solid fraction pi/6
    label nInterior = 0;
    forAll(x, i)
    {
        if (res.hull.insideDistance(x[i]) > 2*d)
        {
            ++nInterior;
            EXPECT_NEAR(cells.volume[i], pow3(d), 1e-9);
            EXPECT_FALSE(cells.boundary[i]);
        }
    }
    EXPECT_GT(nInterior, 500);
    EXPECT_GT(cells.nBoundary, 0);

    // Sphere wall: voro++-style tangent planes, cells tile slightly more
    // than the sphere (polyhedron circumscribing it)
    const scalar Rw = 8.5*d;
    const voronoiResult sph = voronoiCells(x, Zero, Rw);
    const scalar vSphere = 4.0/3.0*pi*pow3(Rw);
    EXPECT_GT(sum(sph.volume), vSphere);
    EXPECT_LT(sum(sph.volume), 1.05*vSphere);
}


TEST(voronoi, randomPackingInMetresTilesTheHull)
{
    // voro++'s absolute tolerance must not leave slivers at 20 um scale
    pointField x;
    scalarField r;
    makeBall("random", 150e-6, 20e-6, x, r, 0.55, 0, 9);
    for (const scalar s : {0.5, 1.0})
    {
        const packingResult res = packingDensity(x, r, s);
        const voronoiResult cells = voronoiCells(x, res.hull);
        EXPECT_NEAR(sum(cells.volume)/res.hullVolume, 1, 1e-9) << s;
        EXPECT_GT(min(cells.volume), 0);
    }
}


TEST(profile, uniformLatticeProfile)
{
    const scalar d = 1;
    pointField x;
    scalarField r;
    makeBall("fcc", 10*d, d, x, r);
    const analysisResult a = analyse(x, r, analysisOptions());
    EXPECT_EQ(a.profile.width, d);

    // Interior shells: the bulk FCC value
    for (label k = 2; k < 8; ++k)
    {
        EXPECT_NEAR
        (
            a.profile.solidFraction[k], pi/(3*Foam::sqrt(2.0)), 1e-6
        ) << k;
    }

    EXPECT_LT(a.extents.coreRadius, d);
    EXPECT_NEAR(a.extents.outerRadius, 10*d, d);
}


TEST(profile, hollowShellExtents)
{
    const scalar d = 20e-6;
    const scalar Ro = 250e-6, Ri = 150e-6;
    pointField x;
    scalarField r;
    makeBall("random", Ro, d, x, r, 0.55, Ri, 7);

    const analysisResult a = analyse(x, r, analysisOptions());
    const shellCore& sc = a.extents;

    Info<< "hollow shell Ri " << Ri << " Ro " << Ro << " N " << x.size()
        << ": core " << sc.coreRadius << " outer " << sc.outerRadius
        << " shell " << sc.shellThickness << " phiRef " << sc.reference
        << " packing " << a.packing.density << nl;

    EXPECT_NEAR(sc.coreRadius, Ri, d);
    EXPECT_NEAR(sc.outerRadius, Ro, d);
    EXPECT_NEAR(sc.shellThickness, Ro - Ri, d);
}


TEST(profile, denseBallHasNoCore)
{
    const scalar d = 20e-6;
    pointField x;
    scalarField r;
    makeBall("random", 200e-6, d, x, r, 0.55, 0, 3);
    EXPECT_LT(analyse(x, r, analysisOptions()).extents.coreRadius, d);

    // The sphere wall gives the same verdict
    analysisOptions opts;
    opts.sphereWall = true;
    EXPECT_LT(analyse(x, r, opts).extents.coreRadius, d);
}


TEST(spherePacking, paperDropAt30Percent)
{
    packingSpec spec;
    spec.radius = 250e-6;
    spec.diameter = 20e-6;
    spec.solidFraction = 0.3;
    spec.seed = 12;
    pointField x, x2, x3;
    scalarField d, d2, d3;
    const packingStats st = packSphere(spec, x, d);

    // 0.3*(500/20)^3 = 4687.5
    EXPECT_NEAR(st.nParticles, 4688, 1);
    EXPECT_NEAR(st.solidFraction, 0.3, 1e-4);
    EXPECT_GT(st.minGap, 0);
    for (const point& p : x)
    {
        ASSERT_LE(mag(p), 250e-6 - 10e-6);
    }

    // Same seed: the same packing; another seed: another one
    packSphere(spec, x2, d2);
    EXPECT_EQ(max(mag(x - x2)), 0);
    spec.seed = 13;
    packSphere(spec, x3, d3);
    EXPECT_GT(max(mag(x - x3)), 1e-6);
}


TEST(spherePacking, denseAndLogNormal)
{
    packingSpec spec;
    spec.radius = 250e-6;
    spec.diameter = 20e-6;
    spec.solidFraction = 0.6;
    pointField x;
    scalarField d;
    const packingStats st = packSphere(spec, x, d);
    EXPECT_NEAR(st.solidFraction, 0.6, 1e-3);
    EXPECT_GT(st.minGap, 0);

    spec.solidFraction = 0.4;
    spec.sigmaLn = 0.3;
    const packingStats st2 = packSphere(spec, x, d);
    EXPECT_NEAR(st2.solidFraction, 0.4, 5e-3);
    EXPECT_GT(st2.minGap, 0);
    EXPECT_GT(max(d)/min(d), 1.5);
}


TEST(spherePacking, jitteredLatticeAtHighFraction)
{
    packingSpec spec;
    spec.radius = 250e-6;
    spec.diameter = 20e-6;
    spec.solidFraction = 0.6;
    spec.method = "jittered";
    pointField x;
    scalarField d;
    const packingStats st = packSphere(spec, x, d);
    EXPECT_NEAR(st.solidFraction, 0.6, 1e-3);
    EXPECT_GT(st.minGap, 0);
    for (const point& p : x)
    {
        ASSERT_LE(mag(p), 250e-6 - 10e-6 + 1e-12);
    }
}


TEST(spherePacking, bimodalMixture)
{
    // Radius ratio 5 (the stability suite's mixture): 10 % of the solid
    // volume in the small size
    packingSpec spec;
    spec.radius = 100e-6;
    spec.diameter = 20e-6;
    spec.diameter2 = 4e-6;
    spec.volumeShare2 = 0.1;
    spec.solidFraction = 0.3;
    pointField x;
    scalarField d;
    const packingStats st = packSphere(spec, x, d);

    // 0.9*0.3*(200/20)^3 = 270 large, 0.1*0.3*(200/4)^3 = 3750 small
    label n1 = 0, n2 = 0;
    for (const scalar di : d)
    {
        (di == spec.diameter ? n1 : n2) += 1;
        ASSERT_TRUE(di == spec.diameter || di == spec.diameter2);
    }
    EXPECT_EQ(n1, 270);
    EXPECT_EQ(n2, 3750);
    EXPECT_NEAR(st.solidFraction, 0.3, 1e-4);
    EXPECT_GT(st.minGap, 0);
    forAll(x, i)
    {
        ASSERT_LE(mag(x[i]), 100e-6 - 0.5*d[i] + 1e-12);
    }

    // Bad mixtures are fatal
    spec.volumeShare2 = 1;
    EXPECT_THROW(packSphere(spec, x, d), Foam::error);
    spec.volumeShare2 = 0.1;
    spec.sigmaLn = 0.2;
    EXPECT_THROW(packSphere(spec, x, d), Foam::error);
    spec.sigmaLn = 0;
    spec.method = "fcc";
    EXPECT_THROW(packSphere(spec, x, d), Foam::error);
}


TEST(spherePacking, badInputIsFatal)
{
    packingSpec spec;
    spec.radius = 250e-6;
    spec.diameter = 20e-6;
    spec.solidFraction = 0.7;
    pointField x;
    scalarField d;
    EXPECT_THROW(packSphere(spec, x, d), Foam::error);
    spec.solidFraction = 0.3;
    spec.diameter = 600e-6;
    EXPECT_THROW(packSphere(spec, x, d), Foam::error);
    spec.diameter = 20e-6;
    spec.method = "hcp";
    EXPECT_THROW(packSphere(spec, x, d), Foam::error);
}


// * * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * //

int main(int argc, char** argv)
{
    // Errors become exceptions that the tests can expect
    FatalError.throwExceptions();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}


// ************************************************************************* //
