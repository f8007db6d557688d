/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Curvature of a VoF interface from a smoothed phase fraction.

    kappa = -div(n), n = grad(alpha_s)/|grad(alpha_s)| taken on faces, with
    alpha_s = alpha after nSmooth passes of the cell -> face -> cell filter
    (Lafaurie et al., J. Comput. Phys. 113 (1994) 134). n points into the
    liquid, so kappa = +2/R for a drop of radius R (convex liquid).

    Why: on interFoam's sharp interface, -div(n) from alpha itself
    averages 0.78 of 2/R over a sphere at 20, 30 and 45 cells per mm alike,
    so the Laplace jump and the evaporation rate of eq. 5 are both ~20 %
    low whatever the mesh. 2/4/8/12 passes give 0.91/0.94/0.97/0.98.
    The evaporation model and the solver's surface tension use it.

SourceFiles
    interfaceCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleInterfaceCurvature_H
#define sprayGranuleInterfaceCurvature_H

#include "volFields.H"

namespace Foam
{
namespace sprayGranule
{

//- Curvature [1/m] of the alpha = 0.5 interface from alpha smoothed
//  nSmooth times; nSmooth = 0 gives interfaceProperties' -div(n) without
//  the wall contact-angle correction
tmp<volScalarField> smoothedCurvature
(
    const volScalarField& alpha,
    const label nSmooth
);

} // End namespace sprayGranule
} // End namespace Foam

#endif
