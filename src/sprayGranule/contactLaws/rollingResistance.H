/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    A rolling resistance: a model extension, not a law of the paper (its
    eq. 10 resists sliding only, so a bonded pair rolls round itself
    freely). The torque on particle i opposes the pair's relative rolling,
    the part of w_i - w_j normal to n (the twist about n is not resisted),
    with the constant-torque law of LIGGGHTS' rolling_friction cdt:
    \f[
        M_i = -\mu_r \bar{r} L \frac{w_r}{|w_r|}
    \f]
    L is the load: the cohesion force of eq. 9 (the bond; an adhesive
    contact resists rolling over its contact area) or the whole normal
    force. Below the speed w_0 it is viscous, -mu_r rBar L w_r/w_0, so the
    torque is continuous through w_r = 0 (no chatter); its coefficient is
    capped at cMax, which the caller sets from the sub-step so that the
    explicit step cannot reverse the rolling.

    M_j = -M_i: the pair's angular momentum about its contact point is
    changed, not its total.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_rollingResistance_H
#define contactLaws_rollingResistance_H

#include "contactData.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- The relative rolling angular velocity of i against j: w_i - w_j without
//  its component along n [1/s]
inline vector rollingVelocity
(
    const vector& n,
    const vector& wI,
    const vector& wJ
)
{
    const vector dw(wI - wJ);
    return dw - (dw & n)*n;
}


//- The rolling resistance torque on i [N m] for a contact with normal n,
//  effective radius rBar and load L [N]: limit mu_r rBar L, viscous below
//  wViscous [1/s], the viscous coefficient at most cMax [N m s]
inline vector rollingTorque
(
    const vector& n,
    const vector& wI,
    const vector& wJ,
    const scalar rBar,
    const scalar load,
    const scalar muR,
    const scalar wViscous,
    const scalar cMax
)
{
    const vector wR(rollingVelocity(n, wI, wJ));
    const scalar limit = muR*rBar*mag(load);
    const scalar c = min(limit/max(mag(wR), wViscous), cMax);
    return -c*wR;
}


} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
