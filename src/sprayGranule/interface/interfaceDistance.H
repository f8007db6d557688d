/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Signed distance to the alpha = 0.5 surface in a band of cells around it,
    for the surface-tension curvature (interfaceCurvature.H): distanceBand.H
    with the mean of a cell's crossings (a symmetric drop stays symmetric),
    bounded beyond the band. extendField carries a cell field out of the
    band layer by layer.

SourceFiles
    interfaceDistance.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleInterfaceDistance_H
#define sprayGranuleInterfaceDistance_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

//- Signed distance D [m] to the alpha = 0.5 surface (positive in the
//  liquid) in the cells within nLayers of it. layer gets each cell's layer
//  (0 next to the surface, -1 beyond nLayers), where D is
//  +-(nLayers + 1) cell widths by phase, so that gradients stay bounded.
//  Coupled patches are followed, walls are not crossed.
tmp<volScalarField> interfaceDistance
(
    const volScalarField& alpha,
    const label nLayers,
    labelField& layer
);

//- Extends a cell field from the cells with layer >= 0 set to nLayers
//  more layers: an unset cell takes the mean of its set face neighbours
//  (also across coupled patches), layer by layer. Unset cells are those
//  with layer < 0; 'layer' is updated.
void extendField
(
    volScalarField& f,
    labelField& layer,
    const label nLayers
);

} // End namespace sprayGranule
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
