/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Signed distance to the alpha = 0.5 surface in a band of cells around it,
    for the surface-tension curvature (interfaceCurvature.H).

    Layer 0: the cells on either side of a face the 0.5 level crosses. With
    alpha linear between the two centres the surface cuts the face's
    centre-to-centre line at the fraction s = (0.5 - alpha_C)/(alpha_N -
    alpha_C); with the face normal n = unit(grad alpha_C + grad alpha_N)
    the distance of C is -s (x_N - x_C).n, averaged over C's crossings
    (with n), so that the result does not depend on the face order.
    Layers 1..nLayers: D_C = D_N + (x_C - x_N).n_N averaged over the
    neighbours already set, n_C their normalised mean normal (grad alpha
    vanishes a few cells from a sharp surface, so the normal travels with
    the distance). The same construction as the capillary force's
    depth field (CapillaryForce::updateDepthField), kept separate here
    while that one moves.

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
