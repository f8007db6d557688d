/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Radial profile of local solid fraction and the shell/core threshold rule
    (see granuleGeometry.H).

\*---------------------------------------------------------------------------*/

#include "granuleGeometry.H"
#include "mathematicalConstants.H"
#include "error.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::granuleGeometry::radialProfile Foam::granuleGeometry::computeProfile
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const voronoiResult& cells,
    const point& centre,
    const scalar width,
    const bool includeBoundary
)
{
    if (width <= 0)
    {
        FatalErrorInFunction
            << "Shell width > 0 required, got " << width << exit(FatalError);
    }

    scalar rMax = 0;
    for (const point& p : centres)
    {
        rMax = max(rMax, mag(p - centre));
    }
    const label nShells = label(rMax/width) + 1;

    radialProfile prof;
    prof.width = width;
    prof.rMid.setSize(nShells);
    prof.solidFraction.setSize(nShells, 0);
    prof.solidVolume.setSize(nShells, 0);
    prof.voronoiVolume.setSize(nShells, 0);
    prof.count.setSize(nShells, 0);

    forAll(prof.rMid, k)
    {
        prof.rMid[k] = (k + 0.5)*width;
    }

    const scalar fourThirdsPi = 4.0/3.0*constant::mathematical::pi;
    forAll(centres, i)
    {
        if (cells.boundary[i] && !includeBoundary)
        {
            continue;
        }
        const label k = min(label(mag(centres[i] - centre)/width), nShells-1);
        prof.solidVolume[k] += fourThirdsPi*pow3(radii[i]);
        prof.voronoiVolume[k] += cells.volume[i];
        ++prof.count[k];
    }

    forAll(prof.solidFraction, k)
    {
        if (prof.voronoiVolume[k] > 0)
        {
            prof.solidFraction[k] = prof.solidVolume[k]/prof.voronoiVolume[k];
        }
    }

    return prof;
}


Foam::granuleGeometry::shellCore Foam::granuleGeometry::shellAndCore
(
    const radialProfile& profile,
    const UList<point>& centres,
    const UList<scalar>& radii,
    const voronoiResult& cells,
    const point& centre,
    const scalar relThreshold,
    const label minCount
)
{
    if (relThreshold <= 0 || relThreshold >= 1)
    {
        FatalErrorInFunction
            << "0 < threshold < 1 required (a fraction of the densest"
            << " shell's solid fraction), got " << relThreshold
            << exit(FatalError);
    }

    shellCore sc;

    scalar rMean = 0;
    forAll(centres, i)
    {
        sc.outerRadius = max(sc.outerRadius, mag(centres[i] - centre) + radii[i]);
        rMean += radii[i];
    }
    rMean /= max(radii.size(), 1);

    forAll(profile.count, k)
    {
        if (profile.count[k] >= minCount)
        {
            sc.reference = max(sc.reference, profile.solidFraction[k]);
        }
    }
    sc.threshold = relThreshold*sc.reference;

    // Inwards from the outside: find the dense shell, then its inner end
    label kDense = -1;
    for (label k = profile.count.size() - 1; k >= 0; --k)
    {
        if (profile.count[k] < minCount)
        {
            // Too few cells to measure, or a void without any: not an end
            continue;
        }
        const scalar phi = profile.solidFraction[k];
        if (phi >= sc.threshold)
        {
            kDense = k;
        }
        else if (kDense >= 0)
        {
            const scalar phiD = profile.solidFraction[kDense];
            const scalar f = (sc.threshold - phi)/max(phiD - phi, VSMALL);
            const scalar rCross =
                profile.rMid[k] + f*(profile.rMid[kDense] - profile.rMid[k]);

            // The porous particles of this shell face the core: it ends at
            // their inner surface, |x - c| - r, on average
            const scalar rIn = k*profile.width;
            const scalar rOut = rIn + profile.width;
            scalar sumR = 0;
            label nPorous = 0;
            forAll(centres, i)
            {
                const scalar ri = mag(centres[i] - centre);
                if
                (
                    ri >= rIn && ri < rOut && !cells.boundary[i]
                 && cells.volume[i] > 0
                 && 4.0/3.0*constant::mathematical::pi*pow3(radii[i])
                   < sc.threshold*cells.volume[i]
                )
                {
                    sumR += ri - radii[i];
                    ++nPorous;
                }
            }
            sc.coreRadius =
                nPorous
              ? max(scalar(0), sumR/nPorous)
              : max(scalar(0), rCross - rMean);
            break;
        }
    }

    sc.shellThickness = sc.outerRadius - sc.coreRadius;

    return sc;
}


// ************************************************************************* //
