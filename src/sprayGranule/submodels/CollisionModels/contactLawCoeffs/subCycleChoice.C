/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "subCycleChoice.H"
#include "localIOdictionary.H"
#include "objectRegistry.H"
#include "Time.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * * //

namespace Foam
{

//- The sub-cycle memory of a subCycleChoice as a per-processor dictionary
//  in the time directories: written with the fields, read at construction
//  when the start time has it
class subCycleChoiceState
:
    public localIOdictionary
{
    const subCycleChoice& choice_;

public:

    subCycleChoiceState
    (
        const IOobject& io,
        const subCycleChoice& choice
    )
    :
        localIOdictionary(io),
        choice_(choice)
    {}

    //- The memory at the end of the fluid step, to 17 digits: a restart
    //  must see the same numbers bit for bit. vElastic is the maximum over
    //  the processors (it is reduced at the next choice anyway), so a
    //  reconstructed or re-decomposed case keeps it.
    virtual bool writeData(Ostream& os) const
    {
        dictionary& d = const_cast<subCycleChoiceState&>(*this);
        d.set("vRef", choice_.vRef_);
        d.set("tRef", choice_.tRef_);
        d.set
        (
            "vElastic",
            returnReduce(choice_.vElastic_, maxOp<scalar>())
        );
        d.set("nSubCyclesOld", choice_.nSubCyclesOld_);

        const int precision = os.precision(17);
        const bool ok = localIOdictionary::writeData(os);
        os.precision(precision);
        return ok;
    }
};

} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::subCycleChoice::subCycleChoice(const contactLawCoeffs& coeffs)
:
    coeffs_(coeffs),
    nSubCyclesOld_(-1),
    vRef_(0),
    tRef_(-GREAT),
    vElastic_(0),
    statePtr_()
{}


Foam::subCycleChoice::subCycleChoice(const subCycleChoice& c)
:
    coeffs_(c.coeffs_),
    nSubCyclesOld_(c.nSubCyclesOld_),
    vRef_(c.vRef_),
    tRef_(c.tRef_),
    vElastic_(c.vElastic_),
    statePtr_()
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::subCycleChoice::~subCycleChoice()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::subCycleChoice::attachState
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

    subCycleChoiceState* s = new subCycleChoiceState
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

Foam::label Foam::subCycleChoice::nSubCycles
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
    const scalar Ebar = coeffs_.Ebar();

    // Forget the remembered impact speed once any contact started at it
    // is over (two contact times)
    if
    (
        vMax >= vRef_
     || time - tRef_
      > 2*contactLaws::hertzContactTime(mStar, rBar, Ebar, vRef_)
    )
    {
        vRef_ = vMax;
        tRef_ = time;
    }

    const scalar vCoh = coeffs_.cohesiveSpeed(mStar, rBar);
    const scalar v = max(vRef_, vCoh);

    if (v < VSMALL)
    {
        // Nothing moves and nothing attracts: no contact to resolve
        return 1;
    }

    const scalar tc = contactLaws::hertzContactTime(mStar, rBar, Ebar, v);

    // The explicit damping of eq. 8 is stable while h sum_j c_ij/m_i <= 1
    // (demIntegrator.H); at the overlap an impact at v reaches, with up to
    // 12 partners of the smallest pair's size, sum_j c_ij/m_i <= 6 c/m*
    const scalar hImpact =
        contactLaws::hertzImpactOverlap(mStar, rBar, Ebar, v);
    const scalar cDamp =
        coeffs_.parameters(0, 0).gamma*std::sqrt(rBar*hImpact);
    const scalar nDamp = deltaT*6*cDamp/mStar;

    const label n =
        max
        (
            label(1),
            label
            (
                ceil(max(deltaT*coeffs_.collisionResolutionSteps()/tc, nDamp))
            )
        );

    if (n != nSubCyclesOld_)
    {
        const scalar tR =
            contactLaws::rayleighTime(rMin, rhoMax, coeffs_.E(), coeffs_.nu());

        Info<< who << ": Hertz contact time " << tc << " s at v = " << v
            << " m/s (v_max " << vRef_ << ", v_cohesive " << vCoh
            << "), Rayleigh time " << tR << " s" << nl
            << "    nSubCycles = " << n << ", collision step " << deltaT/n
            << " s = t_c/" << tc*n/deltaT << ", damping time "
            << mStar/(6*cDamp + VSMALL) << " s" << endl;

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
