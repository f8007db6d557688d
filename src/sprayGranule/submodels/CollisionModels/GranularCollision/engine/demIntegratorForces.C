/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The contact forces of one sub-step (pairContact, evaluateForces) and the
    note of the initial overlaps: demIntegrator.H.

\*---------------------------------------------------------------------------*/

#include "demIntegrator.H"
#include "cpuDispatch.H"
#include "PstreamReduceOps.H"

Foam::scalar Foam::demIntegrator::reachDampingRate
(
    const label I,
    const label J,
    const scalar gamma,
    const scalar h,
    const scalar dh
) const
{
    const demParticles& p = particles_;
    const scalar rBar = p.r[I]*p.r[J]/(p.r[I] + p.r[J]);
    return reachDampingRate
    (
        gamma, std::sqrt(rBar), h, std::sqrt(h), dh,
        max(p.invM[I], p.invM[J])
    );
}


void Foam::demIntegrator::contactDamping
(
    const label I,
    const label J,
    const bool ownJ,
    const contactLaws::contactGeometry& g,
    const scalar gamma,
    const scalar reach,
    UList<symmTensor>& D,
    scalar& newRate
) const
{
    const symmTensor Dij(contactLaws::dampingCoefficient(g, gamma)*sqr(g.n));
    D[I] += Dij;
    if (ownJ)
    {
        D[J] += Dij;
    }

    // What it adds to the damping in D while it approaches for reach
    // (from the geometry's roots)
    const scalar vn = -(g.vRel & g.n);
    if (vn > 0)
    {
        const demParticles& p = particles_;
        newRate = max
        (
            newRate,
            reachDampingRate
            (
                gamma, g.sqrtRBar, g.h, g.sqrtH, vn*reach,
                max(p.invM[I], p.invM[J])
            )
        );
    }
}


// Inlined into evaluateForces' two loops: called once per listed pair and
// sub-step, the out-of-line call (through the PLT) passed g and cf through
// memory
__attribute__((always_inline)) inline bool Foam::demIntegrator::pairContact
(
    const label I,
    const label J,
    contactLaws::contactParameters& par,
    const scalar dt,
    pairHistory& hist,
    const bool adaptive,
    const scalar reach,
    scalar& vn2Max,
    scalar& newRate,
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
            // Approach speed of a near pair, squared
            const scalar dv = (p.v[I] - p.v[J]) & dx;
            if (dv < 0)
            {
                vn2Max = max(vn2Max, dv*dv/d2);

                // A contact about to start within reach: its damping
                const scalar d = sqrt(d2);
                const scalar dh = -dv/d*reach - (d - rSum);
                if (dh > 0)
                {
                    newRate = max
                    (
                        newRate, reachDampingRate(I, J, par.gamma, 0, dh)
                    );
                }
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


SPRAYGRANULE_CPU_DISPATCH
Foam::label Foam::demIntegrator::evaluateForces
(
    const scalar dt,
    const bool note,
    const bool adaptive,
    const scalar reach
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
    scalar newRate = 0;
    if (adaptive)
    {
        dampingTensor_.setSize(n);
        dampingTensor_ = Zero;
    }
    else
    {
        dampingTensor_.clear();
    }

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

            if
            (
                !pairContact
                (
                    i, j, par, dt, hist[k], adaptive, reach, vn2Max, newRate,
                    g, cf
                )
            )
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
                    contactDamping
                    (
                        i, j, true, g, par.gamma, reach, dampingTensor_,
                        newRate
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
                    adaptive, reach, vn2Max, newRate, g, cf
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
                    // (vRel and n both flip with the order of the pair)
                    contactDamping
                    (
                        i, j, false, g, par.gamma, reach, dampingTensor_,
                        newRate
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

    walls_.addForces(p, dt, note, vn2Max, dampingTensor_);

    vnMax_ = sqrt(max(vn2Max, 0.8*e2Max));

    scalar rate = 0;
    forAll(dampingTensor_, i)
    {
        rate = max
        (
            rate,
            contactLaws::largestEigenvalueBound(dampingTensor_[i])*p.invM[i]
        );
    }
    dampingRateMax_ = rate + newRate;

    return nContacts;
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

// ************************************************************************* //
