/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The half-kick of the particles coupled implicitly to the liquid body
    (liquidFrameDrag frame body): demIntegrator.H.

\*---------------------------------------------------------------------------*/

#include "demIntegrator.H"
#include "PstreamReduceOps.H"

void Foam::demIntegrator::bodyHalfKick
(
    const scalar h,
    const scalar capCoupled,
    const bool parallel
)
{
    // Implicit in the particles' velocities v' and the body's motion
    // q' = (U', Omega'): for particle i with drag coefficient Sp_i,
    //     v_i' = a_i + b_i u_i(q'),  u_i = U' + Omega' x r_i,  r_i = x_i - X,
    // a_i the velocity the other forces give, b_i = (h/2) Sp_i/m_i/(1 + ..);
    // the body takes minus every coupled impulse of the particles,
    //     M (U' - U) = -sum dJ_i,  I (Omega' - Omega) = -sum r_i x dJ_i,
    // dJ_i = (h/2)(Sp_i (u_i - v_i') + explicit coupled forces), a
    // symmetric positive definite 6x6 system, solved by its Schur
    // complement in the rotation
    demParticles& p = particles_;
    const label n = p.nOwn;
    const scalar hh = 0.5*h;
    const point& X = body_.centroid();
    kickA_.setSize(n);
    kickB_.setSize(n);

    scalar s = 0;
    vector cr(Zero);
    symmTensor S(Zero);
    vector Psum(Zero);
    vector Tsum(Zero);
    for (label i = 0; i < n; ++i)
    {
        const scalar si = hh*p.spInvM[i];
        const scalar Sp = p.spInvM[i]/p.invM[i];
        kickA_[i] = (p.v[i] + (hh*p.invM[i])*p.F[i])/(1 + si);
        kickB_[i] = si/(1 + si);
        const scalar ci = hh*Sp*(1 - kickB_[i]);
        const vector ri(p.x[i] - X);
        s += ci;
        cr += ci*ri;
        S += ci*(magSqr(ri)*symmTensor::I - sqr(ri));
        const vector Pi
        (
            hh*Sp*kickA_[i]
          - hh*(p.FcExp[i] + capCoupled*surface_.change(i))
        );
        Psum += Pi;
        Tsum += ri ^ Pi;
    }
    if (parallel)
    {
        reduce(s, sumOp<scalar>());
        reduce(cr, sumOp<vector>());
        reduce(S, sumOp<symmTensor>());
        reduce(Psum, sumOp<vector>());
        reduce(Tsum, sumOp<vector>());
    }

    const scalar Ms = body_.mass() + s;
    const vector b1(body_.mass()*body_.velocity() + Psum);
    const vector b2((body_.inertia() & body_.omega()) + Tsum);
    const symmTensor T3
    (
        body_.inertia() + S + (sqr(cr) - magSqr(cr)*symmTensor::I)/Ms
    );
    const vector Omega(inv(T3) & (b2 - (cr ^ b1)/Ms));
    const vector U((b1 + (cr ^ Omega))/Ms);
    body_.setMotion(U, Omega);

    for (label i = 0; i < n; ++i)
    {
        const vector ui(U + (Omega ^ (p.x[i] - X)));
        p.v[i] = kickA_[i] + kickB_[i]*ui;
        const vector dJ
        (
            hh
           *(
                p.FcExp[i] + (p.spInvM[i]/p.invM[i])*(ui - p.v[i])
              + capCoupled*surface_.change(i)
            )
        );
        p.J[i] += dJ;
        p.K[i] += p.x[i] ^ dJ;
    }
}

// ************************************************************************* //
