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

    faceCurvature gives the CSF's face curvature kappa_f in the force
    sigma kappa_f snGrad(alpha) (balanced-force). If kappa_f were constant
    across the interface band, the force would be the face gradient of
    sigma kappa alpha and the pressure would balance it exactly; what
    varies drives spurious currents. The smoothed alpha's level sets are
    nested (kappa = 2/r for a sphere), so across the band kappa_f changes
    by ~2h/R, and the faces in the gas with a small alpha tail carry that
    change onto light, nearly inviscid gas. The methods:
    - smoothed: kappa_f linear between the cells (today's CSF);
    - weighted: kappa_f = (w_o kappa_o + w_n kappa_n)/(w_o + w_n),
      w = |grad alpha|, so faces take the curvature of the cell nearer the
      interface;
    - extended: the interface's curvature, constant along the normal: in
      the cells next to the 0.5 crossing (interfaceDistance.H's layer 0)
      kappa is brought from the cell centre to the surface by the sphere's
      parallel-surface law kappa_0 = kappa/(1 + kappa D/2) (D the signed
      distance), averaged 3 times over the cell and its layer-0
      neighbours, then extended 3 layers outwards and inwards;
    - distance: as extended, with kappa = -div(n) of the signed distance
      to the smoothed alpha's 0.5 level (accurate normals: the distance is
      nearly linear), and the mean-curvature shift the smoothing gave that
      level undone (uniform meshes: nSmooth h^2/12 of heat-equation time).
    Static drop, 500 um, 30 cells per mm, sigma = 70.7 mN/m, 8 passes
    (validation/surfaceTension): largest spurious speed 11 mm/s (smoothed),
    2.4 (weighted), 1.1 (extended, distance); Laplace jump -2.6, -2.5,
    -3.1, -1.6 %.
    sharpenedAlpha is the SSF's alpha (Raeini, Blunt, Bijeljic, J. Comput.
    Phys. 231 (2012) 5653): the force acts only where c/2 < alpha < 1 -
    c/2, not in the thin tails of alpha.

SourceFiles
    interfaceCurvature.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleInterfaceCurvature_H
#define sprayGranuleInterfaceCurvature_H

#include "volFields.H"
#include "surfaceFields.H"
#include "Enum.H"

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

//- How faceCurvature takes the curvature to the faces
enum class csfCurvature { smoothed, weighted, extended, distance };

//- Their keywords: smoothed, weighted, extended, distance
extern const Enum<csfCurvature> csfCurvatureNames;

//- Face curvature [1/m] for the CSF force sigma kappa_f snGrad(alpha),
//  the curvature from alpha smoothed nSmooth times (distance: from the
//  signed distance) taken to the faces by 'method'
tmp<surfaceScalarField> faceCurvature
(
    const volScalarField& alpha,
    const label nSmooth,
    const csfCurvature method
);

//- alpha sharpened for the force (SSF): (alpha - c/2)/(1 - c) clipped to
//  [0, 1], 0 <= c < 1 (c = 0: alpha itself)
tmp<volScalarField> sharpenedAlpha
(
    const volScalarField& alpha,
    const scalar c
);

} // End namespace sprayGranule
} // End namespace Foam

#endif
