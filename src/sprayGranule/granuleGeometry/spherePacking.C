/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Sphere packings in a ball (see spherePacking.H).

\*---------------------------------------------------------------------------*/

#include "spherePacking.H"
#include "Random.H"
#include "DynamicList.H"
#include "boundBox.H"
#include "mathematicalConstants.H"
#include "error.H"
#include "pointBins.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- The bins of a cube of edge 2*halfWidth about c, no smaller than h (and
//  at most 200 per edge), visited by descending index within a bin: the
//  packings' Gauss-Seidel sweeps depend on the order, and the packings of
//  the tutorials were made with it
pointBins cubeBins(const point& c, const scalar halfWidth, const scalar h)
{
    const scalar h0 = max(h, 2*halfWidth/200);
    const label n = max(label(2*halfWidth/h0), label(1));
    const scalar hn = 2*halfWidth/n;
    return pointBins(c - vector::one*halfWidth, vector::one*hn, n, n, n);
}

constexpr pointBins::order packingOrder = pointBins::order::descending;


//- Put x back between the walls for a particle of radius r
inline void clampToShell
(
    point& x,
    const point& c,
    const scalar R,
    const scalar Ri,
    const scalar r
)
{
    const vector d = x - c;
    const scalar md = mag(d);
    if (md > R - r)
    {
        x = c + d*((R - r)/md);
    }
    else if (Ri > 0 && md < Ri + r)
    {
        const vector n = (md > VSMALL ? d/md : vector(1, 0, 0));
        x = c + n*(Ri + r);
    }
}


//- Lattice points whose particles of diameter d fit the region; spacing
//  stretch >= 1 times that of touching spheres
void latticePoints
(
    const granuleGeometry::packingSpec& spec,
    const scalar stretch,
    DynamicList<point>& pts
)
{
    const scalar d = spec.diameter;
    const scalar r = 0.5*d;

    List<vector> basis;
    scalar a;
    if (spec.method == "sc")
    {
        a = stretch*d;
        basis = List<vector>({vector::zero});
    }
    else
    {
        // FCC: nearest neighbours at a/sqrt(2) = d
        a = stretch*sqrt(2.0)*d;
        basis = List<vector>
        ({
            vector(0, 0, 0),
            vector(0.5, 0.5, 0),
            vector(0.5, 0, 0.5),
            vector(0, 0.5, 0.5)
        });
    }

    // A seeded random offset of the lattice within its unit cell: averaged
    // over seeds, the expected count is exactly the region's volume over
    // the volume per point. seed 0 anchors a lattice point at the centre.
    vector offset(Zero);
    if (spec.seed != 0)
    {
        Random rnd(spec.seed);
        offset = a*rnd.sample01<vector>();
    }

    // Points exactly on the bounding sphere belong to it
    const scalar tol = 1e-9*spec.radius;
    const label K = label(spec.radius/a) + 2;
    for (label i = -K; i <= K; ++i)
    {
        for (label j = -K; j <= K; ++j)
        {
            for (label k = -K; k <= K; ++k)
            {
                for (const vector& b : basis)
                {
                    const vector x = a*(vector(i, j, k) + b) + offset;
                    const scalar mx = mag(x);
                    if
                    (
                        mx <= spec.radius - r + tol
                     && (spec.innerRadius <= 0 || mx >= spec.innerRadius + r - tol)
                    )
                    {
                        pts.append(spec.centre + x);
                    }
                }
            }
        }
    }
}


//- Grow-and-relax; returns the number of sweeps, -1 if not converged.
//  Reorders the particles (x and radii together).
label relax
(
    pointField& x,
    scalarField& radii,
    const point& c,
    const scalar R,
    const scalar Ri,
    const scalar phiTarget,
    const label maxSweeps,
    Random& rnd
)
{
    // Sizes are inflated by this during the relaxation: the final gap
    const scalar inflate = 1e-4;

    // Successive over-relaxation of the pair separations: a push of omega
    // times the overlap converges in ~500 sweeps at 0.6 where omega = 1
    // (plain projection) needs ~9000
    const scalar omega = 1.95;

    // Grow once the largest relative overlap is below this
    const scalar growTol = 0.02;
    const scalar rMax = max(radii);

    scalar lambda = min(scalar(1), std::cbrt(0.25/phiTarget));

    pointBins cells(cubeBins(c, R, 2*(1 + inflate)*rMax*1.01));

    for (label sweep = 1; sweep <= maxSweeps; ++sweep)
    {
        if (sweep % 200 == 1)
        {
            // Neighbours close in memory: particles sorted by their cell
            labelList cellIds(x.size());
            forAll(x, i)
            {
                cellIds[i] = cells.binOf(x[i]);
            }
            labelList order;
            sortedOrder(cellIds, order);
            x = pointField(x, order);
            radii = scalarField(radii, order);
        }
        cells.build(x, packingOrder);
        const scalar s = lambda*(1 + inflate);

        scalar maxRel = 0;
        forAll(x, i)
        {
            const scalar ri = s*radii[i];
            cells.forNeighbours
            (
                x[i],
                [&](const label j)
                {
                    if (j <= i)
                    {
                        return;
                    }
                    const scalar sum = ri + s*radii[j];
                    vector dij = x[i] - x[j];
                    const scalar dsq = magSqr(dij);
                    if (dsq >= sqr(sum))
                    {
                        return;
                    }
                    scalar dist = sqrt(dsq);
                    if (dist < 1e-12*sum)
                    {
                        // Coincident centres: separate in a random direction
                        dij = rnd.sample01<vector>() - 0.5*vector::one;
                        dist = 0;
                    }
                    const vector n = dij/max(mag(dij), VSMALL);
                    const scalar h = sum - dist;
                    maxRel = max(maxRel, h/sum);
                    x[i] += 0.5*omega*h*n;
                    x[j] -= 0.5*omega*h*n;
                    clampToShell(x[j], c, R, Ri, s*radii[j]);
                }
            );
            clampToShell(x[i], c, R, Ri, ri);
        }

        if (lambda < 1)
        {
            // Grow only once the packing has relaxed at this size
            if (maxRel < growTol)
            {
                lambda = min(scalar(1), lambda*1.01);
            }
        }
        else if (maxRel < 0.5*inflate)
        {
            const scalarField d(2*radii);
            if (granuleGeometry::minimumGap(x, d, 2*rMax) > 0)
            {
                return sweep;
            }
        }
    }

    return -1;
}

//- Hard-sphere Monte Carlo displacements of amplitude delta (monodisperse
//  radius r): moves that would overlap or leave the region are rejected,
//  so the packing stays valid throughout. Returns the number of sweeps.
label jitter
(
    pointField& x,
    const scalar r,
    const point& c,
    const scalar R,
    const scalar Ri,
    const scalar delta,
    const label nSweeps,
    Random& rnd
)
{
    if (delta <= 0)
    {
        return 0;
    }

    // Cells of 2r + 2 delta: every particle that can touch a trial position
    // is within the 27 cells of the list built at the start of the sweep
    pointBins cells(cubeBins(c, R, 2*r + 2*delta));
    const scalar contactSqr = sqr(2*r);

    for (label sweep = 0; sweep < nSweeps; ++sweep)
    {
        cells.build(x, packingOrder);
        forAll(x, i)
        {
            const point trial =
                x[i] + 2*delta*(rnd.sample01<vector>() - 0.5*vector::one);
            const scalar rt = mag(trial - c);
            if (rt > R - r || (Ri > 0 && rt < Ri + r))
            {
                continue;
            }
            bool free = true;
            cells.forNeighbours
            (
                trial,
                [&](const label j)
                {
                    if (free && j != i && magSqr(trial - x[j]) < contactSqr)
                    {
                        free = false;
                    }
                }
            );
            if (free)
            {
                x[i] = trial;
            }
        }
    }

    return nSweeps;
}

} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granuleGeometry::minimumGap
(
    const UList<point>& positions,
    const UList<scalar>& diameters,
    const scalar dRef
)
{
    if (positions.size() < 2)
    {
        return GREAT;
    }

    const boundBox bb(positions, false);
    const point c = bb.centre();
    const scalar halfWidth = 0.5*cmptMax(bb.span()) + dRef;
    const scalar dMax = max(diameters);

    pointBins cells(cubeBins(c, halfWidth, dMax*1.01));
    cells.build(positions, packingOrder);

    scalar gap = GREAT;
    forAll(positions, i)
    {
        cells.forNeighbours
        (
            positions[i],
            [&](const label j)
            {
                if (j > i)
                {
                    gap = min
                    (
                        gap,
                        mag(positions[i] - positions[j])
                      - 0.5*(diameters[i] + diameters[j])
                    );
                }
            }
        );
    }

    return gap/dRef;
}


Foam::granuleGeometry::packingStats Foam::granuleGeometry::packSphere
(
    const packingSpec& spec,
    pointField& positions,
    scalarField& diameters
)
{
    const scalar pi = constant::mathematical::pi;
    const scalar R = spec.radius;
    const scalar Ri = spec.innerRadius;

    if (R <= 0 || Ri < 0 || Ri >= R)
    {
        FatalErrorInFunction
            << "0 <= innerRadius < radius required, got radius " << R
            << " innerRadius " << Ri << exit(FatalError);
    }
    if (spec.diameter <= 0 || spec.diameter*exp(3*spec.sigmaLn) > R - Ri)
    {
        FatalErrorInFunction
            << "The largest particle (diameter " << spec.diameter
            << " times exp(3 sigma)) must fit the region of thickness "
            << R - Ri << exit(FatalError);
    }
    if (spec.sigmaLn < 0)
    {
        FatalErrorInFunction
            << "sigma >= 0 required, got " << spec.sigmaLn
            << exit(FatalError);
    }

    if (spec.diameter2 > 0 && spec.method != "random")
    {
        FatalErrorInFunction
            << "A bimodal mixture (diameter2 " << spec.diameter2 << ") needs"
            << " method random, got " << spec.method << exit(FatalError);
    }

    const scalar vRegion = 4.0/3.0*pi*(pow3(R) - pow3(Ri));
    DynamicList<point> pts;
    DynamicList<scalar> ds;
    packingStats stats;

    if (spec.method == "sc" || spec.method == "fcc")
    {
        latticePoints(spec, 1, pts);
        ds.setSize(pts.size(), spec.diameter);
    }
    else if (spec.method == "random")
    {
        if (spec.solidFraction <= 0 || spec.solidFraction > maxRandomFraction)
        {
            FatalErrorInFunction
                << "0 < solidFraction <= " << maxRandomFraction
                << " (random close packing) required, got "
                << spec.solidFraction << exit(FatalError);
        }

        Random rnd(spec.seed);
        const scalar vTarget = spec.solidFraction*vRegion;

        if (spec.diameter2 > 0)
        {
            if (spec.sigmaLn > 0)
            {
                FatalErrorInFunction
                    << "A bimodal mixture (diameter2 " << spec.diameter2
                    << ") takes monodisperse sizes: sigma must be 0, got "
                    << spec.sigmaLn << exit(FatalError);
            }
            if (spec.volumeShare2 <= 0 || spec.volumeShare2 >= 1)
            {
                FatalErrorInFunction
                    << "0 < volumeShare2 < 1 required, got "
                    << spec.volumeShare2 << exit(FatalError);
            }
            if (spec.diameter2 > R - Ri)
            {
                FatalErrorInFunction
                    << "The second size (diameter2 " << spec.diameter2
                    << ") must fit the region of thickness " << R - Ri
                    << exit(FatalError);
            }
            const scalar vp1 = pi/6*pow3(spec.diameter);
            const scalar vp2 = pi/6*pow3(spec.diameter2);
            const label n1 = label((1 - spec.volumeShare2)*vTarget/vp1 + 0.5);
            const label n2 = label(spec.volumeShare2*vTarget/vp2 + 0.5);
            ds.setSize(n1 + n2, spec.diameter);
            for (label i = n1; i < n1 + n2; ++i)
            {
                ds[i] = spec.diameter2;
            }
        }
        else if (spec.sigmaLn <= 0)
        {
            const scalar vp = pi/6*pow3(spec.diameter);
            ds.setSize(label(vTarget/vp + 0.5), spec.diameter);
        }
        else
        {
            // Draw until the next particle would overshoot more than stop
            scalar v = 0;
            while (true)
            {
                const scalar g = max(min(rnd.GaussNormal<scalar>(), 3.0), -3.0);
                const scalar d = spec.diameter*exp(spec.sigmaLn*g);
                const scalar vp = pi/6*pow3(d);
                if (v + 0.5*vp > vTarget)
                {
                    break;
                }
                ds.append(d);
                v += vp;
            }
        }

        // Uniform in the region: rejection from the enclosing cube
        pts.setSize(ds.size());
        forAll(pts, i)
        {
            const scalar r = 0.5*ds[i];
            while (true)
            {
                const vector u = 2*rnd.sample01<vector>() - vector::one;
                const scalar mu = mag(u)*R;
                if (mu <= R - r && mu >= Ri + r)
                {
                    pts[i] = spec.centre + R*u;
                    break;
                }
            }
        }

        pointField x;
        x.transfer(pts);
        scalarField radii(0.5*scalarField(ds));
        stats.sweeps = relax
        (
            x, radii, spec.centre, R, Ri, spec.solidFraction,
            spec.maxSweeps, rnd
        );
        if (stats.sweeps < 0)
        {
            FatalErrorInFunction
                << "Could not relax " << x.size() << " particles to solid"
                << " fraction " << spec.solidFraction << " within "
                << spec.maxSweeps << " sweeps: the packing jams; use a lower"
                << " fraction or more sweeps" << exit(FatalError);
        }
        pts.transfer(x);
        ds = 2*radii;
    }
    else if (spec.method == "jittered")
    {

        if (spec.solidFraction <= 0 || spec.solidFraction > maxRandomFraction)
        {
            FatalErrorInFunction
                << "0 < solidFraction <= " << maxRandomFraction
                << " required, got " << spec.solidFraction << exit(FatalError);
        }
        if (spec.sigmaLn > 0)
        {
            FatalErrorInFunction
                << "The jittered lattice is monodisperse: use method random"
                << " for log-normal sizes" << exit(FatalError);
        }

        const scalar vp = pi/6*pow3(spec.diameter);
        const label n = label(spec.solidFraction*vRegion/vp + 0.5);

        // The widest FCC lattice that still holds n points in the region
        const scalar phiFcc = pi/(3*sqrt(2.0));
        scalar stretch = cbrt(phiFcc/spec.solidFraction);
        packingSpec fcc(spec);
        fcc.method = "fcc";
        while (true)
        {
            pts.clear();
            latticePoints(fcc, stretch, pts);
            if (pts.size() >= n || stretch <= 1)
            {
                break;
            }
            stretch = max(scalar(1), stretch*0.995);
        }
        if (pts.size() < n)
        {
            FatalErrorInFunction
                << "Even a touching FCC lattice holds only " << pts.size()
                << " of the " << n << " particles" << exit(FatalError);
        }

        // A random subset of n points (partial Fisher-Yates shuffle)
        Random rnd(spec.seed);
        for (label i = 0; i < n; ++i)
        {
            const label j = i + min
            (
                label(rnd.sample01<scalar>()*(pts.size() - i)),
                pts.size() - i - 1
            );
            Swap(pts[i], pts[j]);
        }
        pts.setSize(n);
        ds.setSize(n, spec.diameter);

        pointField x;
        x.transfer(pts);
        stats.sweeps = jitter
        (
            x, 0.5*spec.diameter, spec.centre, R, Ri,
            0.5*(stretch*spec.diameter - spec.diameter), 50, rnd
        );
        pts.transfer(x);
    }
    else
    {
        FatalErrorInFunction
            << "Unknown packing method " << spec.method
            << ", valid methods: (random jittered sc fcc)"
            << exit(FatalError);
    }

    positions.transfer(pts);
    diameters.transfer(ds);

    stats.nParticles = positions.size();
    scalar vSolid = 0;
    for (const scalar d : diameters)
    {
        vSolid += pi/6*pow3(d);
    }
    stats.solidFraction = vSolid/vRegion;
    stats.minGap = minimumGap(positions, diameters, spec.diameter);

    return stats;
}


// ************************************************************************* //
