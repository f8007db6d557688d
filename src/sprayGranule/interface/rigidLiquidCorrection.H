/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The net force and torque of the CSF force on a closed liquid surface,
    removed as a rigid acceleration of the liquid.

    The continuous sigma kappa n delta has no resultant and no moment on a
    closed surface; the discrete one has both once kappa_f varies from
    face to face (a ragged surface among particles: up to 2e-6 N, enough to
    drift a granule at 0.46 m/s). The solver applies a face force density
    F_f [N/m^3] through the face fluxes (pEqn.H: phig = F_f rAUf |S_f|, and
    U += rAU reconstruct((phig - p flux)/rAUf)), so each cell c receives
        f_c = V_c reconstruct(F |S|)_c
            = V_c (sum_f S^_f S_f)^-1 . sum_f S^_f F_f |S_f|,
    the momentum predictor (UEqn.H) the same. The pressure's share of the
    same sums telescopes to the walls (for every closed cell sum_f S_f = 0
    and sum_f x_f ^ S_f = 0), so the fluid's momentum and angular
    momentum change by the net F = sum_c f_c and M = sum_c (x_c - X) ^ f_c
    (besides the walls). These are what receivedMoments returns, and what
    removeNetForce sets to zero, to round-off, by adding
        F'_f = rho_l alpha_f (A + B ^ (x_f - X)) . S^_f
    on the internal and coupled faces (X the liquid's centroid, alpha_f
    linear): a body force spread over the whole liquid, not a correction on
    the interface faces (which, tried, made a granule explode). F' is
    linear in (A, B): its received moments for the six unit vectors make
    the 6x6 system solved for (A, B). A rotation about X is not periodic:
    on a mesh with cyclic patches only A is solved for (3x3), and the
    torque is reported but kept.

SourceFiles
    rigidLiquidCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleRigidLiquidCorrection_H
#define sprayGranuleRigidLiquidCorrection_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

//- The net force [N] and moment [N m] a face force density gives the
//  fluid, and 'scale', the sum of the cells' |f_c| [N] (what the net
//  force would be if nothing cancelled)
struct forceMoments
{
    vector force = Zero;
    vector torque = Zero;
    scalar scale = 0;
};

//- The moments of the face force density F [N/m^3] as the solver's
//  face-flux form delivers it, the torque about 'about'
forceMoments receivedMoments(const surfaceScalarField& F, const point& about);

//- The liquid's centroid sum(alpha V x)/sum(alpha V); the mesh's centre
//  without liquid
point liquidCentroid(const volScalarField& alpha);

//- Adds to F the rigid acceleration rho_l alpha (A + B ^ (x - X)) of the
//  liquid that cancels its received net force and torque (X the liquid's
//  centroid). Returns the moments before; 'after' gets them after (zero
//  to round-off against 'scale'), A [m/s^2] and B [1/s^2] the acceleration
//  removed. Without liquid F is left as it is.
forceMoments removeNetForce
(
    surfaceScalarField& F,
    const volScalarField& alpha,
    const dimensionedScalar& rhoLiquid,
    forceMoments& after,
    vector& A,
    vector& B
);

} // End namespace sprayGranule
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
