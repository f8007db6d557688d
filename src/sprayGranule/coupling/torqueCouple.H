/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The torque that eq. 11's cell average loses. A coupling force F_p acts
    on the particle at x_p; its reaction enters the carrier in the
    particle's cell, i.e. at the cell centre x_c (and massWeightedSpread
    moves it further, to the mass centroid of the cell's neighbourhood).
    Each reaction then carries a spurious torque (x_c - x_p) x F_p. With
    ~1000 particles pulled by their capillary forces (~1e-7 N) at lever
    arms of up to half a cell (16 um) these do not cancel: measured in the
    drying granule, the fluid + particles' total angular momentum grew from
    zero as minus the summed lever-arm torque (direction to cos = -0.97..-1)
    and the granule with its drop spun at 140-1000 rad/s, rigidly (it did
    not loosen the granule: validation/momentum's README).

    This adds, for every cell i, a couple (zero net force) over the same
    neighbourhood N(i) (i and its face neighbours) that restores the moment
    the particles' reactions have about x_i:
        C_i = T_i - (Xbar_i - x_i) x F_i   (spread)   or   C_i = T_i,
    T_i the reactions' moment about x_i (from the engine's
    <cloud>:UTransMoment), F_i the cell's reaction, Xbar_i the mass
    centroid of N(i). The couple's forces are mass weighted, like the
    spread (a couple on a gas cell would accelerate it 1000x more):
        g_j = m_j lambda_i x d_j,   d_j = x_j - Xbar_i,   j in N(i),
    which sum to zero (sum m_j d_j = 0) and have the moment
    sum_j d_j x g_j = J_i lambda_i, J_i = sum_j m_j (|d_j|^2 I - d_j d_j),
    so lambda_i = J_i^-1 C_i. Total force and total moment are then
    exactly those of the particles' reactions.

    Used with 'torque cells' (cloudCoupling); not the
    default: the couples act at the cell scale with up to half a reaction's
    strength, and at 3 and 10 sigma0 they pushed the studies' granules past
    the overlap limit.

SourceFiles
    torqueCouple.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleTorqueCouple_H
#define sprayGranuleTorqueCouple_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

//- The couple force density [N/m^3] to add to the reaction density f
//  [N/m^3] (before any spreading) so that every cell's reaction has the
//  moment T [N m] about its centre. spread: f is deposited by
//  massWeightedSpread (its own moment is compensated), else in the cell.
tmp<volVectorField> torqueCouple
(
    const volVectorField& f,
    const vectorField& T,
    const volScalarField& rho,
    const bool spread
);

} // End namespace sprayGranule
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
