/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The rolling resistance's torques of one sub-step (addRollingTorques):
    demIntegrator.H, contactLaws/rollingResistance.H.

\*---------------------------------------------------------------------------*/

#include "demIntegrator.H"
#include "rollingResistance.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::demIntegrator::rollingTorque
(
    const label I,
    const label J,
    const pairHistory& hist,
    const scalar dt
) const
{
    const demParticles& p = particles_;
    const vector dx(p.x[I] - p.x[J]);
    const scalar d2 = magSqr(dx);
    const scalar rSum = p.r[I] + p.r[J];
    if (d2 >= rSum*rSum)
    {
        return Zero;
    }

    const contactLaws::contactGeometry g = contactLaws::makeContactGeometry
    (
        dx, d2, p.r[I], p.r[J], p.v[I], p.v[J], p.w[I], p.w[J]
    );

    // The load: eq. 9's bond on the area the main law used, or the Hertz
    // force (LIGGGHTS' cdt takes the elastic k_n delta_n)
    scalar load = 0;
    if (coeffs_.rollingResistance() == rollingLoad::cohesion)
    {
        const scalar omega = contactLaws::effectiveCohesion
        (
            p.alpha[I], p.alpha[J], coeffs_.omegaWet(), coeffs_.omegaDry()
        );
        load = omega*
        (
            coeffs_.cohesionAreaMaximum()
          ? contactLaws::cohesionArea(g, hist.hMax)
          : g.area
        );
    }
    else
    {
        load = contactLaws::hertzForceMag(g, coeffs_.Ebar());
    }

    // The explicit step removes at most this share of the pair's relative
    // rolling per sub-step (a particle with up to 20 such contacts cannot
    // reverse its rolling)
    const scalar share = 0.1;
    const scalar cMax = share/((p.invI[I] + p.invI[J])*dt + VSMALL);

    return contactLaws::rollingTorque
    (
        g.n, p.w[I], p.w[J], g.rBar, load, coeffs_.rollingFriction(),
        coeffs_.rollingViscousSpeed(), cMax
    );
}


void Foam::demIntegrator::addRollingTorques(const scalar dt)
{
    demParticles& p = particles_;
    const DynamicList<label>& first = list_.first();
    const DynamicList<label>& nbr = list_.nbr();
    const DynamicList<pairHistory>& hist = list_.history();
    const DynamicList<label>& haloFirst = list_.haloFirst();
    const DynamicList<label>& haloNbr = list_.haloNbr();
    const DynamicList<pairHistory>& haloHist = list_.haloHistory();

    for (label i = 0; i < p.nOwn; ++i)
    {
        for (label k = first[i]; k < first[i+1]; ++k)
        {
            const label j = nbr[k];
            const vector M(rollingTorque(i, j, hist[k], dt));
            p.T[i] += M;
            p.T[j] -= M;
        }

        // A halo pair in the order of the particles' identities, as the
        // other processor evaluates it: the torque on the own one only
        for (label k = haloFirst[i]; k < haloFirst[i+1]; ++k)
        {
            const label j = haloNbr[k];
            if (p.id[j] < p.id[i])
            {
                p.T[i] -= rollingTorque(j, i, haloHist[k], dt);
            }
            else
            {
                p.T[i] += rollingTorque(i, j, haloHist[k], dt);
            }
        }
    }
}


// ************************************************************************* //
