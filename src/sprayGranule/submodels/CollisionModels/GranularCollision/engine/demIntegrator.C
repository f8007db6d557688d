/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "demIntegrator.H"
#include "checkedRead.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demIntegrator::demIntegrator
(
    const contactLawCoeffs& coeffs,
    const subCycleChoice& steps,
    const polyMesh& mesh,
    const dictionary& dict
)
:
    coeffs_(coeffs),
    steps_(steps),
    skin_
    (
        sprayGranule::readScalarInRangeOrDefault
        (
            dict, "skin", -1, 0, false, GREAT, true,
            "skin > 0 (Verlet skin [m])"
        )
    ),
    minSubSteps_
    (
        sprayGranule::readLabelInRangeOrDefault
        (
            dict, "minSubSteps", 1, 1, labelMax,
            "whole number minSubSteps >= 1"
        )
    ),
    maxSubSteps_
    (
        sprayGranule::readLabelInRangeOrDefault
        (
            dict, "maxSubSteps", 1000000, 1, labelMax,
            "whole number maxSubSteps >= 1"
        )
    ),
    rayleighFraction_
    (
        sprayGranule::readScalarInRangeOrDefault
        (
            dict, "rayleighFraction", GREAT, 0, false, 1, true,
            "0 < rayleighFraction <= 1 (largest step / Rayleigh time; "
            "optional: no such cap)"
        )
    ),
    holdRigidMotion_
    (
        sprayGranule::readChoiceOrDefault
        (
            dict, "rigidMotion", wordList({"free", "held"}), "free"
        ) == "held"
    ),
    vnMax_(0),
    vParticleMax_(0),
    bodyActive_(false),
    walls_(mesh, dict)
{
    if (holdRigidMotion_ && walls_.size())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rigidMotion' = held in dictionary " << dict.name()
            << " needs 'walls none': the walls' forces on the particles"
            << " would be given back" << exit(FatalIOError);
    }
    if (maxSubSteps_ < minSubSteps_)
    {
        FatalIOErrorInFunction(dict)
            << "maxSubSteps = " << maxSubSteps_ << " < minSubSteps = "
            << minSubSteps_ << " in dictionary " << dict.name()
            << exit(FatalIOError);
    }
}


Foam::demIntegrator::demIntegrator
(
    const demIntegrator& d,
    const contactLawCoeffs& coeffs,
    const subCycleChoice& steps
)
:
    coeffs_(coeffs),
    steps_(steps),
    skin_(d.skin_),
    minSubSteps_(d.minSubSteps_),
    maxSubSteps_(d.maxSubSteps_),
    rayleighFraction_(d.rayleighFraction_),
    holdRigidMotion_(d.holdRigidMotion_),
    vnMax_(d.vnMax_),
    vParticleMax_(0),
    bodyActive_(false),
    walls_(d.walls_)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline bool Foam::demIntegrator::pairContact
(
    const label I,
    const label J,
    contactLaws::contactParameters& par,
    const scalar dt,
    pairHistory& hist,
    const bool adaptive,
    scalar& vn2Max,
    contactLaws::contactGeometry& g,
    contactLaws::contactForce& cf
) const
{
    const demParticles& p = particles_;
    const scalar rSum = p.r[I] + p.r[J];

    // Cheap reject before the full geometry
    const vector dx(p.x[I] - p.x[J]);
    const scalar d2 = magSqr(dx);
    if (d2 >= rSum*rSum)
    {
        // The law clears the history of a pair apart
        hist = pairHistory();

        if (adaptive)
        {
            // Approach speed of a near pair, squared, no root
            const scalar dv = (p.v[I] - p.v[J]) & dx;
            if (dv < 0)
            {
                vn2Max = max(vn2Max, dv*dv/d2);
            }
        }
        return false;
    }

    g = contactLaws::makeContactGeometry
    (
        dx, d2, p.r[I], p.r[J], p.v[I], p.v[J], p.w[I], p.w[J]
    );

    // The cohesion depends on the pair's alpha (eqs. 15-16, the same pure
    // function as contactLawCoeffs::parameters)
    par.omega = contactLaws::effectiveCohesion
    (
        p.alpha[I], p.alpha[J], coeffs_.omegaWet(), coeffs_.omegaDry()
    );

    cf = contactLaws::contactLaw(g, par, dt, hist.xi, hist.hMax);

    return true;
}


Foam::label Foam::demIntegrator::evaluateForces
(
    const scalar dt,
    const bool note,
    const bool adaptive
)
{
    demParticles& p = particles_;
    const DynamicList<label>& first = list_.first();
    const DynamicList<label>& nbr = list_.nbr();
    DynamicList<pairHistory>& hist = list_.history();
    const DynamicList<label>& haloFirst = list_.haloFirst();
    const DynamicList<label>& haloNbr = list_.haloNbr();
    DynamicList<pairHistory>& haloHist = list_.haloHistory();

    const label n = p.nOwn;
    label nContacts = 0;
    scalar vn2Max = 0;
    scalar e2Max = 0;

    // The law's coefficients without the cohesion, which depends on the
    // pair's alpha (set in pairContact)
    contactLaws::contactParameters par = coeffs_.parameters(0, 0);
    contactLaws::contactGeometry g;
    contactLaws::contactForce cf;

    for (label i = 0; i < n; ++i)
    {
        vector FI(Zero);
        vector TI(Zero);

        for (label k = first[i]; k < first[i+1]; ++k)
        {
            const label j = nbr[k];

            if (!pairContact(i, j, par, dt, hist[k], adaptive, vn2Max, g, cf))
            {
                continue;
            }

            if (g.h > 0)
            {
                ++nContacts;
                vn2Max = max(vn2Max, sqr(g.vRel & g.n));

                if (adaptive)
                {
                    // The speed of an impact that stores this contact's
                    // elastic energy (2/5) F_e h: a preloaded contact at
                    // rest oscillates like one
                    e2Max = max
                    (
                        e2Max,
                        (cf.Fe & g.n)*g.h*(p.invM[i] + p.invM[j])
                    );
                }
                if (note)
                {
                    steps_.noteContact(g, 1/(p.invM[i] + p.invM[j]));
                }
            }

            const vector Fij(cf.total());
            FI += Fij;
            p.F[j] -= Fij;

            // Both contact arms point from the centre to the contact plane
            TI += (-g.rI*g.n) ^ cf.Ft;
            p.T[j] += (-g.rJ*g.n) ^ cf.Ft;
        }

        // The halo partners: the force on the own particle only. Both
        // processors evaluate the pair in the same order from the same
        // numbers, so the reaction on the other side is exactly opposite
        // and both histories stay equal
        for (label k = haloFirst[i]; k < haloFirst[i+1]; ++k)
        {
            const label j = haloNbr[k];
            const bool swap = p.id[j] < p.id[i];

            if
            (
                !pairContact
                (
                    swap ? j : i, swap ? i : j, par, dt, haloHist[k],
                    adaptive, vn2Max, g, cf
                )
            )
            {
                continue;
            }

            if (g.h > 0)
            {
                // Counted on the side that holds I: once over all
                if (!swap)
                {
                    ++nContacts;
                }
                vn2Max = max(vn2Max, sqr(g.vRel & g.n));
                if (adaptive)
                {
                    e2Max = max
                    (
                        e2Max,
                        (cf.Fe & g.n)*g.h*(p.invM[i] + p.invM[j])
                    );
                }

                if (note)
                {
                    steps_.noteContact(g, 1/(p.invM[i] + p.invM[j]));
                }
            }

            if (swap)
            {
                FI -= cf.total();
                TI += (-g.rJ*g.n) ^ cf.Ft;
            }
            else
            {
                FI += cf.total();
                TI += (-g.rI*g.n) ^ cf.Ft;
            }
        }

        p.F[i] += FI;
        p.T[i] += TI;
    }

    walls_.addForces(p, dt, note, vn2Max);

    vnMax_ = sqrt(max(vn2Max, 0.8*e2Max));

    return nContacts;
}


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


Foam::scalar Foam::demIntegrator::approachSpeed() const
{
    const demParticles& p = particles_;
    const DynamicList<label>& first = list_.first();
    const DynamicList<label>& nbr = list_.nbr();
    const DynamicList<label>& haloFirst = list_.haloFirst();
    const DynamicList<label>& haloNbr = list_.haloNbr();

    scalar vn2Max = 0;
    for (label i = 0; i < p.nOwn; ++i)
    {
        for (label k = first[i]; k < first[i+1]; ++k)
        {
            const vector dx(p.x[i] - p.x[nbr[k]]);
            const scalar dv = (p.v[i] - p.v[nbr[k]]) & dx;
            if (dv < 0)
            {
                vn2Max = max(vn2Max, dv*dv/(magSqr(dx) + VSMALL));
            }
        }
        for (label k = haloFirst[i]; k < haloFirst[i+1]; ++k)
        {
            const vector dx(p.x[i] - p.x[haloNbr[k]]);
            const scalar dv = (p.v[i] - p.v[haloNbr[k]]) & dx;
            if (dv < 0)
            {
                vn2Max = max(vn2Max, dv*dv/(magSqr(dx) + VSMALL));
            }
        }
    }
    return sqrt(vn2Max);
}


Foam::scalar Foam::demIntegrator::adaptiveStep
(
    const scalar deltaT,
    const adaptiveBounds& b
) const
{
    // A pair at rest in the cohesive well still oscillates at the speed it
    // gains falling into it
    const scalar v = max(vnMax_, coeffs_.cohesiveSpeed(b.mStar, b.rBar));

    scalar h = rayleighFraction_*b.tRayleigh;
    if (v > VSMALL)
    {
        h = min
        (
            h,
            contactLaws::hertzContactTime(b.mStar, b.rBar, coeffs_.Ebar(), v)
           /coeffs_.collisionResolutionSteps()
        );
    }

    // Guard: no particle moves more than a tenth of the smallest radius in
    // a step, so that a fast one outside every contact (none to size the
    // step) still meets its first partner within a resolved step
    if (vParticleMax_ > VSMALL)
    {
        h = min(h, 0.1*b.rMin/vParticleMax_);
    }

    return min(max(h, deltaT/maxSubSteps_), deltaT/minSubSteps_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::size_t Foam::demIntegrator::memoryBytes() const
{
    return
        particles_.memoryBytes() + list_.memoryBytes()
      + halo_.memoryBytes() + walls_.memoryBytes() + surface_.memoryBytes()
      + demMemory::bytes(kickF_) + demMemory::bytes(kickV_)
      + demMemory::bytes(kickT_) + demMemory::bytes(kickA_)
      + demMemory::bytes(kickB_) + demMemory::bytes(momenta_);
}


void Foam::demIntegrator::build(const bool parallel, const scalar rMaxAll)
{
    if (parallel)
    {
        halo_.select(particles_, list_, skin_, rMaxAll);
    }
    list_.build(particles_, skin_, coeffs_.cohesionAreaMaximum());
    walls_.selectCandidates(particles_, skin_);
}


void Foam::demIntegrator::noteInitialOverlaps() const
{
    // The pairs with own partners, then those with halos
    const demParticles& p = particles_;
    auto note = [&](const label i, const label j)
    {
        const contactLaws::contactGeometry g =
            contactLaws::makeContactGeometry
            (
                p.x[i], p.x[j], p.r[i], p.r[j], Zero, Zero, Zero, Zero
            );
        if (g.h > 0)
        {
            steps_.noteContact(g, 1/(p.invM[i] + p.invM[j]));
        }
    };

    const DynamicList<label>& first = list_.first();
    const DynamicList<label>& haloFirst = list_.haloFirst();
    for (label i = 0; i + 1 < first.size(); ++i)
    {
        for (label k = first[i]; k < first[i+1]; ++k)
        {
            note(i, list_.nbr()[k]);
        }
        for (label k = haloFirst[i]; k < haloFirst[i+1]; ++k)
        {
            note(i, list_.haloNbr()[k]);
        }
    }
}


Foam::demIntegrator::stepReport Foam::demIntegrator::integrate
(
    const scalar deltaT,
    const label nFixed,
    const adaptiveBounds& b,
    const bool coupled,
    const bool parallel,
    const scalar rMaxAll
)
{
    demParticles& p = particles_;
    const label n = p.nOwn;
    const bool adaptive = (nFixed == 0);
    const scalar halfSkinSqr = sqr(0.5*skin_);
    const label nBuilds0 = list_.nBuilds();
    const scalar capCoupled = surface_.coupled();

    if (adaptive)
    {
        // The approach speeds of the new list, for the first step
        vnMax_ = approachSpeed();
        scalar v2 = 0;
        for (label i = 0; i < n; ++i)
        {
            v2 = max(v2, magSqr(p.v[i]));
        }
        vParticleMax_ = sqrt(v2);
    }

    // The rigid motion to hold (rigidMotion held)
    const auto rigidMotion = [&]()
    {
        momenta_.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            momenta_[i] = p.v[i]/p.invM[i];
        }
        return rigidShare(p.x, p.invM, momenta_, n);
    };
    const rigidShare rigid0(holdRigidMotion_ ? rigidMotion() : rigidShare());

    label nContacts = 0;
    label nSub = 0;
    scalar tSub = 0;
    scalar hKick = -1;
    scalar hMin = GREAT;
    scalar hMax = 0;
    for (bool last = false; !last; ++nSub)
    {
        scalar h = 0;
        if (adaptive)
        {
            // The same step on every processor
            if (parallel)
            {
                reduce(vnMax_, maxOp<scalar>());
                reduce(vParticleMax_, maxOp<scalar>());
            }
            h = adaptiveStep(deltaT, b);
            if (tSub + h >= deltaT*(1 - SMALL))
            {
                h = deltaT - tSub;
                last = true;
            }
        }
        else
        {
            h = deltaT/nFixed;
            last = (nSub == nFixed - 1);
        }
        tSub += h;
        hMin = min(hMin, h);
        hMax = max(hMax, h);

        // The half-kick's factors, for this step size
        if (h != hKick)
        {
            hKick = h;
            kickF_.setSize(n);
            kickV_.setSize(n);
            kickT_.setSize(n);
            for (label i = 0; i < n; ++i)
            {
                kickF_[i] = 0.5*h*p.invM[i];
                kickV_[i] = 1/(1 + 0.5*h*p.spInvM[i]);
                kickT_[i] = 0.5*h*p.invI[i];
            }
        }

        // Half-steps with the drag -Sp v implicit (exactly the explicit
        // Verlet step when Sp = 0)
        bool rebuild = false;
        if (bodyActive_)
        {
            bodyHalfKick(h, capCoupled, parallel);
        }
        for (label i = 0; i < n; ++i)
        {
            if (!bodyActive_)
            {
                p.v[i] = (p.v[i] + kickF_[i]*p.F[i])*kickV_[i];
            }
            p.w[i] += kickT_[i]*p.T[i];

            if (coupled && !bodyActive_)
            {
                // The coupled impulse exactly as this half-kick applied it:
                // the explicit part, the drag implicit at the velocity
                // after the kick, the capillary change, at the old position
                const vector dJ
                (
                    (0.5*h)
                   *(
                        p.FcExp[i] - (p.spInvM[i]/p.invM[i])*p.v[i]
                      + capCoupled*surface_.change(i)
                    )
                );
                p.J[i] += dJ;
                p.K[i] += p.x[i] ^ dJ;
            }
            p.x[i] += h*p.v[i];
            if (surface_.active())
            {
                surface_.update(i, p.x[i], p.r[i]);
            }
            p.F[i] = p.Ffluid[i] + surface_.change(i);
            p.T[i] = Zero;

            if (list_.moved(i, p.x[i], halfSkinSqr))
            {
                rebuild = true;
            }
        }

        // All processors build together (the halos change): the halo
        // exchange also tells every processor whether one must
        if (parallel)
        {
            rebuild = halo_.update(p, rebuild);
        }
        if (rebuild)
        {
            build(parallel, rMaxAll);
        }

        // The stored energy at the end of the step for the next choice
        nContacts = evaluateForces(h, last && !adaptive, adaptive);

        if (bodyActive_)
        {
            bodyHalfKick(h, capCoupled, parallel);
        }
        scalar v2Max = 0;
        for (label i = 0; i < n; ++i)
        {
            if (!bodyActive_)
            {
                p.v[i] = (p.v[i] + kickF_[i]*p.F[i])*kickV_[i];
            }
            p.w[i] += kickT_[i]*p.T[i];
            v2Max = max(v2Max, magSqr(p.v[i]));

            if (coupled && !bodyActive_)
            {
                // The second half-kick's coupled impulse (new position)
                const vector dJ
                (
                    (0.5*h)
                   *(
                        p.FcExp[i] - (p.spInvM[i]/p.invM[i])*p.v[i]
                      + capCoupled*surface_.change(i)
                    )
                );
                p.J[i] += dJ;
                p.K[i] += p.x[i] ^ dJ;
            }
        }
        if (holdRigidMotion_)
        {
            const rigidShare rigid(rigidMotion());
            v2Max = 0;
            for (label i = 0; i < n; ++i)
            {
                p.v[i] -= rigid.at(p.x[i]) - rigid0.at(p.x[i]);
                v2Max = max(v2Max, magSqr(p.v[i]));
            }
        }
        vParticleMax_ = sqrt(v2Max);
    }

    if (parallel)
    {
        reduce(nContacts, sumOp<label>());
    }

    return stepReport{nSub, hMin, hMax, nContacts, list_.nBuilds() - nBuilds0};
}


// ************************************************************************* //
