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


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
