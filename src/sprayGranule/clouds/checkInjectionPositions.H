/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Function
    Foam::sprayGranule::checkInjectionPositions

Description
    Checks the positions files of a cloud's manualInjection models before
    the cloud is built, so that a malformed file ends in a FatalIOError that
    names the file and the particle instead of a parcel lost, a silent
    empty granule, or the contact law exploding on the first step:

    - the file cannot be read (missing, empty, no FoamFile header) or holds
      no position: a granule without particles;
    - a centre outside the mesh (unless the model sets ignoreOutOfBounds,
      which asks for such positions to be dropped): v1912's own error
      ("Cannot find parcel injection cell") names neither file nor index;
    - a centre outside the drop: when the field holds liquid anywhere
      (alpha > outsideAlpha), neither the particle's cell nor any face
      neighbour (across processor and cyclic patches too, so that a
      decomposed case accepts what the serial one does) holds
      alpha > outsideAlpha, i.e. the centre is about a
      cell or more away from any liquid (a particle resting at the surface,
      centre within r of it, passes). A dry field (DEM-only cases) is not
      checked, nor a model with 'requireInLiquid false' (optional, default
      true; particles placed in the gas on purpose, e.g. validation/momentum's
      sphere of particles around a flat surface);
    - overlapping particles: centres i, j closer than
      (1 - maxOverlap)(d_i + d_j)/2, d the smallest diameter the
      injector's sizeDistribution can draw (a pair that overlaps by more
      than maxOverlap of its mean diameter whatever the drawn sizes). The
      default maxOverlap = 0.05 passes touching packings (granulePack:
      gaps >= 0) and the compressed starts of validation/demContact (2 %),
      and refuses overlaps at which the Hertz law (small overlaps) no
      longer holds and the stored elastic energy throws the particles
      apart (a duplicated line: overlap 100 %).

    The drop and overlap checks apply when the run starts at t <= 0, where
    manualInjection injects; a restart checks only the mesh bounds. An
    inactive cloud (solution { active false; }) is not checked: it injects
    nothing and needs no positions file.
    Collective: every processor must call it (each reads the whole file,
    like manualInjection); every verdict is reduced over the processors.

SourceFiles
    checkInjectionPositions.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleCheckInjectionPositions_H
#define sprayGranuleCheckInjectionPositions_H

#include "dictionary.H"
#include "volFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

//- Largest accepted initial overlap, as a fraction of the mean diameter
static const scalar maxInitialOverlap = 0.05;

//- Liquid fraction below which a cell counts as gas for the drop check
static const scalar outsideAlpha = 1e-3;

//- Whether the cloud's properties (the whole <cloudName>Properties) make it
//  active: solution.active, true where it is missing (the cloud then names
//  the missing keyword itself). v1912 builds the injection models of an
//  inactive cloud too, and manualInjection reads its positions file: the
//  solver leaves an inactive cloud out instead
bool cloudActive(const dictionary& cloudProperties);

//- Check every manualInjection model of the cloud's properties dictionary
//  (the whole <cloudName>Properties) against the mesh of alpha and alpha;
//  nothing for an inactive cloud
void checkInjectionPositions
(
    const dictionary& cloudProperties,
    const volScalarField& alpha,
    const scalar maxOverlap = maxInitialOverlap
);

} // End namespace sprayGranule
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
