/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Function
    Foam::sprayGranule::surfaceDistance

Description
    The signed distance [m] to the alpha = 0.5 surface of a VoF field,
    positive in the liquid (alpha = 1), in the cells near the surface
    (distanceBand.H with the nearest of a cell's crossings) and nLayers
    layers beyond; elsewhere +-GREAT by phase. Walls and other plain
    patches take the cell value (zero gradient), so that point values
    continue the distance.

    A distance is linear across a flat surface, so its tet-linear
    (cellPoint) interpolant is exact there: the capillary force of eq. 14
    takes a particle's depth from it (CapillaryForce, depth distance).

    The field is registered on the mesh under the given name and rebuilt in
    place at every call.

SourceFiles
    surfaceDistance.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleSurfaceDistance_H
#define sprayGranuleSurfaceDistance_H

#include "volFields.H"

namespace Foam
{
namespace sprayGranule
{

//- Rebuild the signed distance to alpha's 0.5 surface in nLayers layers of
//  cells beyond the cells next to it; registered on the mesh as name
const volScalarField& surfaceDistance
(
    const volScalarField& alpha,
    const label nLayers,
    const word& name
);

} // End namespace sprayGranule
} // End namespace Foam

#endif
