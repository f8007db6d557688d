/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "granularContactCoeffs.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// LIGGGHTS and MercuryDPM advise 20-50 steps per contact; below 20 the
// restitution and contact time errors exceed a few percent
const Foam::scalar Foam::granularContactCoeffs::minResolutionSteps = 20;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularContactCoeffs::granularContactCoeffs(const dictionary& dict)
:
    E_(sprayGranule::readPositive(dict, "E")),
    nu_
    (
        sprayGranule::readScalarInRange
        (
            dict, "nu", -1, false, 0.5, false,
            "-1 < nu < 0.5 (Poisson's ratio of a stable isotropic solid;"
            " 0.5 makes Ebar infinite)"
        )
    ),
    gamma_(sprayGranule::readNonNegative(dict, "gamma")),
    kappa_(sprayGranule::readNonNegative(dict, "kappa")),
    mu_(sprayGranule::readNonNegative(dict, "mu")),
    omegaWet_(sprayGranule::readNonNegative(dict, "omegaWet")),
    omegaDry_(sprayGranule::readNonNegative(dict, "omegaDry")),
    collisionResolutionSteps_
    (
        sprayGranule::readScalarInRangeOrDefault
        (
            dict, "collisionResolutionSteps", 50, 1, true, GREAT, true,
            "collisionResolutionSteps >= 1 (steps per Hertz contact time)"
        )
    ),
    nSubCyclesOld_(-1),
    vRef_(0),
    tRef_(-GREAT),
    vElastic_(0)
{
    if (omegaWet_ > omegaDry_)
    {
        WarningInFunction
            << "omegaWet = " << omegaWet_ << " > omegaDry = " << omegaDry_
            << " in dictionary " << dict.name() << nl
            << "    The paper keeps the wet cohesion omega_i at or below the"
            << " dry omega_o; continuing as asked." << endl;
    }

    if (collisionResolutionSteps_ < minResolutionSteps)
    {
        WarningInFunction
            << "collisionResolutionSteps = " << collisionResolutionSteps_
            << " < " << minResolutionSteps << " in dictionary "
            << dict.name() << nl
            << "    Contacts are under-resolved: expect errors of several"
            << " percent in contact time and restitution." << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::contactLaws::contactParameters Foam::granularContactCoeffs::parameters
(
    const scalar alphaI,
    const scalar alphaJ
) const
{
    contactLaws::contactParameters p;
    p.Ebar = Ebar();
    p.gamma = gamma_;
    p.kappa = kappa_;
    p.mu = mu_;
    p.omega =
        contactLaws::effectiveCohesion(alphaI, alphaJ, omegaWet_, omegaDry_);
    return p;
}


Foam::scalar Foam::granularContactCoeffs::cohesiveSpeed
(
    const scalar mStar,
    const scalar rBar
) const
{
    const scalar omega = max(omegaWet_, omegaDry_);
    const scalar pi = constant::mathematical::pi;
    const scalar hEq = sqr(3*pi*omega*sqrt(rBar)/Ebar());
    const scalar W = 0.2*pi*omega*rBar*sqr(hEq);
    return sqrt(2*W/(mStar + VSMALL));
}


Foam::label Foam::granularContactCoeffs::nSubCycles
(
    const word& who,
    const scalar time,
    const scalar deltaT,
    const scalar mStar,
    const scalar rBar,
    const scalar vMax,
    const scalar rMin,
    const scalar rhoMax
) const
{
    // Forget the remembered impact speed once any contact started at it
    // is over (two contact times)
    if
    (
        vMax >= vRef_
     || time - tRef_
      > 2*contactLaws::hertzContactTime(mStar, rBar, Ebar(), vRef_)
    )
    {
        vRef_ = vMax;
        tRef_ = time;
    }

    const scalar vCoh = cohesiveSpeed(mStar, rBar);
    const scalar v = max(vRef_, vCoh);

    if (v < VSMALL)
    {
        // Nothing moves and nothing attracts: no contact to resolve
        return 1;
    }

    const scalar tc = contactLaws::hertzContactTime(mStar, rBar, Ebar(), v);
    const label n =
        max(label(1), label(ceil(deltaT*collisionResolutionSteps_/tc)));

    if (n != nSubCyclesOld_)
    {
        const scalar tR = contactLaws::rayleighTime(rMin, rhoMax, E_, nu_);

        Info<< who << ": Hertz contact time " << tc << " s at v = " << v
            << " m/s (v_max " << vRef_ << ", v_cohesive " << vCoh
            << "), Rayleigh time " << tR << " s" << nl
            << "    nSubCycles = " << n << ", collision step " << deltaT/n
            << " s = t_c/" << tc*n/deltaT << endl;

        if (deltaT/n > tR)
        {
            WarningInFunction
                << who << ": the collision step " << deltaT/n
                << " s exceeds the Rayleigh time " << tR << " s:"
                << " dense packings may be under-resolved." << endl;
        }
        nSubCyclesOld_ = n;
    }

    return n;
}


// ************************************************************************* //
