/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "demIntegrator.H"
#include "cpuDispatch.H"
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
    dampingResolutionSteps_
    (
        sprayGranule::readScalarInRangeOrDefault
        (
            dict, "dampingResolutionSteps", 1.25, 1.25, true, 1e6, true,
            "1.25 <= dampingResolutionSteps <= 1e6 (adaptive steps per "
            "damping time of eq. 8; 1.25 keeps the explicit damping stable)"
        )
    ),
    holdRigidMotion_
    (
        sprayGranule::readChoiceOrDefault
        (
            dict, "rigidMotion", wordList({"free", "held"}), "free"
        ) == "held"
    ),
    rotation_
    (
        sprayGranule::readChoiceOrDefault
        (
            dict, "rotation", wordList({"free", "none"}), "free"
        ) == "free"
    ),
    rolling_(coeffs.rollingResistance() != rollingLoad::none),
    vnMax_(0),
    vParticleMax_(0),
    dampingRateMax_(0),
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
    if (rolling_ && !rotation_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rotation' = none in dictionary " << dict.name()
            << " leaves nothing to resist for 'rollingResistance' "
            << contactLawCoeffs::rollingLoadNames[coeffs.rollingResistance()]
            << ": use rotation free or rollingResistance none"
            << exit(FatalIOError);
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
    dampingResolutionSteps_(d.dampingResolutionSteps_),
    holdRigidMotion_(d.holdRigidMotion_),
    rotation_(d.rotation_),
    rolling_(d.rolling_),
    vnMax_(d.vnMax_),
    vParticleMax_(0),
    dampingRateMax_(0),
    bodyActive_(false),
    walls_(d.walls_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::size_t Foam::demIntegrator::memoryBytes() const
{
    return
        particles_.memoryBytes() + list_.memoryBytes()
      + halo_.memoryBytes() + walls_.memoryBytes() + surface_.memoryBytes()
      + demMemory::bytes(kickF_) + demMemory::bytes(kickV_)
      + demMemory::bytes(kickT_) + demMemory::bytes(kickA_)
      + demMemory::bytes(kickB_) + demMemory::bytes(inLiquid_)
      + demMemory::bytes(dampingTensor_);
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


SPRAYGRANULE_CPU_DISPATCH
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

    // The adaptive step without the damping's bound
    scalar hContact = 0;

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

        // The damping for the first step, with the contacts that can start
        // within two steps of the size the rest gives (the same on every
        // processor)
        if (parallel)
        {
            reduce(vnMax_, maxOp<scalar>());
            reduce(vParticleMax_, maxOp<scalar>());
        }
        dampingRateMax_ = 0;
        adaptiveStep(deltaT, b, hContact);
        dampingRateMax_ = dampingRate(2*hContact);
    }

    // The momenta to hold (rigidMotion held), corrected on the particles
    // the fluid forces act on
    momentumHold held;
    if (holdRigidMotion_)
    {
        inLiquid_.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            inLiquid_[i] =
                p.alpha[i] > 0 || p.spInvM[i] > 0 || magSqr(p.Ffluid[i]) > 0;
        }
        held = momentumHold(p.x, p.v, p.invM, inLiquid_, n);
    }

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
            // The same step on every processor (one reduction: the
            // component-wise max)
            if (parallel)
            {
                vector maxima(vnMax_, vParticleMax_, dampingRateMax_);
                reduce(maxima, maxOp<vector>());
                vnMax_ = maxima.x();
                vParticleMax_ = maxima.y();
                dampingRateMax_ = maxima.z();
            }
            h = adaptiveStep(deltaT, b, hContact);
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
                kickT_[i] = rotation_ ? 0.5*h*p.invI[i] : 0;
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
            // (vi in registers: see the second half-kick)
            const vector vi
            (
                bodyActive_ ? p.v[i] : (p.v[i] + kickF_[i]*p.F[i])*kickV_[i]
            );
            p.v[i] = vi;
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
                        p.FcExp[i] - (p.spInvM[i]/p.invM[i])*vi
                      + capCoupled*surface_.change(i)
                    )
                );
                p.J[i] += dJ;
                p.K[i] += p.x[i] ^ dJ;
            }
            p.x[i] += h*vi;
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
        nContacts =
            evaluateForces(h, last && !adaptive, adaptive, 2*hContact);
        if (rolling_)
        {
            addRollingTorques(h);
        }

        if (bodyActive_)
        {
            bodyHalfKick(h, capCoupled, parallel);
        }
        scalar v2Max = 0;
        for (label i = 0; i < n; ++i)
        {
            // The new velocity kept in registers: reloaded after the store
            // (w's store may alias it), a vector load across the two stores
            // of x, y and z cannot be forwarded (measured: 1.6x the loop)
            const vector vi
            (
                bodyActive_ ? p.v[i] : (p.v[i] + kickF_[i]*p.F[i])*kickV_[i]
            );
            p.v[i] = vi;
            p.w[i] += kickT_[i]*p.T[i];
            v2Max = max(v2Max, magSqr(vi));

            if (coupled && !bodyActive_)
            {
                // The second half-kick's coupled impulse (new position)
                const vector dJ
                (
                    (0.5*h)
                   *(
                        p.FcExp[i] - (p.spInvM[i]/p.invM[i])*vi
                      + capCoupled*surface_.change(i)
                    )
                );
                p.J[i] += dJ;
                p.K[i] += p.x[i] ^ dJ;
            }
        }
        if (holdRigidMotion_)
        {
            held.restore(p.x, p.v, p.invM, inLiquid_, n, v2Max);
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
