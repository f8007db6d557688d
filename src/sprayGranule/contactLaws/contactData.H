/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::contactLaws::contactGeometry
    Foam::contactLaws::contactForce
    Foam::contactLaws::contactParameters

Description
    The data passed into and out of the pure contact laws of section 2.2 of
        \verbatim
        Breinlinger, Hashibon, Kraft (2015).
        Simulation of the spray drying of single granules: the correlation
        between microscopic forces and granule morphology.
        J. Am. Ceram. Soc. 98(6), 1778-1786.
        \endverbatim
    in the spirit of LIGGGHTS' SurfacesIntersectData / ForceData: the
    geometry is computed once per contact by the caller (the pair model or a
    unit test) and every law reads it; the result is one struct.

    Conventions (paper-notes.md, errata of section 2.2):
    - n is the unit vector from particle j to particle i, so a positive
      normal force pushes i away from j;
    - h = r_i + r_j - |x_i - x_j| is the overlap, positive in contact;
    - vRel is the velocity of i's surface relative to j's surface at the
      contact point, rotation included.
    A wall is body j with an infinite radius and mass: rBar = r_i, the
    circle is the disc cut by the plane, and d is the centre's distance
    from the wall.

    No mesh, no cloud: only OpenFOAM's scalar and vector types, so the same
    code runs in the pair model and in the GoogleTest programs.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_contactData_H
#define contactLaws_contactData_H

#include "scalar.H"
#include "vector.H"
#include "intersectionArea.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

/*---------------------------------------------------------------------------*\
                       Struct contactGeometry Declaration
\*---------------------------------------------------------------------------*/

struct contactGeometry
{
    //- Unit normal from j to i [-]
    vector n;

    //- Overlap h = r_i + r_j - |x_i - x_j| [m]
    scalar h;

    //- Radius of particle i [m]
    scalar rI;

    //- Radius of particle j [m]
    scalar rJ;

    //- Centre distance |x_i - x_j| [m]
    scalar d;

    //- Effective radius r_i r_j/(r_i + r_j) [m]
    scalar rBar;

    //- sqrt(rBar) and sqrt(h) (0 without overlap): every law of the
    //  contact takes its roots from here, so a contact costs two [m^1/2]
    scalar sqrtRBar;
    scalar sqrtH;

    //- Area of the intersection circle (eq. 9) [m^2]
    scalar area;

    //- Relative velocity of i's surface against j's at the contact [m/s]
    vector vRel;
};


/*---------------------------------------------------------------------------*\
                      Struct contactParameters Declaration
\*---------------------------------------------------------------------------*/

struct contactParameters
{
    //- Effective modulus Ebar = E/(1 - nu^2) of eq. 7 [Pa]
    scalar Ebar;

    //- Normal damping coefficient gamma of eq. 8 [Pa s]
    scalar gamma;

    //- Tangential stiffness kappa of eq. 10 [N/m]
    scalar kappa;

    //- Friction coefficient mu of eq. 10 [-]
    scalar mu;

    //- Effective cohesion omega_eff of eqs. 9, 15-16 [N/m^2]
    scalar omega;

    //- The area of eq. 9: false, the present intersection's (the paper's
    //  literal law); true, the largest this contact has had since it
    //  formed (intersectionCohesion.H)
    bool cohesionAreaMaximum;
};


/*---------------------------------------------------------------------------*\
                        Struct contactForce Declaration
\*---------------------------------------------------------------------------*/

struct contactForce
{
    //- Elastic Hertz force on i, eq. 7 [N]
    vector Fe;

    //- Viscous damping force on i, eq. 8 [N]
    vector Fv;

    //- Cohesion force on i, eq. 9 [N]
    vector Fc;

    //- Tangential (friction) force on i, eq. 10 [N]
    vector Ft;

    //- True when the tangential spring was truncated (sliding)
    bool sliding;

    //- The total force on particle i (j gets minus this) [N]
    vector total() const
    {
        return Fe + Fv + Fc + Ft;
    }

    //- The normal part (elastic, damping, cohesion) [N]
    vector normal() const
    {
        return Fe + Fv + Fc;
    }
};


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Contact geometry of two spheres from the vector between their centres
//  x_i - x_j and its squared length, their radii, velocities and angular
//  velocities. The caller checks h > 0 before using the laws.
inline contactGeometry makeContactGeometry
(
    const vector& xIJ,
    const scalar dIJ2,
    const scalar rI,
    const scalar rJ,
    const vector& vI,
    const vector& vJ,
    const vector& omegaI,
    const vector& omegaJ
)
{
    contactGeometry g;

    g.d = std::sqrt(dIJ2);

    // VSMALL keeps coincident centres finite; such a pair has no defined
    // normal and the resulting force direction is arbitrary but bounded
    const scalar invD = 1/(g.d + VSMALL);
    g.n = invD*xIJ;
    g.rI = rI;
    g.rJ = rJ;
    g.h = rI + rJ - g.d;
    g.rBar = rI*rJ/(rI + rJ);

    // Contact point seen from i is x_i - r_i n, from j is x_j + r_j n, so
    // the surface velocities differ by (v_i - v_j) - (r_i w_i + r_j w_j) x n.
    // Written as one sum so that swapping i and j gives exactly -vRel: the
    // pair model relies on that for referred (other-processor) particles.
    g.vRel = (vI - vJ) - ((rI*omegaI + rJ*omegaJ) ^ g.n);
    g.area = intersectionArea(rI, rJ, g.d, invD);
    g.sqrtRBar = std::sqrt(g.rBar);
    g.sqrtH = (g.h > 0 ? std::sqrt(g.h) : 0);

    return g;
}


//- The same from the two centres
inline contactGeometry makeContactGeometry
(
    const vector& xI,
    const vector& xJ,
    const scalar rI,
    const scalar rJ,
    const vector& vI,
    const vector& vJ,
    const vector& omegaI,
    const vector& omegaJ
)
{
    const vector xIJ(xI - xJ);
    return makeContactGeometry
    (
        xIJ, magSqr(xIJ), rI, rJ, vI, vJ, omegaI, omegaJ
    );
}


//- Contact geometry of a sphere and a wall from the sphere's centre, the
//  nearest wall point, and the wall's velocity there
inline contactGeometry makeWallContactGeometry
(
    const vector& xI,
    const vector& site,
    const scalar rI,
    const vector& vI,
    const vector& omegaI,
    const vector& Uwall
)
{
    contactGeometry g;

    const vector xIW(xI - site);
    g.d = mag(xIW);
    g.n = xIW/(g.d + VSMALL);
    g.rI = rI;
    g.rJ = VGREAT;
    g.h = rI - g.d;
    g.rBar = rI;
    g.vRel = (vI - Uwall) - ((rI*omegaI) ^ g.n);
    g.area = wallIntersectionArea(rI, g.d);
    g.sqrtRBar = std::sqrt(g.rBar);
    g.sqrtH = (g.h > 0 ? std::sqrt(g.h) : 0);

    return g;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
