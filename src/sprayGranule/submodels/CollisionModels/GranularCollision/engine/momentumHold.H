/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::momentumHold

Description
    The particles' total momentum P = sum m_i v_i and the angular momentum
    of their motion about the origin L = sum x_i ^ m_i v_i, and the rigid
    velocity
    correction that sets them back to a held value. The correction acts on
    the particles in the liquid only (the set the fluid forces act on,
    `inLiquid`): with M, c and J = sum m_i (|r_i|^2 I - r_i r_i),
    r_i = x_i - c, of that set,
        a = dP/M,   alpha = J^-1 (dL - c ^ dP),
        v_i -= a + alpha ^ r_i     (i in the liquid),
    which removes dP and dL exactly. Why only those: the forces that do not
    sum to zero are the fluid's (a VoF surface a few cells across); spread
    over every particle, their resultant became a body force on the
    particles that had left the drop and accelerated them away from it
    (validation/couplingArtefacts). Contacts are internal and the hold does
    not change what they do to a particle outside the liquid. The spins
    I_i w_i are not in L: held with them, the granule's rigid rotation
    traded with the particles' spins through the contacts' friction (the
    200 um test granule's largest rigid rotation 5.0 rad/s against 2.3).
    Sums over all processors (the own particles of each). J of fewer than
    three particles, or of points on a line, is singular: then alpha = 0.
    Used by the engine's 'rigidMotion held' (demIntegrator.H).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef momentumHold_H
#define momentumHold_H

#include "UList.H"
#include "point.H"
#include "symmTensor.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

struct momentumHold
{
    //- Total momentum [kg m/s] and the angular momentum of the motion
    //  about the origin [kg m^2/s]
    vector P = Zero;
    vector L = Zero;

    //- Nothing held
    momentumHold()
    {}

    //- Of the first n particles (a collective call in parallel)
    momentumHold
    (
        const UList<vector>& x,
        const UList<vector>& v,
        const UList<scalar>& invM,
        const label n
    )
    {
        for (label i = 0; i < n; ++i)
        {
            const vector q(v[i]/invM[i]);
            P += q;
            L += (x[i] ^ q);
        }
        reduce(P, sumOp<vector>());
        reduce(L, sumOp<vector>());
    }

    //- Set P and L of the first n particles back to those of held by the
    //  rigid correction of the particles with inLiquid[i] (collective)
    static void restore
    (
        const momentumHold& held,
        const UList<vector>& x,
        UList<vector>& v,
        const UList<scalar>& invM,
        const UList<bool>& inLiquid,
        const label n
    )
    {
        const momentumHold now(x, v, invM, n);
        const vector dP(now.P - held.P);
        const vector dL(now.L - held.L);

        scalar M = 0;
        vector mx(Zero);
        for (label i = 0; i < n; ++i)
        {
            if (inLiquid[i])
            {
                M += 1/invM[i];
                mx += x[i]/invM[i];
            }
        }
        reduce(M, sumOp<scalar>());
        reduce(mx, sumOp<vector>());
        if (M <= 0)
        {
            return;
        }
        const point c(mx/M);

        symmTensor J(Zero);
        for (label i = 0; i < n; ++i)
        {
            if (inLiquid[i])
            {
                const vector r(x[i] - c);
                J += (magSqr(r)*symmTensor::I - sqr(r))/invM[i];
            }
        }
        reduce(J, sumOp<symmTensor>());

        const vector a(dP/M);
        vector alpha(Zero);
        if (mag(det(J)) > SMALL*pow3(tr(J)))
        {
            alpha = inv(J) & (dL - (c ^ dP));
        }
        for (label i = 0; i < n; ++i)
        {
            if (inLiquid[i])
            {
                v[i] -= a + (alpha ^ (x[i] - c));
            }
        }
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
