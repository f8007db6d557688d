/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "granularContactCoeffs.H"
#include "checkedRead.H"
#include "localIOdictionary.H"
#include "objectRegistry.H"
#include "Time.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * * //

namespace Foam
{

//- The sub-cycle memory of a granularContactCoeffs as a per-processor
//  dictionary in the time directories: written with the fields, read at
//  construction when the start time has it
class granularContactState
:
    public localIOdictionary
{
    const granularContactCoeffs& coeffs_;

public:

    granularContactState
    (
        const IOobject& io,
        const granularContactCoeffs& coeffs
    )
    :
        localIOdictionary(io),
        coeffs_(coeffs)
    {}

    //- The memory at the end of the fluid step, to 17 digits: a restart
    //  must see the same numbers bit for bit. vElastic is the maximum over
    //  the processors (it is reduced at the next choice anyway), so a
    //  reconstructed or re-decomposed case keeps it.
    virtual bool writeData(Ostream& os) const
    {
        dictionary& d = const_cast<granularContactState&>(*this);
        d.set("vRef", coeffs_.vRef_);
        d.set("tRef", coeffs_.tRef_);
        d.set
        (
            "vElastic",
            returnReduce(coeffs_.vElastic_, maxOp<scalar>())
        );
        d.set("nSubCyclesOld", coeffs_.nSubCyclesOld_);

        const int precision = os.precision(17);
        const bool ok = localIOdictionary::writeData(os);
        os.precision(precision);
        return ok;
    }
};

} // End namespace Foam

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
    nSubCyclesOld_(-1),
    vRef_(0),
    tRef_(-GREAT),
    vElastic_(0),
    statePtr_()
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


Foam::granularContactCoeffs::granularContactCoeffs
(
    const granularContactCoeffs& c
)
:
    E_(c.E_),
    nu_(c.nu_),
    gamma_(c.gamma_),
    kappa_(c.kappa_),
    mu_(c.mu_),
    omegaWet_(c.omegaWet_),
    omegaDry_(c.omegaDry_),
    collisionResolutionSteps_(c.collisionResolutionSteps_),
    cohesionAreaMaximum_(c.cohesionAreaMaximum_),
    nSubCyclesOld_(c.nSubCyclesOld_),
    vRef_(c.vRef_),
    tRef_(c.tRef_),
    vElastic_(c.vElastic_),
    statePtr_()
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::granularContactCoeffs::~granularContactCoeffs()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::granularContactCoeffs::attachState
(
    const objectRegistry& db,
    const word& who,
    const fileName& local
) const
{
    // "granularCollision(walls)" -> "granularCollisionwalls"
    const word name(word::validate(who) + "State");

    // Only the first model of that name is written (a copy of a model
    // would register the same name)
    const bool first = !db.foundObject<regIOobject>(name);

    granularContactState* s = new granularContactState
    (
        IOobject
        (
            name,
            // The first call comes in the first step, after ++runTime:
            // the memory is in the start time's directory
            db.time().timeName(db.time().startTime().value()),
            local,
            db,
            first ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
            first ? IOobject::AUTO_WRITE : IOobject::NO_WRITE,
            first
        ),
        *this
    );
    statePtr_.reset(s);

    if (first && s->found("vRef"))
    {
        vRef_ = s->get<scalar>("vRef");
        tRef_ = s->get<scalar>("tRef");
        vElastic_ = max(vElastic_, s->get<scalar>("vElastic"));
        nSubCyclesOld_ = s->get<label>("nSubCyclesOld");

        Info<< who << ": restarted the sub-cycle memory from "
            << s->objectPath() << ": vRef " << vRef_ << " m/s at t = "
            << tRef_ << " s, vElastic " << vElastic_ << " m/s" << endl;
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
    p.cohesionAreaMaximum = cohesionAreaMaximum_;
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
