/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "contactLawCoeffs.H"
#include "checkedRead.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// LIGGGHTS and MercuryDPM advise 20-50 steps per contact; below 20 the
// restitution and contact time errors exceed a few percent
const Foam::scalar Foam::contactLawCoeffs::minResolutionSteps = 20;

const Foam::Enum<Foam::rollingLoad> Foam::contactLawCoeffs::rollingLoadNames
({
    { rollingLoad::none, "none" },
    { rollingLoad::cohesion, "cohesion" },
    { rollingLoad::normal, "normal" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactLawCoeffs::contactLawCoeffs(const dictionary& dict)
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
            dict, "collisionResolutionSteps", 50, 1, true, 1e6, true,
            "1 <= collisionResolutionSteps <= 1e6 (steps per Hertz contact"
            " time; more would overflow the sub-cycle count)"
        )
    ),
    cohesionAreaMaximum_
    (
        sprayGranule::readChoiceOrDefault
        (
            dict, "cohesionArea", wordList{"current", "maximum"}, "current"
        ) == "maximum"
    ),
    wetnessImmersion_
    (
        sprayGranule::readChoiceOrDefault
        (
            dict, "wetness", wordList{"cell", "immersion"}, "cell"
        ) == "immersion"
    ),
    rollingLoad_
    (
        sprayGranule::readEnumOrDefault
        (
            rollingLoadNames, dict, "rollingResistance", rollingLoad::none
        )
    ),
    rollingFriction_(0),
    rollingViscousSpeed_(100)
{
    if (rollingLoad_ == rollingLoad::none)
    {
        for (const char* key : {"rollingFriction", "rollingViscousSpeed"})
        {
            if (dict.found(key, keyType::LITERAL))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry '" << key << "' in dictionary " << dict.name()
                    << " needs a rolling resistance (rollingResistance"
                    << " cohesion or normal); with rollingResistance none it"
                    << " would be ignored" << nl << exit(FatalIOError);
            }
        }
    }
    else
    {
        rollingFriction_ = sprayGranule::readScalarInRange
        (
            dict, "rollingFriction", 0, false, 1, true,
            "0 < rollingFriction <= 1 (the lever arm mu_r rBar of the"
            " rolling resistance within the contact's radius)"
        );
        rollingViscousSpeed_ = sprayGranule::readScalarInRangeOrDefault
        (
            dict, "rollingViscousSpeed", 100, 0, false, GREAT, true,
            "rollingViscousSpeed > 0 [rad/s]"
        );
    }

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

Foam::contactLaws::contactParameters Foam::contactLawCoeffs::parameters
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
    p.cohesionAreaMaximum = cohesionAreaMaximum_;
    return p;
}


Foam::scalar Foam::contactLawCoeffs::cohesiveSpeed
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


// ************************************************************************* //
