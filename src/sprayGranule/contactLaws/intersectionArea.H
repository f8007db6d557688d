/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The area A of eq. 9 of Breinlinger et al. (2015): the circle in which two
    spheres intersect (paper-notes.md; LIGGGHTS' cohesion sjkr uses the same
    area), exact for unequal radii and any overlap:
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

    Against a flat wall (the limit r_j -> infinity) the circle is the disc
    pi (r^2 - d^2), d the distance of the centre from the wall.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_intersectionArea_H
#define contactLaws_intersectionArea_H

#include "scalar.H"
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


//- The same with 1/d known (the contact geometry has it) [m^2]
inline scalar intersectionArea
(
    const scalar rI,
    const scalar rJ,
    const scalar d,
    const scalar invD
)
{
    const scalar f1 = rI + rJ - d;
    const scalar f2 = d + rI - rJ;
    const scalar f3 = d - rI + rJ;

    if (f1 <= 0 || f2 <= 0 || f3 <= 0)
    {
        return 0;
    }

    return
        (0.25*constant::mathematical::pi)*f1*f2*f3*(d + rI + rJ)
       *(invD*invD);
}



//- Area of the disc where a sphere of radius r at distance d from a plane
//  cuts it [m^2]
inline scalar wallIntersectionArea(const scalar r, const scalar d)
{
    if (d >= r)
    {
        return 0;
    }
    return constant::mathematical::pi*(r - d)*(r + d);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
