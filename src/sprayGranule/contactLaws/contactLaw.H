/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The contact law of section 2.2 of Breinlinger et al. (2015), composed
    from the single laws in a fixed order, like LIGGGHTS'
    ContactModel::surfacesIntersect:
    -# normal: Hertz elasticity (eq. 7) and viscous damping (eq. 8);
    -# cohesion (eq. 9) with the effective omega of eqs. 15-16, which the
       caller evaluates from the two particles' alpha (effectiveCohesion.H);
    -# tangential friction (eq. 10), which needs the normal force for its
       Coulomb limit and the overlap for its stiffness.
    The result is the force on particle i; Newton's third law and the
    torques are applied once by the caller (the pair model).

    Usage:
    \verbatim
        contactLaws::contactGeometry g = contactLaws::makeContactGeometry
        (
            xI, xJ, rI, rJ, vI, vJ, omegaI, omegaJ
        );
        if (g.h > 0)
        {
            contactLaws::contactForce f =
                contactLaws::contactLaw(g, params, dt, xi, hMax);
        }
    \endverbatim

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_contactLaw_H
#define contactLaws_contactLaw_H

#include "contactData.H"
#include "hertzNormal.H"
#include "viscousDamping.H"
#include "intersectionCohesion.H"
#include "tangentialHistory.H"
#include "effectiveCohesion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- All forces of one contact on particle i; xi is the pair's tangential
//  history and hMax its largest overlap (both updated; hMax is used by
//  p.cohesionAreaMaximum only). Zero forces and cleared histories without
//  overlap.
inline contactForce contactLaw
(
    const contactGeometry& g,
    const contactParameters& p,
    const scalar dt,
    vector& xi,
    scalar& hMax
)
{
    contactForce f;
    f.Fe = Zero;
    f.Fv = Zero;
    f.Fc = Zero;
    f.Ft = Zero;
    f.sliding = false;

    if (g.h <= 0)
    {
        xi = Zero;
        hMax = 0;
        return f;
    }

    // 1. Normal
    const scalar FeMag = hertzForceMag(g, p.Ebar);
    const scalar FvMag = dampingForceMag(g, p.gamma);
    f.Fe = FeMag*g.n;
    f.Fv = FvMag*g.n;

    // 2. Cohesion, on the present area or on the largest one
    if (p.cohesionAreaMaximum)
    {
        cohesionAreaHistory(g, hMax);
        f.Fc = cohesionForce(g, p.omega, cohesionArea(g, hMax));
    }
    else
    {
        f.Fc = cohesionForce(g, p.omega);
    }

    // 3. Tangential, limited by mu |F_e + F_v| (eq. 10 as printed)
    f.Ft = tangentialForce
    (
        g,
        p.kappa,
        p.mu,
        mag(FeMag + FvMag),
        dt,
        xi,
        f.sliding
    );

    return f;
}


//- The law for a caller that keeps no overlap history (walls, the stock
//  pair path): a history that starts afresh at every call is the present
//  area, whatever p.cohesionAreaMaximum says
inline contactForce contactLaw
(
    const contactGeometry& g,
    const contactParameters& p,
    const scalar dt,
    vector& xi
)
{
    scalar hMax = 0;
    return contactLaw(g, p, dt, xi, hMax);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
