/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Cohesion, eq. 9 of Breinlinger et al. (2015):
        \f[
            F_c = -\omega A \hat{x}_{ij}
        \f]
    with A the exact area of the circle in which the two bodies intersect
    (intersectionArea.H), stored in the contact geometry because it differs
    for sphere-sphere and sphere-wall contacts.

    Which area: the paper's literal law takes the present intersection.
    Its bond is then weak: against Hertz (eq. 7) the net normal force
        F(h) = omega A(h) - (2/3) Ebar sqrt(rBar) h^{3/2},  A = 2 pi rBar h
    (equal spheres, small overlap) attracts only below the equilibrium
    overlap h_eq = (3 pi omega sqrt(rBar)/Ebar)^2, and the largest pull a
    bond resists (at h = 4 h_eq/9) is
        F_pull = (4/27) 2 pi rBar omega h_eq   (cohesionPullOff below),
    2e-9 N at omega = 50 kN/m^2, E = 1e7 Pa, r = 10 um: 160 times less than
    the capillary pull pi r sigma (1 + cos Theta) = 3.3e-7 N at sigma0.
    F_pull grows as omega^3/Ebar^2, so a stiffer particle holds even less.
    The alternative, the area of the largest intersection the contact has
    had since it formed (a lump of primary particles pressed into its
    neighbour flattens plastically and keeps the flat it was pressed to),
    holds omega A(h_max) until the spheres part: the contact that a
    capillary load pressed to 0.5 % of r holds 8e-8 N at 50 kN/m^2.
    cohesionAreaHistory() keeps h_max; cohesionArea() picks the area.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_intersectionCohesion_H
#define contactLaws_intersectionCohesion_H

#include "contactData.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- Cohesion force on i, eq. 9 [N]
//  \param omega  effective cohesion [N/m^2] (eqs. 15-16)
inline vector cohesionForce(const contactGeometry& g, const scalar omega)
{
    return -omega*g.area*g.n;
}


//- Cohesion force on i with a given area [N]
inline vector cohesionForce
(
    const contactGeometry& g,
    const scalar omega,
    const scalar area
)
{
    return -omega*area*g.n;
}


//- Update the largest overlap h_max [m] the contact has had (zero once
//  apart: a new contact starts a new bond)
inline void cohesionAreaHistory(const contactGeometry& g, scalar& hMax)
{
    hMax = (g.h > 0 ? max(hMax, g.h) : 0);
}


//- The area of cohesionArea maximum [m^2]: the intersection at the largest
//  overlap h_max >= g.h the pair has had (the present one while loading)
inline scalar cohesionArea(const contactGeometry& g, const scalar hMax)
{
    if (hMax <= g.h)
    {
        return g.area;
    }
    return intersectionArea(g.rI, g.rJ, g.rI + g.rJ - hMax);
}


//- Largest pull [N] that a bond of the present-area law resists between
//  equal spheres at small overlap: (4/27) 2 pi rBar omega h_eq, h_eq =
//  (3 pi omega sqrt(rBar)/Ebar)^2 (see the description)
inline scalar cohesionPullOff
(
    const scalar omega,
    const scalar Ebar,
    const scalar rBar
)
{
    const scalar s = 3*constant::mathematical::pi*omega*std::sqrt(rBar)/Ebar;
    return (4.0/27.0)*constant::mathematical::twoPi*rBar*omega*s*s;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
