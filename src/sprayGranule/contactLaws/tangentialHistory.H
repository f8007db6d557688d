/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Tangential friction with history, eq. 10 of Breinlinger et al. (2015):
        \f[
            F_f = -\min\left[\kappa \sqrt{h/\bar{r}} |\xi|,
                             \mu |F_e + F_v|\right] \frac{\xi}{|\xi|}
        \f]
    where xi is the tangential displacement of the contact points since the
    contact began. As printed, the Coulomb limit uses the elastic and
    damping forces only: cohesion does not raise it (paper-notes.md).

    The history is kept the LIGGGHTS way (tangential_model_history):
    - each step the stored xi is rotated back into the current tangent plane
      with its length kept, because the pair may have rolled as a whole and
      a spring that is not tangent would push along the normal;
    - then the tangential slip vRel_t dt is added;
    - when the spring force exceeds the Coulomb limit the pair slides and xi
      is shortened so that the spring stores exactly the Coulomb force, not
      more (no energy is created when the pair sticks again).
    Every operation is odd in (n, vRel, xi), so the history of the pair seen
    from j is exactly minus that seen from i.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_tangentialHistory_H
#define contactLaws_tangentialHistory_H

#include "contactData.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- Tangential stiffness kappa sqrt(h/rBar) of eq. 10 [N/m]
inline scalar tangentialStiffness(const contactGeometry& g, const scalar kappa)
{
    return kappa*g.sqrtH/g.sqrtRBar;
}


//- Rotate a stored displacement into the tangent plane of n, keeping its
//  length
inline vector projectToTangentPlane(const vector& xi, const vector& n)
{
    const vector xiT(xi - (xi & n)*n);
    const scalar xiT2 = magSqr(xiT);

    if (!(xiT2 > 0))
    {
        // Entirely normal (or zero): nothing tangential is left to keep
        return Zero;
    }
    return xiT*std::sqrt(magSqr(xi)/xiT2);
}


//- Friction force on i, eq. 10 [N]; updates the history xi in place
//  \param kappa    tangential stiffness coefficient [N/m]
//  \param mu       friction coefficient [-]
//  \param FnMag    |F_e + F_v|, the base of the Coulomb limit [N]
//  \param dt       time step over which vRel acted [s]
//  \param xi       tangential displacement since the contact began [m]
//  \param sliding  set true when the Coulomb limit truncated the spring
inline vector tangentialForce
(
    const contactGeometry& g,
    const scalar kappa,
    const scalar mu,
    const scalar FnMag,
    const scalar dt,
    vector& xi,
    bool& sliding
)
{
    sliding = false;

    const vector vT(g.vRel - (g.vRel & g.n)*g.n);
    xi = projectToTangentPlane(xi, g.n) + vT*dt;

    const scalar kT = tangentialStiffness(g, kappa);
    const scalar spring2 = kT*kT*magSqr(xi);
    const scalar coulomb = mu*FnMag;

    if (spring2 > coulomb*coulomb)
    {
        // Sliding: keep the spring at the Coulomb limit (the root only then)
        sliding = true;
        xi *= coulomb/std::sqrt(spring2);
    }

    return -kT*xi;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
