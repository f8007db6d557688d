/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::momentumHold

Description
    The particles' total momentum P = sum m_i v_i and the angular momentum
    of their motion about the origin L = sum x_i ^ m_i v_i, held at their
    values of the start of a fluid step, and the rigid velocity correction
    that sets them back. The correction acts on the particles in the liquid
    only (the set the fluid forces act on, `inLiquid`, fixed for the fluid
    step): with M (of the start), c and J = sum m_i (|r_i|^2 I - r_i r_i),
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
#include "tensor.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class momentumHold
{
    // Private Data

        //- Held total momentum [kg m/s] and angular momentum of the
        //  motion about the origin [kg m^2/s]
        vector P_ = Zero;
        vector L_ = Zero;

        //- Mass of the particles in the liquid [kg]
        scalar mLiquid_ = 0;


    // Private Member Functions

        //- This processor's P and L of its first n particles
        static void localTotals
        (
            const UList<vector>& x,
            const UList<vector>& v,
            const UList<scalar>& invM,
            const label n,
            vector& P,
            vector& L
        )
        {
            P = Zero;
            L = Zero;
            for (label i = 0; i < n; ++i)
            {
                const vector q(v[i]/invM[i]);
                P += q;
                L += (x[i] ^ q);
            }
        }


public:

    // Constructors

        //- Nothing held
        momentumHold()
        {}

        //- Hold P and L of the first n particles, corrected on those with
        //  inLiquid[i] (a collective call in parallel)
        momentumHold
        (
            const UList<vector>& x,
            const UList<vector>& v,
            const UList<scalar>& invM,
            const UList<bool>& inLiquid,
            const label n
        )
        {
            localTotals(x, v, invM, n, P_, L_);
            reduce(P_, sumOp<vector>());
            reduce(L_, sumOp<vector>());
            for (label i = 0; i < n; ++i)
            {
                if (inLiquid[i])
                {
                    mLiquid_ += 1/invM[i];
                }
            }
            reduce(mLiquid_, sumOp<scalar>());
        }


    // Member Functions

        //- Set P and L of the first n particles back to the held ones by
        //  the rigid correction of the particles with inLiquid[i], the same
        //  set as at construction (collective). v2Max, the largest |v|^2
        //  of the first n particles, is set again where it corrects them
        void restore
        (
            const UList<vector>& x,
            UList<vector>& v,
            const UList<scalar>& invM,
            const UList<bool>& inLiquid,
            const label n,
            scalar& v2Max
        ) const
        {
            if (mLiquid_ <= 0)
            {
                return;
            }
            // P, L and the liquid set's first moment in one pass and one
            // reduction (each component sums the same terms in the same
            // order as a pass of its own), J about the centre in a second
            vector P(Zero);
            vector L(Zero);
            vector mx(Zero);
            for (label i = 0; i < n; ++i)
            {
                const vector q(v[i]/invM[i]);
                P += q;
                L += (x[i] ^ q);
                if (inLiquid[i])
                {
                    mx += x[i]/invM[i];
                }
            }
            tensor sums(P, L, mx);
            reduce(sums, sumOp<tensor>());
            const vector dP(sums.x() - P_);
            const vector dL(sums.y() - L_);
            const point c(sums.z()/mLiquid_);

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

            const vector a(dP/mLiquid_);
            vector alpha(Zero);
            if (mag(det(J)) > SMALL*pow3(tr(J)))
            {
                alpha = inv(J) & (dL - (c ^ dP));
            }
            v2Max = 0;
            for (label i = 0; i < n; ++i)
            {
                if (inLiquid[i])
                {
                    v[i] -= a + (alpha ^ (x[i] - c));
                }
                v2Max = max(v2Max, magSqr(v[i]));
            }
        }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
