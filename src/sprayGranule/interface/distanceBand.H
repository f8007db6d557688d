/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Function
    Foam::sprayGranule::distanceBand

Description
    The signed distance D [m] to the alpha = 0.5 surface (positive in the
    liquid) and its unit normal N in a band of cells around the surface,
    the one construction behind the capillary force's depth
    (surfaceDistance.H) and the CSF's curvature (interfaceDistance.H).

    Layer 0: the cells on either side of a face the 0.5 level crosses.
    With alpha linear between the two centres the surface cuts the
    centre-to-centre line at the fraction s = (0.5 - alpha_C)/(alpha_N -
    alpha_C); with the face normal n = unit(grad alpha_C + grad alpha_N)
    the distance of C is -s (x_N - x_C).n. Of a cell's crossings it takes
    (crossingRule)
    - nearest: the nearest one and its normal (zero where the gradients
      cancel);
    - mean: their mean and the normalised sum of their normals (along the
      centre line where the gradients cancel), so that the result does not
      depend on the face order (a symmetric drop stays symmetric).
    Layers 1..nLayers: D_C = D_N + (x_C - x_N).n_N averaged over the
    neighbours already set, n_C their normalised mean normal (grad alpha
    vanishes a few cells from a sharp surface, so the normal travels with
    the distance). Coupled patches are followed, walls are not crossed.

    layer gets each cell's layer (-1 outside the band), where the caller
    sets D (D and N are left as they were).

SourceFiles
    distanceBand.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleDistanceBand_H
#define sprayGranuleDistanceBand_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

//- Which of a cell's crossings of the 0.5 level sets its distance
enum class crossingRule
{
    nearest,
    mean
};

//- D and N in the cells within nLayers of alpha's 0.5 surface; layer
//  their layer (-1 outside)
void distanceBand
(
    const volScalarField& alpha,
    const label nLayers,
    const crossingRule rule,
    volScalarField& D,
    volVectorField& N,
    labelField& layer
);

} // End namespace sprayGranule
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
