/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Cohesion, eq. 9 of Breinlinger et al. (2015):
        \f[
            F_c = -\omega A \hat{x}_{ij}
        \f]
    with A the area of the circle in which the two spheres intersect
    (paper-notes.md; LIGGGHTS' cohesion sjkr uses the same area), exact for
    unequal radii and any overlap:
        \f[
            A = \pi a^2, \qquad
            a^2 = \frac{(r_i + r_j - d)(d + r_i - r_j)(d - r_i + r_j)
                        (d + r_i + r_j)}{4 d^2}
        \f]
    The factored form of 4 d^2 r_i^2 - (d^2 + r_i^2 - r_j^2)^2 avoids the
    cancellation of the textbook form at small overlaps, where
    A -> 2 pi rBar h. The circle shrinks to a point when the smaller sphere
    touches the larger from inside (d = |r_i - r_j|); for a sphere wholly
    inside the other there is no circle and A = 0.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_intersectionCohesion_H
#define contactLaws_intersectionCohesion_H

#include "contactData.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- Area of the circle where spheres of radii rI, rJ at centre distance d
//  intersect [m^2]
inline scalar intersectionArea
(
    const scalar rI,
    const scalar rJ,
    const scalar d
)
{
    const scalar f1 = rI + rJ - d;
    const scalar f2 = d + rI - rJ;
    const scalar f3 = d - rI + rJ;

    if (f1 <= 0 || f2 <= 0 || f3 <= 0)
    {
        // Apart, or one sphere wholly inside the other: no circle
        return 0;
    }

    return
        constant::mathematical::pi*f1*f2*f3*(d + rI + rJ)/(4*d*d);
}


//- Cohesion force on i, eq. 9 [N]
//  \param omega  effective cohesion [N/m^2] (eqs. 15-16)
inline vector cohesionForce(const contactGeometry& g, const scalar omega)
{
    return -omega*intersectionArea(g.rI, g.rJ, g.d)*g.n;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
