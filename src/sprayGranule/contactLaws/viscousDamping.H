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
#include "symmTensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- The pair's damping coefficient gamma sqrt(rBar h) of eq. 8 [kg/s]
//  \param gamma  damping coefficient [Pa s]
inline scalar dampingCoefficient(const contactGeometry& g, const scalar gamma)
{
    return gamma*g.sqrtRBar*g.sqrtH;
}


//- An upper bound of the largest eigenvalue of a symmetric positive
//  semi-definite tensor, tr/3 + sqrt((2/3) |dev|^2) (exact for rank one
//  and for isotropic tensors): for a particle's damping tensor
//  sum_j c_ij n n, the step limit of the explicit damping
inline scalar largestEigenvalueBound(const symmTensor& D)
{
    const symmTensor B(dev(D));
    return tr(D)/3 + std::sqrt((2.0/3.0)*(B && B));
}


//- Damping force on i, eq. 8 [N]
//  \param gamma  damping coefficient [Pa s]: gamma sqrt(rBar h) dh/dt is N
inline scalar dampingForceMag(const contactGeometry& g, const scalar gamma)
{
    return -dampingCoefficient(g, gamma)*(g.vRel & g.n);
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
