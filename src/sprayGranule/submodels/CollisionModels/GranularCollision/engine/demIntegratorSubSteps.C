/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The adaptive sub-step (adaptiveSubSteps yes) from the list pairs'
    approach speeds: demIntegrator.H.

\*---------------------------------------------------------------------------*/

#include "demIntegrator.H"
#include "PstreamReduceOps.H"

Foam::scalar Foam::demIntegrator::approachSpeed() const
{
    const demParticles& p = particles_;
    const DynamicList<label>& first = list_.first();
    const DynamicList<label>& nbr = list_.nbr();
    const DynamicList<label>& haloFirst = list_.haloFirst();
    const DynamicList<label>& haloNbr = list_.haloNbr();

    // As evaluateForces counts them: the approach speed of a pair apart,
    // the normal speed of a touching pair either way, and the speed of an
    // impact that stores a touching pair's elastic energy (a contact
    // separating or at rest at the start of a fluid step must not get a
    // first step sized by the free particles)
    scalar vn2Max = 0;
    scalar e2Max = 0;
    const scalar Ebar = coeffs_.Ebar();
    const auto note = [&](const label i, const label j)
    {
        const vector dx(p.x[i] - p.x[j]);
        const scalar d2 = magSqr(dx) + VSMALL;
        const scalar dv = (p.v[i] - p.v[j]) & dx;
        const scalar rSum = p.r[i] + p.r[j];
        if (d2 < rSum*rSum)
        {
            vn2Max = max(vn2Max, dv*dv/d2);
            const scalar h = rSum - sqrt(d2);
            const scalar rBar = p.r[i]*p.r[j]/rSum;
            e2Max = max
            (
                e2Max,
                contactLaws::hertzForceMag(Ebar, rBar, h)*h
               *(p.invM[i] + p.invM[j])
            );
        }
        else if (dv < 0)
        {
            vn2Max = max(vn2Max, dv*dv/d2);
        }
    };
    for (label i = 0; i < p.nOwn; ++i)
    {
        for (label k = first[i]; k < first[i+1]; ++k)
        {
            note(i, nbr[k]);
        }
        for (label k = haloFirst[i]; k < haloFirst[i+1]; ++k)
        {
            note(i, haloNbr[k]);
        }
    }
    return sqrt(max(vn2Max, 0.8*e2Max));
}


Foam::scalar Foam::demIntegrator::dampingRate(const scalar reach) const
{
    const demParticles& p = particles_;
    const DynamicList<label>& first = list_.first();
    const DynamicList<label>& nbr = list_.nbr();
    const DynamicList<label>& haloFirst = list_.haloFirst();
    const DynamicList<label>& haloNbr = list_.haloNbr();
    const scalar gamma = coeffs_.parameters(0, 0).gamma;

    List<symmTensor> D(p.nOwn, Zero);
    scalar newRate = 0;
    const auto add = [&](const label i, const label j, const bool both)
    {
        const contactLaws::contactGeometry g =
            contactLaws::makeContactGeometry
            (
                p.x[i], p.x[j], p.r[i], p.r[j], p.v[i], p.v[j], Zero, Zero
            );
        if (g.h <= 0)
        {
            const vector dx(p.x[i] - p.x[j]);
            const scalar d = mag(dx);
            const scalar vn = -((p.v[i] - p.v[j]) & dx)/(d + VSMALL);
            const scalar dh = vn*reach - (d - p.r[i] - p.r[j]);
            if (dh > 0)
            {
                newRate = max(newRate, reachDampingRate(i, j, gamma, 0, dh));
            }
        }
        else
        {
            contactDamping(i, j, both, g, gamma, reach, D, newRate);
        }
    };
    for (label i = 0; i < p.nOwn; ++i)
    {
        for (label k = first[i]; k < first[i+1]; ++k)
        {
            add(i, nbr[k], true);
        }
        for (label k = haloFirst[i]; k < haloFirst[i+1]; ++k)
        {
            add(i, haloNbr[k], false);
        }
    }

    scalar rate = 0;
    forAll(D, i)
    {
        rate = max
        (
            rate,
            contactLaws::largestEigenvalueBound(D[i])*p.invM[i]
        );
    }
    return rate + newRate;
}


Foam::scalar Foam::demIntegrator::adaptiveStep
(
    const scalar deltaT,
    const adaptiveBounds& b,
    scalar& hContact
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
    const scalar hMin = deltaT/maxSubSteps_;
    const scalar hMax = deltaT/minSubSteps_;
    hContact = min(max(h, hMin), hMax);

    // The explicit damping: h max_i lambda_max(D_i)/m_i <= 1/1.25 keeps
    // h lambda <= 1.6 for every eigenvalue lambda of M^-1 C
    // (demIntegrator.H), inside the scheme's limit with a contact spring
    // (h lambda < 1.99 at h omega = 0.16, t_c/20; < 1.88 at h omega = 0.5)
    if (dampingRateMax_ > VSMALL)
    {
        h = min(h, 1/(dampingResolutionSteps_*dampingRateMax_));
    }

    return min(max(h, hMin), hMax);
}

// ************************************************************************* //
