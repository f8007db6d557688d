/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "GranularCollision.H"
#include "profiling.H"
#include "cloudExtremes.H"
#include "checkedRead.H"
#include "cloudCouplingCoeffs.H"
#include "wallPolyPatch.H"
#include <chrono>
#include <ctime>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::GranularCollision<CloudType>::nSubSteps() const
{
    // The same choice as granularContact and granularWall (smallest pair,
    // largest surface speed, stored elastic energy), so both paths use the
    // same collision step
    label n = steps_.nSubCycles(typeName, this->owner(), false);

    const wallPlanes& walls = dem_.walls();
    if (walls.size())
    {
        n = max
        (
            n,
            walls.steps().nSubCycles(typeName + "(walls)", this->owner(), true)
        );
    }

    return min(max(n, dem_.minSubSteps()), dem_.maxSubSteps());
}


template<class CloudType>
Foam::demIntegrator::adaptiveBounds
Foam::GranularCollision<CloudType>::adaptiveBounds() const
{
    const cloudExtremes ext(this->owner());
    return demIntegrator::adaptiveBounds
    {
        0.5*ext.mMin,
        0.5*ext.rMin,
        contactLaws::rayleighTime
        (
            ext.rMin, ext.rhoMax, coeffs_.E(), coeffs_.nu()
        ),
        ext.rMin
    };
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::report
(
    const demIntegrator::stepReport& s,
    const label n,
    const scalar elapsed
) const
{
    Info<< "    " << typeName << ": " << s.nSub << " sub-steps of " << s.hMin;
    if (s.hMax > s.hMin*(1 + SMALL))
    {
        Info<< " to " << s.hMax;
    }
    Info<< " s, " << s.nContacts << " contacts, "
        << s.nBuilds << " list builds, "
        << scalar(n)*s.nSub/(elapsed + VSMALL) << " particle-steps/s"
        << " (processor 0); DEM wall time " << demTime_ << " s, CPU time "
        << demCpuTime_ << " s so far" << endl;
    if (dem_.bodyActive())
    {
        const liquidBody& b = dem_.body();
        Info<< "    liquid body: mass " << b.mass() << " kg, centroid "
            << b.centroid() << ", velocity " << b.velocity() << " m/s,"
            << " angular velocity " << b.omega() << " 1/s" << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::GranularCollision<CloudType>::GranularCollision
(
    const dictionary& dict,
    CloudType& owner
)
:
    CollisionModel<CloudType>(dict, owner, typeName),
    coeffs_(this->coeffDict()),
    steps_(coeffs_),
    dem_(coeffs_, steps_, owner.mesh(), this->coeffDict()),
    adaptive_
    (
        sprayGranule::readBoolOrDefault
        (
            this->coeffDict(), "adaptiveSubSteps", false
        )
    ),
    started_(false),
    dragConservative_
    (
        cloudCouplingCoeffs(owner.particleProperties()).conservativeDrag
    ),
    rMaxAll_(0),
    nSubSteps_(0),
    nParticleSteps_(0),
    demTime_(0),
    demCpuTime_(0),
    memoryPerParticle_(0)
{
    // Keywords that moved or went: an old case must not run with silent
    // defaults
    for (const word key : {"dragCoupling", "capillaryUpdate"})
    {
        if (this->coeffDict().found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(this->coeffDict())
                << "Entry '" << key << "' in " << this->coeffDict().name()
                << " is no longer read: "
                << (
                       key == "dragCoupling"
                     ? "write 'drag conservative|stock' in the 'coupling'"
                       " sub-dictionary of the cloud's properties"
                     : "the capillary force always moves with the particle"
                       " in the sub-steps"
                   )
                << exit(FatalIOError);
        }
    }

    // The hold gives back what a liquid driven by the reactions would take
    if
    (
        dem_.holdsRigidMotion()
     && owner.solution().coupled()
     && !cloudCouplingCoeffs(owner.particleProperties()).none
    )
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry 'rigidMotion' = held in dictionary "
            << this->coeffDict().name() << " needs the reactions held by"
            << " the drop's frame: coupling { deposition none; } in "
            << owner.particleProperties().name() << exit(FatalIOError);
    }

    if (coeffs_.wetnessImmersion() && !findCapillaryForce())
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry 'wetness immersion' in dictionary "
            << this->coeffDict().name() << " needs the capillary force"
            << " (particleForces { capillary { ... } }), whose depth gives"
            << " each particle's immersion" << exit(FatalIOError);
    }

    // The engine applies a rebound where it moves a parcel to its DEM
    // position, at the fluid step's end (hitWall)
    const auto& patchModel = owner.patchInteraction();
    if
    (
        !dem_.walls().size()
     && owner.mesh().boundaryMesh().template findPatchIDs<wallPolyPatch>().size()
     && patchModel.type() == "standardWallInteraction"
     && patchModel.coeffDict().template getOrDefault<word>("type", "") == "rebound"
    )
    {
        WarningInFunction
            << "patchInteractionModel standardWallInteraction rebound with"
            << " walls none in " << this->coeffDict().name() << ": the"
            << " engine reflects a parcel at the end of the fluid step, so"
            << " one that crosses a wall within a step is no contact for"
            << " the parcels behind it until then. Use walls planes for"
            << " walls the particles press on, or type escape for a boundary"
            << " they only leave by" << endl;
    }

    Info<< typeName << ": cohesion (eq. 9) on "
        << (
               coeffs_.cohesionAreaMaximum()
             ? "the largest intersection each contact has had"
               " (cohesionArea maximum)"
             : "the present intersection (cohesionArea current)"
           )
        << ", drag share " << (dragConservative_ ? "conservative" : "stock")
        << ", rigid motion " << (dem_.holdsRigidMotion() ? "held" : "free")
        << ", wetness (eq. 16) "
        << (coeffs_.wetnessImmersion() ? "immersion" : "cell")
        << ", rolling resistance "
        << contactLawCoeffs::rollingLoadNames[coeffs_.rollingResistance()];
    if (coeffs_.rollingResistance() != rollingLoad::none)
    {
        Info<< " (rollingFriction " << coeffs_.rollingFriction()
            << ", viscous below " << coeffs_.rollingViscousSpeed()
            << " rad/s)";
    }
    Info<< endl;
}


template<class CloudType>
Foam::GranularCollision<CloudType>::GranularCollision
(
    const GranularCollision<CloudType>& cm
)
:
    CollisionModel<CloudType>(cm),
    coeffs_(cm.coeffs_),
    steps_(cm.steps_),
    dem_(cm.dem_, coeffs_, steps_),
    adaptive_(cm.adaptive_),
    started_(cm.started_),
    dragConservative_(cm.dragConservative_),
    rMaxAll_(0),
    nSubSteps_(0),
    nParticleSteps_(0),
    demTime_(0),
    demCpuTime_(0),
    memoryPerParticle_(0)
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

template<class CloudType>
Foam::GranularCollision<CloudType>::~GranularCollision()
{
    if (nSubSteps_ > 0)
    {
        Info<< typeName << ": " << nSubSteps_ << " sub-steps, "
            << nParticleSteps_ << " particle-steps in " << demTime_
            << " s of DEM: " << nParticleSteps_/(demTime_ + VSMALL)
            << " particle-steps/s; " << dem_.list().nBuilds()
            << " list builds; DEM data " << memoryPerParticle_
            << " bytes per particle at most" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::GranularCollision<CloudType>::collide()
{
    addProfiling(dem, "sprayGranule::granularCollision::collide");
    const auto tStart = std::chrono::steady_clock::now();
    const std::clock_t cStart = std::clock();

    CloudType& cloud = this->owner();
    const scalar deltaT = cloud.db().time().deltaTValue();
    const bool coupled = cloud.solution().coupled();
    const bool par = Pstream::parRun();

    // 1. Every parcel restarts from its start state, in the arrays
    if (par)
    {
        exchangeStartStates(cloud);
    }
    const List<parcelType*> parcels(gather(cloud));

    // 2. The contact histories from the collision records
    readRecords(parcels);

    // 3. The sub-steps: the list first, so that the first step's sub-cycle
    //    choice sees the initial overlaps
    dem_.build(par, rMaxAll_);
    if (!started_)
    {
        dem_.noteInitialOverlaps();
        started_ = true;
    }
    // Fixed: the stock path's count for the whole fluid step; adaptive:
    // chosen before every sub-step within the cloud's bounds
    const label nFixed = adaptive_ ? 0 : nSubSteps();
    const demIntegrator::adaptiveBounds bounds
    (
        adaptive_ ? adaptiveBounds() : demIntegrator::adaptiveBounds{0, 0, 0, 0}
    );
    const demIntegrator::stepReport s =
        dem_.integrate(deltaT, nFixed, bounds, coupled, par, rMaxAll_);

    // The liquid as a body of its own (liquidFrameDrag frame body) keeps
    // the motion the sub-steps gave it
    if (dem_.bodyActive())
    {
        const auto* dragPtr = findFrameDrag();
        if (dragPtr && dragPtr->frameBody())
        {
            dragPtr->setBodyMotion(dem_.body().velocity(), dem_.body().omega());
        }
    }

    // 4. Every parcel to its DEM position and velocity, its contacts into
    //    its records
    label nStopped = 0;
    DynamicList<parcelType*> escaped;
    DynamicList<leavingParcel> leaving
    (
        writeBack(parcels, deltaT, nStopped, escaped)
    );
    writeRecords(parcels);

    // 5. The carrier's share along the DEM path (eq. 11)
    dragShare_.clear();
    if (coupled)
    {
        couple(parcels, leaving, deltaT);
    }
    if (par)
    {
        // After the last use of parcels: some of them leave
        transferParcels(leaving, nStopped, escaped);
    }
    // The patch interaction let them escape at a wall (escape): after
    // their coupled impulses are deposited
    for (parcelType* pPtr : escaped)
    {
        cloud.deleteParticle(*pPtr);
    }

    if (nStopped)
    {
        WarningInFunction
            << nStopped << " parcels hit a boundary face on the way to"
            << " their DEM position" << endl;
    }
    // The engine's own data at its largest: the start states are still held
    if (parcels.size())
    {
        const std::size_t bytes =
            dem_.memoryBytes() + demMemory::bytes(start_)
          + demMemory::bytes(index_) + demMemory::bytes(dragShare_);
        memoryPerParticle_ =
            max(memoryPerParticle_, scalar(bytes)/parcels.size());
        if (debug)
        {
            const scalar n = parcels.size();
            Info<< "    DEM data per particle: total " << bytes/n
                << ", arrays " << dem_.particles().memoryBytes()/n
                << ", list " << dem_.list().memoryBytes()/n
                << ", walls " << dem_.walls().memoryBytes()/n
                << ", start states " << demMemory::bytes(start_)/n
                << ", index " << demMemory::bytes(index_)/n
                << ", drag shares " << demMemory::bytes(dragShare_)/n
                << endl;
        }
    }
    start_.clear();

    const scalar elapsed =
        std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - tStart
        ).count();
    demTime_ += elapsed;
    demCpuTime_ += scalar(std::clock() - cStart)/CLOCKS_PER_SEC;
    nSubSteps_ += s.nSub;
    nParticleSteps_ += scalar(parcels.size())*s.nSub;
    report(s, parcels.size(), elapsed);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "GranularCollisionState.C"
#include "GranularCollisionRecords.C"
#include "GranularCollisionCoupling.C"

// ************************************************************************* //
