/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Namespace
    Foam::granuleGeometry

Description
    Packings of spheres in a ball or a hollow ball (innerRadius > 0): the
    initial suspension of the drop (granulePack) and the synthetic granules
    with known answers of the tests and the validation.

    random
        N particles (monodisperse, or log-normal sizes drawn until their
        volume reaches the target) are placed uniformly at random in the
        region, shrunk by a factor lambda so that they start at a solid
        fraction of 0.25, and grown back in steps of 1% whenever the largest
        relative overlap has fallen below 2%. Overlaps are removed by
        Gauss-Seidel sweeps over the pairs of a cell list: each overlapping
        pair is pushed apart symmetrically by 1.95 times its overlap
        (successive over-relaxation), then particles are put back inside the
        walls. Particles are re-sorted by cell every 200 sweeps, so the
        output order is spatial, not random. Random sequential addition jams near 0.38;
        grow-and-relax reaches 0.6 and more because particles keep moving.
        Sizes are inflated by 1e-4 during the relaxation, so the final
        packing has a positive gap between every pair (checked exactly at
        the end). The result depends only on the seed (OpenFOAM's Random).
        Reaches 0.55 in ~250 sweeps at any N (100k particles: ~20 s) but
        0.6 needs ~600 sweeps at 10k and more at larger N.
        Bimodal (diameter2 > 0): round((1 - volumeShare2) V/v1) particles of
        diameter and round(volumeShare2 V/v2) of diameter2, V the target
        solid volume, relaxed together the same way.
    jittered
        Monodisperse only, fast at any N and fraction: the widest FCC
        lattice that holds N points in the region, a seeded random subset
        of N of its points, then 50 sweeps of hard-sphere Monte Carlo moves
        (amplitude half the lattice gap, moves that overlap rejected). Keeps
        a memory of the lattice at high fractions.
    sc, fcc
        Lattice points (touching spheres) whose spheres fit the region, the
        lattice shifted by a seeded random vector in its unit cell (seed 0:
        a lattice point at the centre). solidFraction is ignored.

SourceFiles
    spherePacking.C

\*---------------------------------------------------------------------------*/

#ifndef spherePacking_H
#define spherePacking_H

#include "pointField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granuleGeometry
{

//- What to pack
struct packingSpec
{
    //- Centre of the ball [m]
    point centre = Zero;

    //- Outer radius of the region the particles fill [m]
    scalar radius = 0;

    //- Inner radius (0: a full ball) [m]
    scalar innerRadius = 0;

    //- Target solid fraction of the region [-]
    scalar solidFraction = 0.3;

    //- Median particle diameter [m]
    scalar diameter = 0;

    //- Standard deviation of ln(d) (0: monodisperse); log-normal sizes are
    //  clipped to exp(+-3 sigma) about the median [-]
    scalar sigmaLn = 0;

    //- Diameter of the second size of a bimodal mixture (0: none; random
    //  method, monodisperse first size only) [m]
    scalar diameter2 = 0;

    //- Share of the solid volume in the second size, in (0, 1) [-]
    scalar volumeShare2 = 0.5;

    //- random, jittered, sc or fcc
    word method = "random";

    //- Seed of the random numbers
    label seed = 1;

    //- Largest number of relaxation sweeps
    label maxSweeps = 20000;
};


//- Statistics of a packing
struct packingStats
{
    label nParticles = 0;
    //- Achieved solid fraction of the region [-]
    scalar solidFraction = 0;
    //- Smallest surface gap between two particles, relative to the
    //  median diameter (> 0: no overlap) [-]
    scalar minGap = 0;
    label sweeps = 0;
};


//- Largest solid fraction the random method accepts (random close packing)
constexpr scalar maxRandomFraction = 0.64;

//- Fill the region; FatalError for impossible specifications
packingStats packSphere
(
    const packingSpec& spec,
    pointField& positions,
    scalarField& diameters
);

//- Smallest gap between particles (cell list), relative to dRef
scalar minimumGap
(
    const UList<point>& positions,
    const UList<scalar>& diameters,
    const scalar dRef
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granuleGeometry
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
