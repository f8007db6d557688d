/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    GranularCollision: the parcels' start states, their gathering into the
    engine's arrays and the write-back of the DEM state to the parcels.

    Why nSubCycles() records the start: CollidingCloud::motion calls it
    once per fluid step before it tracks, the only point at which the
    start state can be taken. The parcels are then tracked once through
    the mesh with their start velocity (KinematicParcel::move, which also
    applies the forces and fills UTrans: both are overwritten), the DEM
    restarts each particle from its start, and the parcel is finally moved
    by the small difference between the DEM end position and its tracked
    position (particle::track with zero step fraction: the same cell or a
    neighbour).

\*---------------------------------------------------------------------------*/

#include "CapillaryForce.H"
#include "profiling.H"
#include "LiquidFrameDragForce.H"
#include "parcelAlpha.H"
#include "capillaryLaw.H"
#include "PstreamBuffers.H"
#include "processorPolyPatch.H"
#include <type_traits>
#include <unordered_set>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
const Foam::CapillaryForce<typename CloudType::kinematicCloudType>*
Foam::GranularCollision<CloudType>::findCapillaryForce() const
{
    const auto& forces = this->owner().forces();
    forAll(forces, fi)
    {
        const auto* capPtr =
            dynamic_cast
            <
                const CapillaryForce<typename CloudType::kinematicCloudType>*
            >(&forces[fi]);
        if (capPtr)
        {
            return capPtr;
        }
    }
    return nullptr;
}


template<class CloudType>
const Foam::LiquidFrameDragForce<typename CloudType::kinematicCloudType>*
Foam::GranularCollision<CloudType>::findFrameDrag() const
{
    const auto& forces = this->owner().forces();
    forAll(forces, fi)
    {
        const auto* dragPtr =
            dynamic_cast
            <
                const LiquidFrameDragForce
                <
                    typename CloudType::kinematicCloudType
                >*
            >(&forces[fi]);
        if (dragPtr)
        {
            return dragPtr;
        }
    }
    return nullptr;
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::exchangeStartStates
(
    const CloudType& cloud
) const
{
    // The states go as bytes: a member that owns memory (a List, a word)
    // would not survive that, so refuse to compile rather than send
    // garbage (OpenFOAM's vector is plain data but declares its copy
    // constructor, so std::is_trivially_copyable is false for it)
    static_assert
    (
        std::is_trivially_destructible<startState>::value
     && std::is_standard_layout<startState>::value,
        "startState is sent between processors as bytes: plain data only"
    );

    std::unordered_set<std::uint64_t> here;
    here.reserve(cloud.size());
    for (const parcelType& p : cloud)
    {
        here.insert(demParticles::key(p.origProc(), p.origId()));
    }

    // The parcels that left during tracking: few, and mostly to a
    // neighbour, but a fast one may pass a processor: tell every one
    DynamicList<std::uint64_t> keys;
    DynamicList<startState> states;
    for (const auto& ks : start_)
    {
        if (!here.count(ks.first))
        {
            keys.append(ks.first);
            states.append(ks.second);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }
        UOPstream str(proci, pBufs);
        str << keys.size();
        if (keys.size())
        {
            str.write
            (
                reinterpret_cast<const char*>(keys.cdata()),
                keys.size()*sizeof(std::uint64_t)
            );
            str.write
            (
                reinterpret_cast<const char*>(states.cdata()),
                states.size()*sizeof(startState)
            );
        }
    }
    pBufs.finishedSends();

    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }
        UIPstream str(proci, pBufs);
        label m = 0;
        str >> m;
        if (m)
        {
            List<std::uint64_t> k(m);
            List<startState> st(m);
            str.read(reinterpret_cast<char*>(k.data()), m*sizeof(k[0]));
            str.read(reinterpret_cast<char*>(st.data()), m*sizeof(st[0]));
            forAll(k, i)
            {
                if (here.count(k[i]))
                {
                    start_[k[i]] = st[i];
                }
            }
        }
    }
}


template<class CloudType>
Foam::List<typename CloudType::parcelType*>
Foam::GranularCollision<CloudType>::gather(CloudType& cloud)
{
    const label n = cloud.size();
    demParticles& d = dem_.particles();
    d.setOwn(n);
    d.J = Zero;
    d.K = Zero;
    dem_.walls().clearHistories();

    linearisedSurface& surface = dem_.surface();
    const auto* capPtr = findCapillaryForce();
    surface.setLaw
    (
        capPtr ? capPtr->sigma() : 0,
        capPtr ? capPtr->theta() : 0,
        capPtr && capPtr->coupled()
    );
    surface.setSize(n);

    // The drag in the liquid's frame, coupled: the liquid is a rigid body
    // integrated with the particles (demIntegrator), so its reference
    // velocity leaves the particles' frozen fluid force
    const auto* dragPtr = findFrameDrag();
    const bool body = dragPtr && cloud.solution().coupled();
    if (body && dragPtr->body().valid() && dem_.holdsRigidMotion())
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "Entry 'rigidMotion' = held in dictionary "
            << this->coeffDict().name() << " and liquidFrameDrag's frame"
            << " body exclude each other (the body takes the particles'"
            << " momentum): use frame fixed" << exit(FatalIOError);
    }
    dem_.setLiquidBody(body ? dragPtr->body() : liquidBody());

    List<parcelType*> parcels(n);
    index_.clear();
    index_.reserve(n);

    scalar dMax = 0;
    label nNew = 0;
    label i = 0;
    for (parcelType& p : cloud)
    {
        parcels[i] = &p;
        const scalar m = p.mass();
        const std::uint64_t k = demParticles::key(p.origProc(), p.origId());
        const auto it = start_.find(k);

        d.r[i] = 0.5*p.d();
        if (it != start_.end())
        {
            const startState& s = it->second;
            d.x[i] = s.x;
            d.v[i] = s.U;
            d.w[i] = dem_.rotates() ? p.omega() : Zero;

            // The fluid force at the start, linearised in v
            d.Ffluid[i] = s.Fexp;
            d.FcExp[i] = s.FcExp;
            d.spInvM[i] = s.Sp/m;

            if (dem_.bodyActive())
            {
                const vector FRef(s.Sp*dem_.body().velocity(s.x));
                d.Ffluid[i] -= FRef;
                d.FcExp[i] -= FRef;
            }

            d.F[i] = d.Ffluid[i] + s.f;
            d.T[i] = s.torque;

            surface.start(i, s.x, s.capDepth, s.capNormal, d.r[i]);
        }
        else
        {
            // Not seen by nSubCycles(): start where it is
            d.x[i] = p.position();
            d.v[i] = p.U();
            d.w[i] = dem_.rotates() ? p.omega() : Zero;
            d.Ffluid[i] = Zero;
            d.FcExp[i] = Zero;
            d.spInvM[i] = 0;
            d.F[i] = p.f();
            d.T[i] = p.torque();
            surface.start(i, d.x[i], GREAT, Zero, d.r[i]);
            ++nNew;
        }

        d.invM[i] = 1/m;
        d.invI[i] = 1/p.momentOfInertia();
        d.alpha[i] = parcelAlpha(p);
        if (coeffs_.wetnessImmersion() && it != start_.end())
        {
            // The particle's own immersion where the surface is near (the
            // depth is finite); farther away the cell's alpha is 0 or 1
            const scalar depth = it->second.capDepth;
            if (contactLaws::capillaryDepthKnown(depth))
            {
                d.alpha[i] = contactLaws::immersedFraction(d.r[i], depth);
            }
        }
        dMax = max(dMax, p.d());
        index_[k] = i;
        d.id[i] = k;
        ++i;
    }

    if (nNew)
    {
        WarningInFunction
            << nNew << " parcels had no start state (not present when"
            << " nSubCycles() was called): integrated from their tracked"
            << " position" << endl;
    }

    if (Pstream::parRun())
    {
        reduce(dMax, maxOp<scalar>());
    }
    rMaxAll_ = 0.5*dMax;
    dem_.setSkin(dMax);

    return parcels;
}


template<class CloudType>
Foam::DynamicList
<
    typename Foam::GranularCollision<CloudType>::leavingParcel
>
Foam::GranularCollision<CloudType>::writeBack
(
    const UList<parcelType*>& parcels,
    const scalar deltaT,
    label& nStopped,
    DynamicList<parcelType*>& escaped
)
{
    const demParticles& d = dem_.particles();
    const linearisedSurface& surface = dem_.surface();
    const polyBoundaryMesh& pbm = this->owner().pMesh().boundaryMesh();
    DynamicList<leavingParcel> leaving;

    forAll(parcels, i)
    {
        parcelType& p = *parcels[i];

        // The short move from the tracked to the DEM position; the step
        // fraction is left alone (fraction 0)
        bool atWall = false;
        const vector delta(d.x[i] - p.position());
        if (magSqr(delta) > 0)
        {
            const scalar f = p.track(delta, 0);
            if (p.onBoundaryFace() && f > 0)
            {
                if (isA<processorPolyPatch>(pbm[p.patch()]))
                {
                    // Finishes the move on the neighbour (transferParcels)
                    leaving.append
                    (
                        leavingParcel
                        {
                            i, &p, f*delta, d.J[i], d.K[i],
                            1 - exp(-d.spInvM[i]*deltaT)
                        }
                    );
                }
                else
                {
                    atWall = true;
                }
            }
        }

        const scalar m = 1/d.invM[i];

        // f: the contact part of the last force (without the fluid's)
        const vector Fc(d.F[i] - d.Ffluid[i] - surface.change(i));

        // CollidingParcel::move adds half a fluid step of f/m and torque
        // after collide(): offset it so that the parcel ends with the DEM
        // velocity and angular momentum exactly
        p.f() = Fc;
        p.torque() = d.T[i];
        p.U() = d.v[i] - (0.5*deltaT/m)*Fc;
        p.angularMomentum() = d.w[i]/d.invI[i] - 0.5*deltaT*d.T[i];

        // Drop all old records (two updates: the first clears the
        // accessed flags, the second deletes everything)
        p.collisionRecords().update();
        p.collisionRecords().update();

        // Held at the face with its velocity into the wall, it would sit
        // there while the DEM moves it on beyond the wall: the partners
        // that follow it overlap it without a contact force
        if (atWall && !hitWall(p, deltaT, escaped))
        {
            ++nStopped;
        }
    }

    return leaving;
}


template<class CloudType>
bool Foam::GranularCollision<CloudType>::hitWall
(
    parcelType& p,
    const scalar deltaT,
    DynamicList<parcelType*>& escaped
)
{
    CloudType& cloud = this->owner();
    const polyPatch& pp = cloud.pMesh().boundaryMesh()[p.patch()];

    // p.U() is the DEM velocity less CollidingParcel::move's half step of
    // f/m (writeBack): the model sees the DEM velocity
    const vector halfStep((0.5*deltaT/p.mass())*p.f());
    p.U() += halfStep;
    bool keep = true;
    const bool handled = cloud.patchInteraction().correct(p, pp, keep);
    if (!keep)
    {
        escaped.append(&p);
    }
    else
    {
        p.U() -= halfStep;
    }
    return handled;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::GranularCollision<CloudType>::nSubCycles() const
{
    addProfiling(start, "sprayGranule::granularCollision::startStates");
    CloudType& cloud = const_cast<CloudType&>(this->owner());

    start_.clear();
    start_.reserve(cloud.size());

    // What injection put into UTrans: collide() replaces only the share
    // of the tracking step
    UTrans0_ = cloud.UTrans().field();

    // The carrier at each parcel (the ParticleForces' caches are valid:
    // KinematicCloud::preEvolve has run)
    typename parcelType::trackingData td(cloud);
    const scalar deltaT = cloud.db().time().deltaTValue();

    // The capillary force's surface at the start, which the sub-steps
    // move the force against (linearisedSurface)
    const auto* capPtr = findCapillaryForce();

    for (parcelType& p : cloud)
    {
        p.setCellValues(cloud, td);
        const scalar m = p.mass();
        const scalar Re = p.Re(td);
        const forceSuSp Fcp =
            cloud.forces().calcCoupled(p, td, deltaT, m, Re, td.muc());
        const forceSuSp Fncp =
            cloud.forces().calcNonCoupled(p, td, deltaT, m, Re, td.muc());

        // As KinematicParcel::calcVelocity: the non-coupled Sp is ignored
        const vector FcExp(Fcp.Su() + Fcp.Sp()*td.Uc());

        // The same depth and normal its calcCoupled used for the force in
        // FcExp
        vector capN(Zero);
        const scalar capD = capPtr ? capPtr->depth(p, capN) : GREAT;

        start_[demParticles::key(p.origProc(), p.origId())] =
            startState
            {
                p.position(), p.U(), p.f(), p.torque(),
                FcExp + Fncp.Su(), FcExp, Fcp.Sp(), capD, capN
            };

        // The leapfrog half-steps of CollidingParcel::move must not act:
        // the DEM integrates the contact forces itself (a tracking step at
        // the velocity they would give can run into the walls)
        p.f() = Zero;
        p.torque() = Zero;
    }

    return 1;
}


// ************************************************************************* //
