/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Effective wet/dry cohesion, eqs. 15-16 of Breinlinger et al. (2015), as
    corrected in paper-notes.md.

    As printed, eq. 16 gives c = 0 (so omega_i, the wet value) for
    alpha <= 0, i.e. in the gas, and leaves 0.5 < alpha < 1 undefined. The
    paper's text says omega_i acts inside the liquid and omega_o outside,
    blended linearly near the surface. We implement that reading, with the
    blend on the gas side of the interface (alpha = 0.5 is the surface):
        \f[
            \omega_{eff} =
            \begin{cases}
                \omega_i                                   & \alpha_{ij} \ge 0.5 \\
                \omega_o + 2\alpha_{ij}(\omega_i - \omega_o) & 0 < \alpha_{ij} < 0.5 \\
                \omega_o                                   & \alpha_{ij} \le 0
            \end{cases}
        \f]
    with alpha_ij = (alpha_i + alpha_j)/2 and alpha = 1 in the liquid. The
    function is continuous in alpha_ij (no jump at 0 or 0.5).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef contactLaws_effectiveCohesion_H
#define contactLaws_effectiveCohesion_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

//- Weight of the wet cohesion for a contact mean alpha, in [0, 1]
inline scalar wetFraction(const scalar alphaIJ)
{
    return Foam::min(Foam::max(2*alphaIJ, scalar(0)), scalar(1));
}


//- Effective cohesion of a contact, eqs. 15-16 as corrected [N/m^2]
//  \param alphaI, alphaJ  the particles' liquid fractions [-]
//  \param omegaWet        omega_i, inside the liquid [N/m^2]
//  \param omegaDry        omega_o, outside the liquid [N/m^2]
inline scalar effectiveCohesion
(
    const scalar alphaI,
    const scalar alphaJ,
    const scalar omegaWet,
    const scalar omegaDry
)
{
    const scalar c = wetFraction(0.5*(alphaI + alphaJ));
    return omegaDry + c*(omegaWet - omegaDry);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
