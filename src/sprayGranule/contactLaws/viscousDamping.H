/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Viscous normal damping, eq. 8 of Breinlinger et al. (2015):
        \f[
            F_v = -\gamma \sqrt{\bar{r} h} (v_{ij} \cdot \hat{x}_{ij})
                  \hat{x}_{ij}
        \f]
    with v_ij = v_i - v_j and x_ij from j to i. It opposes approach and also
    opposes separation (an attractive force while the pair separates), as
    the paper states; no clipping to a repulsive total is applied, because
    that would be a different law. The damping rises with sqrt(h), so the
    restitution coefficient depends on the impact speed (viscoelastic
    spheres, Brilliantov et al. 1996).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_viscousDamping_H
#define contactLaws_viscousDamping_H

#include "contactData.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- Damping force on i, eq. 8 [N]
//  \param gamma  damping coefficient [Pa s]: gamma sqrt(rBar h) dh/dt is N
inline scalar dampingForceMag(const contactGeometry& g, const scalar gamma)
{
    return -gamma*g.sqrtRBar*g.sqrtH*(g.vRel & g.n);
}


inline vector dampingForce(const contactGeometry& g, const scalar gamma)
{
    return dampingForceMag(g, gamma)*g.n;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
