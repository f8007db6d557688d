/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Capillary force of a flat liquid surface on a sphere it cuts, eq. 14 of
        \verbatim
        Breinlinger, Hashibon, Kraft (2015).
        Simulation of the spray drying of single granules: the correlation
        between microscopic forces and granule morphology.
        J. Am. Ceram. Soc. 98(6), 1778-1786.
        \endverbatim
    the integral of the surface tension over the contact line (Scheludko;
    Nutt 1960):
        \f[
            \vec{F} = 2 \pi r \sigma \sin(\omega) \sin(\omega + \Theta)
            \hat{n}
        \f]

    Sign convention (the corrected reading of eq. 14, paper-notes.md; the
    printed h_c = (alpha_b - alpha_p)/|grad alpha_p| with
    omega = arccos(-h_c/r) puts a hydrophilic sphere at rest on the gas
    side, which is unphysical):
    - d is the signed depth of the particle centre below the liquid surface,
      positive inside the liquid (alpha = 1 is liquid):
      d = (alpha_p - 0.5)/|grad alpha_p|;
    - omega is the angle of the contact line measured from the particle's
      pole on the liquid side: cos(omega) = -d/r, so omega = 0 when the
      sphere touches the liquid from the gas (d = -r) and omega = pi when it
      is just fully immersed (d = +r);
    - n = grad(alpha)/|grad(alpha)| points into the liquid, and the scalar
      F returned here is the component along n: F > 0 pulls the particle
      into the liquid;
    - F = 0 when the surface does not cut the particle (|d| >= r), F = 0 at
      omega = pi - Theta, i.e. at the equilibrium depth d = r cos(Theta)
      (inside the liquid for a hydrophilic particle, Theta < 90 deg);
    - the largest pull is pi r sigma (1 + cos Theta) at omega = (pi-Theta)/2,
      d = -r sin(Theta/2); the largest push out is
      -pi r sigma (1 - cos Theta) at d = +r cos(Theta/2).

    Linearised about the equilibrium, dF/dd = -2 pi sigma for every Theta and
    r: a restoring spring of stiffness 2 pi sigma, from which the helpers
    below derive the oscillation period and the overdamped relaxation time
    that time steps and settling tests need.

    No mesh, no cloud: angles in radians, SI units. The ParticleForce
    Foam::CapillaryForce supplies alpha and grad(alpha) at the particle.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_capillaryLaw_H
#define contactLaws_capillaryLaw_H

#include "scalar.H"
#include "vector.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- Signed depth of the particle centre below the liquid surface [m],
//  d = (alpha_p - alphaB)/|grad alpha_p|, positive in the liquid.
//  Far from any interface |grad alpha| vanishes: the depth is then
//  +/- GREAT (with the sign of alpha_p - alphaB), i.e. "not cut".
inline scalar capillaryDepth
(
    const scalar alphaP,
    const scalar magGradAlphaP,
    const scalar alphaB = 0.5
)
{
    const scalar dAlpha = alphaP - alphaB;
    // Written without a division so that |grad alpha| = 0 is safe
    if (mag(dAlpha) >= GREAT*magGradAlphaP)
    {
        return (dAlpha >= 0 ? GREAT : -GREAT);
    }
    return dAlpha/magGradAlphaP;
}


//- Depth from the tet-interpolated signed distance to the surface [m]
//  (depth distance). Where the tet is flat (no gradient) it lies among the
//  far cells, all +GREAT (liquid) or all -GREAT (gas): "not cut", with the
//  phase's sign, which the drag and the wetness read as in or out
inline scalar distanceDepth(const scalar value, const scalar magGradient)
{
    if (magGradient > VSMALL)
    {
        return value;
    }
    return (value >= 0 ? GREAT : -GREAT);
}


//- True for a depth capillaryDepth (or a signed-distance depth) could
//  place: not one of the +-GREAT that mean no surface near
inline bool capillaryDepthKnown(const scalar d)
{
    return mag(d) < 0.5*GREAT;
}


//- True while the liquid surface cuts the sphere, |d| < r
inline bool capillaryCuts(const scalar r, const scalar d)
{
    return mag(d) < r;
}


//- Contact-line angle omega in [0, pi] from the pole on the liquid side,
//  cos(omega) = -d/r (clipped to the sphere)
inline scalar capillaryOmega(const scalar r, const scalar d)
{
    return std::acos(max(min(-d/r, scalar(1)), scalar(-1)));
}


//- Component of the capillary force along the normal into the liquid [N]:
//  2 pi r sigma sin(omega) sin(omega + Theta), zero when not cut
//  \param r      particle radius [m]
//  \param sigma  surface tension [N/m]
//  \param theta  contact angle Theta, in (0, pi) [rad]
//  \param d      depth of the centre below the surface [m]
inline scalar capillaryForceMag
(
    const scalar r,
    const scalar sigma,
    const scalar theta,
    const scalar d
)
{
    if (!capillaryCuts(r, d))
    {
        return 0;
    }
    const scalar omega = capillaryOmega(r, d);
    return
        constant::mathematical::twoPi*r*sigma
       *std::sin(omega)*std::sin(omega + theta);
}


//- Capillary force vector [N], eq. 14
//  \param nHat  unit normal into the liquid, grad(alpha)/|grad(alpha)|
inline vector capillaryForce
(
    const scalar r,
    const scalar sigma,
    const scalar theta,
    const scalar d,
    const vector& nHat
)
{
    return capillaryForceMag(r, sigma, theta, d)*nHat;
}


//- Volume fraction of the sphere inside the liquid: the cap of height
//  r + d, (r + d)^2 (2r - d)/(4 r^3); 0 in the gas (d <= -r), 1 immersed
//  (d >= r)
inline scalar immersedFraction(const scalar r, const scalar d)
{
    if (d <= -r)
    {
        return 0;
    }
    if (d >= r)
    {
        return 1;
    }
    const scalar h = r + d;
    return h*h*(3*r - h)/(4*r*r*r);
}


//- Depth of the centre at rest, r cos(Theta) [m]
inline scalar capillaryEquilibriumDepth(const scalar r, const scalar theta)
{
    return r*std::cos(theta);
}


//- Largest pull into the liquid, pi r sigma (1 + cos Theta) [N]
inline scalar capillaryMaxForce
(
    const scalar r,
    const scalar sigma,
    const scalar theta
)
{
    return constant::mathematical::pi*r*sigma*(1 + std::cos(theta));
}


//- Depth at which the pull is largest, -r sin(Theta/2) [m]
//  (omega = (pi - Theta)/2: always on the gas side of the centre)
inline scalar capillaryMaxForceDepth(const scalar r, const scalar theta)
{
    return -r*std::sin(0.5*theta);
}


//- Restoring stiffness -dF/dd at the equilibrium depth, 2 pi sigma [N/m]:
//  dF/domega = 2 pi r sigma sin(2 omega + Theta) = -2 pi r sigma sin(Theta)
//  and domega/dd = 1/(r sin(omega)) = 1/(r sin(Theta)) there
inline scalar capillaryStiffness(const scalar sigma)
{
    return constant::mathematical::twoPi*sigma;
}


//- Period of the undamped oscillation about the equilibrium,
//  2 pi sqrt(m/(2 pi sigma)) [s]: an explicit integrator needs several
//  steps per period
inline scalar capillaryPeriod(const scalar mass, const scalar sigma)
{
    return
        constant::mathematical::twoPi
       *std::sqrt(mass/capillaryStiffness(sigma));
}


//- Relaxation time c/(2 pi sigma) of the overdamped approach to the
//  equilibrium under a linear drag F = -c v (Stokes: c = 6 pi mu r) [s]
inline scalar capillaryRelaxationTime
(
    const scalar dragCoeff,
    const scalar sigma
)
{
    return dragCoeff/capillaryStiffness(sigma);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
