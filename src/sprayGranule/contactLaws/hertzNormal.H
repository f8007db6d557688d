/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Elastic normal repulsion, eq. 7 of Breinlinger et al. (2015), after Hertz:
        \f[
            F_e = \frac{2}{3} \bar{E} \sqrt{\bar{r}} h^{3/2} \hat{x}_{ij},
            \qquad \bar{E} = \frac{E}{1 - \nu^2}
        \f]
    which is the textbook (4/3) E* sqrt(R*) h^{3/2} with E* = Ebar/2 for two
    particles of one material (paper-notes.md).

    Also the time scales the pair model uses to choose its sub-cycles:
    - Hertz contact time of a head-on elastic impact at speed v,
      t_c = 2.868 (m*^2/(rBar E*^2 v))^{1/5} (Johnson, Contact Mechanics,
      eq. 11.24; 2.868 = 2.9432 (15/16)^{2/5});
    - Rayleigh time pi r sqrt(rho/G)/(0.1631 nu + 0.8766), the period of the
      surface wave that limits explicit DEM steps in dense packings.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_hertzNormal_H
#define contactLaws_hertzNormal_H

#include "contactData.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- Effective modulus Ebar = E/(1 - nu^2) of eq. 7 [Pa]
inline scalar effectiveModulus(const scalar E, const scalar nu)
{
    return E/(1 - nu*nu);
}


//- Magnitude of the Hertz force (2/3) Ebar sqrt(rBar) h^{3/2} [N];
//  zero without overlap
inline scalar hertzForceMag
(
    const scalar Ebar,
    const scalar rBar,
    const scalar h
)
{
    if (h <= 0)
    {
        return 0;
    }
    return (2.0/3.0)*Ebar*std::sqrt(rBar)*h*std::sqrt(h);
}


//- The same from a contact's geometry, with its roots [N]
inline scalar hertzForceMag(const contactGeometry& g, const scalar Ebar)
{
    return (2.0/3.0)*Ebar*g.sqrtRBar*g.h*g.sqrtH;
}


//- Hertz elastic force on i, eq. 7 [N]
inline vector hertzForce(const contactGeometry& g, const scalar Ebar)
{
    return hertzForceMag(g, Ebar)*g.n;
}


//- Elastic energy stored in a Hertz contact, (4/15) Ebar sqrt(rBar) h^{5/2}
//  [J]: the integral of eq. 7 over h, used to check energy conservation
inline scalar hertzEnergy
(
    const scalar Ebar,
    const scalar rBar,
    const scalar h
)
{
    if (h <= 0)
    {
        return 0;
    }
    return (4.0/15.0)*Ebar*std::sqrt(rBar)*h*h*std::sqrt(h);
}


//- Largest overlap of a head-on elastic impact at speed v [m]: (1/2) m* v^2
//  = hertzEnergy(h)
inline scalar hertzImpactOverlap
(
    const scalar mStar,
    const scalar rBar,
    const scalar Ebar,
    const scalar v
)
{
    return std::pow(15*mStar*v*v/(8*Ebar*std::sqrt(rBar)), 0.4);
}


//- Hertz contact time of a head-on elastic impact [s]
//  \param mStar  effective mass m_i m_j/(m_i + m_j) [kg]
//  \param rBar   effective radius [m]
//  \param Ebar   the Ebar of eq. 7; E* = Ebar/2 [Pa]
//  \param v      normal approach speed [m/s]
inline scalar hertzContactTime
(
    const scalar mStar,
    const scalar rBar,
    const scalar Ebar,
    const scalar v
)
{
    const scalar Estar = 0.5*Ebar;
    return
        2.868
       *std::pow(mStar*mStar/(rBar*Estar*Estar*(v + VSMALL)), 0.2);
}


//- Rayleigh time of a sphere [s]
//  \param r    radius [m]
//  \param rho  density [kg/m^3]
//  \param E    Young's modulus [Pa]
//  \param nu   Poisson's ratio [-]
inline scalar rayleighTime
(
    const scalar r,
    const scalar rho,
    const scalar E,
    const scalar nu
)
{
    const scalar G = E/(2*(1 + nu));
    return
        constant::mathematical::pi*r*std::sqrt(rho/G)
       /(0.1631*nu + 0.8766);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
