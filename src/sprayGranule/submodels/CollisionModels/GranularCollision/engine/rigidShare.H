/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::rigidShare

Description
    The rigid-body share of a per-particle quantity q_i (a momentum m_i v_i
    or a force) of point masses m_i at x_i: with M = sum m_i, c their centre
    of mass, r_i = x_i - c, J = sum m_i (|r_i|^2 I - r_i r_i),
        a = sum q_i / M,   alpha = J^-1 sum r_i x q_i,
    q_i - m_i (a + alpha x r_i) sums to nothing and has no moment about c.
    For q = m v, a is the centre-of-mass velocity and alpha the rigid
    angular velocity (the least-squares rotation, as clouds/granuleMotion
    reports it). Sums over all processors (the own particles of each). J
    of points on a line is singular: then alpha = 0.
    Used by the engine's 'rigidMotion held' (demIntegrator.H).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef rigidShare_H
#define rigidShare_H

#include "UList.H"
#include "point.H"
#include "symmTensor.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

struct rigidShare
{
    //- Centre of mass [m], the share's translation a and rotation alpha
    point c = Zero;
    vector a = Zero;
    vector alpha = Zero;

    //- No share (a, alpha zero)
    rigidShare()
    {}

    //- Of the first n entries of q (a collective call in parallel)
    rigidShare
    (
        const UList<vector>& x,
        const UList<scalar>& invM,
        const UList<vector>& q,
        const label n
    )
    {
        scalar M = 0;
        vector mx(Zero);
        vector Q(Zero);
        for (label i = 0; i < n; ++i)
        {
            const scalar m = 1/invM[i];
            M += m;
            mx += m*x[i];
            Q += q[i];
        }
        reduce(M, sumOp<scalar>());
        reduce(mx, sumOp<vector>());
        reduce(Q, sumOp<vector>());
        if (M <= 0)
        {
            return;
        }
        c = mx/M;
        a = Q/M;

        vector L(Zero);
        symmTensor J(Zero);
        for (label i = 0; i < n; ++i)
        {
            const vector r(x[i] - c);
            L += r ^ q[i];
            J += (magSqr(r)*symmTensor::I - sqr(r))/invM[i];
        }
        reduce(L, sumOp<vector>());
        reduce(J, sumOp<symmTensor>());
        if (mag(det(J)) > SMALL*pow3(tr(J)))
        {
            alpha = inv(J) & L;
        }
    }

    //- The share's value per unit mass at x
    vector at(const point& x) const
    {
        return a + (alpha ^ (x - c));
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
