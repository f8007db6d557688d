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

// ************************************************************************* //
