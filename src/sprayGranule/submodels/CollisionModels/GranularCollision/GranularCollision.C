/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "GranularCollision.H"
#include "cloudExtremes.H"
#include "parcelAlpha.H"
#include "checkedRead.H"
#include "wallPolyPatch.H"
#include "boundBox.H"
#include "processorPolyPatch.H"
#include "PstreamBuffers.H"
#include "IDLList.H"
#include "CapillaryForce.H"
#include "capillaryForce.H"
#include <chrono>
#include <ctime>
#include <type_traits>
#include <unordered_set>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::vectorField&
Foam::GranularCollision<CloudType>::uTransMoment() const
{
    typedef DimensionedField<vector, volMesh> momentField;
    const fvMesh& mesh = this->owner().mesh();
    const word name(this->owner().name() + ":UTransMoment");
    momentField* ptr = mesh.template getObjectPtr<momentField>(name);
    if (!ptr)
    {
        ptr = new momentField
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedVector(dimMass*dimArea/dimTime, Zero)
        );
        ptr->store();
    }
    return ptr->field();
}


template<class CloudType>
const Foam::CapillaryForce<typename CloudType::kinematicCloudType>*
Foam::GranularCollision<CloudType>::findCapillaryForce() const
{
    capSigma_ = 0;
    capTheta_ = 0;
    capCoupled_ = 0;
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
            capSigma_ = capPtr->sigma();
            capTheta_ = capPtr->theta();
            capCoupled_ = capPtr->coupled() ? 1 : 0;
            return capPtr;
        }
    }
    return nullptr;
}


template<class CloudType>
inline Foam::vector
Foam::GranularCollision<CloudType>::capillaryChange(const label i) const
{
    // The surface is a plane through the start's depth along the start's
    // normal: the force is then a function of the position alone (a
    // potential force) within the fluid step. Held at its start value it
    // would lag the particle's motion by up to a fluid step, which feeds
    // energy into the capillary oscillation (a delayed restoring force
    // acts as a negative damping k dt, with k = 2 pi sigma)
    if (mag(capD0_[i]) >= 0.5*GREAT)
    {
        return Zero;
    }
    const scalar d = capD0_[i] + (capN_[i] & (x_[i] - capX0_[i]));
    return
        (
            contactLaws::capillaryForceMag(r_[i], capSigma_, capTheta_, d)
          - capF0_[i]
        )*capN_[i];
}


template<class CloudType>
inline Foam::vector Foam::GranularCollision<CloudType>::pairNormal
(
    const label I,
    const label J
) const
{
    const vector d(x_[I] - x_[J]);
    return d/(mag(d) + VSMALL);
}


template<class CloudType>
inline Foam::vector Foam::GranularCollision<CloudType>::encodeRecord
(
    const pairHistory& hist,
    const vector& nIJ
) const
{
    return
        coeffs_.cohesionAreaMaximum()
      ? vector(hist.xi + hist.hMax*nIJ)
      : hist.xi;
}


template<class CloudType>
inline typename Foam::GranularCollision<CloudType>::pairHistory
Foam::GranularCollision<CloudType>::decodeRecord
(
    const vector& rec,
    const vector& nIJ
) const
{
    if (!coeffs_.cohesionAreaMaximum())
    {
        return pairHistory(rec, 0);
    }
    const scalar hMax = rec & nIJ;
    return pairHistory(rec - hMax*nIJ, max(hMax, scalar(0)));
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
        here.insert(key(p.origProc(), p.origId()));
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
void Foam::GranularCollision<CloudType>::selectHalos()
{
    const label n = nOwn_;
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    // The halo indices change: keep the histories of the current own-halo
    // pairs by identity (with I = the own particle)
    for (label i = 0; i + 1 < haloFirst_.size(); ++i)
    {
        for (label k = haloFirst_[i]; k < haloFirst_[i+1]; ++k)
        {
            if (haloXi_[k].held())
            {
                const label j = haloNbr_[k];
                pendingHaloXi_[haloPair{i, id_[j]}] =
                    id_[j] < id_[i] ? -haloXi_[k] : haloXi_[k];
            }
        }
    }
    haloFirst_.clear();
    haloNbr_.clear();
    haloXi_.clear();

    // The boxes of every processor's own DEM positions (not of its mesh:
    // within a fluid step particles leave their processor's cells)
    List<boundBox> bbs(nProcs, boundBox::invertedBox);
    for (label i = 0; i < n; ++i)
    {
        bbs[me].add(x_[i]);
    }
    Pstream::gatherList(bbs);
    Pstream::scatterList(bbs);

    haloSend_.setSize(nProcs);
    haloRecvStart_.setSize(nProcs);
    haloRecvSize_.setSize(nProcs);
    haloSendBuf_.setSize(nProcs);
    haloRecvBuf_.setSize(nProcs);
    haloRecvStart_ = 0;
    haloRecvSize_ = 0;

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        haloSend_[proci].clear();
        if (proci == me)
        {
            continue;
        }

        const boundBox& bb = bbs[proci];
        if (bb.valid())
        {
            for (label i = 0; i < n; ++i)
            {
                // Distance to the box; a partner of i there is at least
                // that far, and a pair of the list closer than
                // r_i + r_j + skin
                const vector dMin(bb.min() - x_[i]);
                const vector dMax(x_[i] - bb.max());
                const vector d
                (
                    max(scalar(0), max(dMin.x(), dMax.x())),
                    max(scalar(0), max(dMin.y(), dMax.y())),
                    max(scalar(0), max(dMin.z(), dMax.z()))
                );
                const scalar cut = r_[i] + rMaxAll_ + skin_;
                if (magSqr(d) < cut*cut)
                {
                    haloSend_[proci].append(i);
                }
            }
        }

        const DynamicList<label>& send = haloSend_[proci];
        List<haloParticle> buf(send.size());
        forAll(send, k)
        {
            const label i = send[k];
            buf[k] =
                haloParticle
                {
                    id_[i], x_[i], v_[i], w_[i],
                    r_[i], invM_[i], invI_[i], alpha_[i]
                };
        }
        // The rebuild flag, then x, v, w of each halo (updateHalos)
        haloSendBuf_[proci].setSize(3*send.size() + 1);

        UOPstream str(proci, pBufs);
        str << buf.size();
        if (buf.size())
        {
            str.write
            (
                reinterpret_cast<const char*>(buf.cdata()),
                buf.size()*sizeof(haloParticle)
            );
        }
    }
    pBufs.finishedSends();

    x_.setSize(n);
    v_.setSize(n);
    w_.setSize(n);
    r_.setSize(n);
    invM_.setSize(n);
    invI_.setSize(n);
    alpha_.setSize(n);
    id_.setSize(n);

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        UIPstream str(proci, pBufs);
        label m = 0;
        str >> m;
        haloRecvStart_[proci] = x_.size();
        haloRecvSize_[proci] = m;
        haloRecvBuf_[proci].setSize(3*m + 1);
        if (m)
        {
            List<haloParticle> buf(m);
            str.read
            (
                reinterpret_cast<char*>(buf.data()),
                buf.size()*sizeof(haloParticle)
            );
            for (const haloParticle& h : buf)
            {
                id_.append(h.id);
                x_.append(h.x);
                v_.append(h.v);
                w_.append(h.w);
                r_.append(h.r);
                invM_.append(h.invM);
                invI_.append(h.invI);
                alpha_.append(h.alpha);
            }
        }
    }
}


template<class CloudType>
bool Foam::GranularCollision<CloudType>::updateHalos(const bool rebuild)
{
    // The sizes are known from the last selection: raw non-blocking
    // messages, no size exchange. Every processor sends to every other
    // one (an empty halo still carries the flag), so the one exchange is
    // also the reduction of the rebuild flags: one synchronisation per
    // sub-step (the processors are few here)
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label start = UPstream::nRequests();

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci != me)
        {
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking,
                proci,
                reinterpret_cast<char*>(haloRecvBuf_[proci].data()),
                haloRecvBuf_[proci].byteSize()
            );
        }
    }

    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        const DynamicList<label>& send = haloSend_[proci];
        List<vector>& buf = haloSendBuf_[proci];
        buf[0] = vector(rebuild ? 1 : 0, 0, 0);
        forAll(send, k)
        {
            const label i = send[k];
            buf[3*k + 1] = x_[i];
            buf[3*k + 2] = v_[i];
            buf[3*k + 3] = w_[i];
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking,
            proci,
            reinterpret_cast<const char*>(buf.cdata()),
            buf.byteSize()
        );
    }

    UPstream::waitRequests(start);

    bool any = rebuild;
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        const List<vector>& buf = haloRecvBuf_[proci];
        any = any || buf[0].x() > 0.5;
        const label j0 = haloRecvStart_[proci];
        for (label k = 0; k < haloRecvSize_[proci]; ++k)
        {
            x_[j0 + k] = buf[3*k + 1];
            v_[j0 + k] = buf[3*k + 2];
            w_[j0 + k] = buf[3*k + 3];
        }
    }

    return any;
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::transferParcels
(
    DynamicList<parcelType*>& parcels,
    DynamicList<vector>& remaining,
    DynamicList<vector>& J,
    DynamicList<scalar>& dragF,
    const bool coupled,
    const bool dragShares,
    label& nStopped
)
{
    // As Cloud::move's transfer, for the short move to the DEM position.
    // The coupled impulse J and the drag share f (dragShares: the engine's
    // conservative drag) travel with the parcel and are deposited where its
    // move ends, so that the carrier's implicit coefficient and the share
    // the parcel gets back after the fluid solve (correctDragVelocities)
    // meet in the same cell on the same processor
    CloudType& cloud = this->owner();
    const polyMesh& mesh = cloud.pMesh();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const labelList& procPatches = mesh.globalData().processorPatches();
    const labelList& procPatchNeighbours =
        mesh.globalData().processorPatchNeighbours();
    const label nProcs = Pstream::nProcs();

    typename parcelType::trackingData td(cloud);
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    vectorField& moment = uTransMoment();
    const vectorField& Cc = cloud.mesh().C().primitiveField();

    while (true)
    {
        List<IDLList<parcelType>> sendParcels(nProcs);
        List<DynamicList<label>> sendPatch(nProcs);
        List<DynamicList<vector>> sendRemaining(nProcs);
        List<DynamicList<vector>> sendJ(nProcs);
        List<DynamicList<scalar>> sendF(nProcs);

        forAll(parcels, k)
        {
            parcelType& p = *parcels[k];
            const label patchi = p.patch();
            const label proci =
                refCast<const processorPolyPatch>(pbm[patchi]).neighbProcNo();

            sendPatch[proci].append(procPatchNeighbours[patchi]);
            sendRemaining[proci].append(remaining[k]);
            sendJ[proci].append(J[k]);
            sendF[proci].append(dragF[k]);
            p.prepareForParallelTransfer();
            sendParcels[proci].append(cloud.remove(&p));
        }
        parcels.clear();
        remaining.clear();
        J.clear();
        dragF.clear();

        pBufs.clear();
        forAll(sendParcels, proci)
        {
            if (sendParcels[proci].size())
            {
                UOPstream str(proci, pBufs);
                str << sendPatch[proci] << sendRemaining[proci]
                    << sendJ[proci] << sendF[proci] << sendParcels[proci];
            }
        }

        labelList allNTrans(nProcs);
        pBufs.finishedSends(allNTrans);

        bool transferred = false;
        for (const label nb : allNTrans)
        {
            if (nb)
            {
                transferred = true;
                break;
            }
        }
        reduce(transferred, orOp<bool>());
        if (!transferred)
        {
            break;
        }

        forAll(allNTrans, proci)
        {
            if (!allNTrans[proci])
            {
                continue;
            }
            UIPstream str(proci, pBufs);
            const labelList patchIndex(str);
            const List<vector> rem(str);
            const List<vector> Jr(str);
            const List<scalar> Fr(str);
            IDLList<parcelType> newParcels
            (
                str,
                typename parcelType::iNew(mesh)
            );

            label k = 0;
            for (parcelType& newp : newParcels)
            {
                newp.correctAfterParallelTransfer
                (
                    procPatches[patchIndex[k]],
                    td
                );
                parcelType* pPtr = newParcels.remove(&newp);
                cloud.addParticle(pPtr);

                const scalar f = pPtr->track(rem[k], 0);
                if
                (
                    pPtr->onBoundaryFace()
                 && isA<processorPolyPatch>(pbm[pPtr->patch()])
                 && f > 0
                )
                {
                    parcels.append(pPtr);
                    remaining.append(f*rem[k]);
                    J.append(Jr[k]);
                    dragF.append(Fr[k]);
                }
                else
                {
                    if (pPtr->onBoundaryFace() && f > 0)
                    {
                        ++nStopped;
                    }
                    if (coupled)
                    {
                        const label celli = pPtr->cell();
                        cloud.UTrans()[celli] -= pPtr->nParticle()*Jr[k];
                        moment[celli] -=
                            (pPtr->position() - Cc[celli])
                          ^ (pPtr->nParticle()*Jr[k]);
                    }
                    if (dragShares)
                    {
                        cloud.UCoeff()[pPtr->cell()] +=
                            pPtr->nParticle()*Fr[k]*pPtr->mass();
                        dragShare_[key(pPtr->origProc(), pPtr->origId())] =
                            Fr[k];
                    }
                }
                ++k;
            }
        }
    }
}


template<class CloudType>
inline bool Foam::GranularCollision<CloudType>::pairContact
(
    const label I,
    const label J,
    contactLaws::contactParameters& par,
    const scalar dt,
    pairHistory& hist,
    scalar& vn2Max,
    contactLaws::contactGeometry& g,
    contactLaws::contactForce& cf
) const
{
    const scalar rSum = r_[I] + r_[J];

    // Cheap reject before the full geometry
    const vector dx(x_[I] - x_[J]);
    const scalar d2 = magSqr(dx);
    if (d2 >= rSum*rSum)
    {
        // The law clears the history of a pair apart
        hist = pairHistory();

        if (adaptive_)
        {
            // Approach speed of a near pair, squared, no root
            const scalar dv = (v_[I] - v_[J]) & dx;
            if (dv < 0)
            {
                vn2Max = max(vn2Max, dv*dv/d2);
            }
        }
        return false;
    }

    g = contactLaws::makeContactGeometry
    (
        x_[I], x_[J], r_[I], r_[J], v_[I], v_[J], w_[I], w_[J]
    );

    // The cohesion depends on the pair's alpha (eqs. 15-16, the same pure
    // function as granularContactCoeffs::parameters)
    par.omega = contactLaws::effectiveCohesion
    (
        alpha_[I], alpha_[J], coeffs_.omegaWet(), coeffs_.omegaDry()
    );

    cf = contactLaws::granularContact(g, par, dt, hist.xi, hist.hMax);

    return true;
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::setWalls(const dictionary& dict)
{
    const word walls(dict.lookupOrDefault<word>("walls", "none"));

    if (walls == "none")
    {
        return;
    }
    if (walls != "planes")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'walls' = " << walls << " in dictionary " << dict.name()
            << " is not known." << nl
            << "    Required: walls none | planes" << exit(FatalIOError);
    }

    wallCoeffsPtr_.reset
    (
        new granularContactCoeffs
        (
            dict.found("wallCoeffs") ? dict.subDict("wallCoeffs") : dict
        )
    );

    const polyBoundaryMesh& pbm = this->owner().mesh().boundaryMesh();

    // The mesh's bounds are those of the whole domain (reduced): the same
    // tolerance on every processor
    const scalar tol = 1e-9*this->owner().mesh().bounds().mag();

    // Every distinct (normal, offset) of the wall faces is one plane, so a
    // box with all walls in one patch gives its six planes. Infinite planes
    // are exact for a convex domain of flat walls only; a curved wall would
    // give one plane per face and is refused.
    const label maxPlanes = 64;

    // Planes of this processor's wall faces, then of all processors in
    // processor order (a processor need not hold a face of every wall)
    DynamicList<point> planePoint;
    DynamicList<vector> planeNormal;
    DynamicList<word> planePatch;

    auto addPlane = [&](const point& cf, const vector& nf, const word& name)
    {
        forAll(wallNormal_, wi)
        {
            if
            (
                (nf & wallNormal_[wi]) > 1 - 1e-8
             && mag((cf - wallPoint_[wi]) & wallNormal_[wi]) < tol
            )
            {
                return false;
            }
        }
        wallPoint_.append(cf);
        wallNormal_.append(nf);
        planePatch.append(name);

        if (wallNormal_.size() > maxPlanes)
        {
            FatalIOErrorInFunction(dict)
                << "walls planes: the wall patches have more than "
                << maxPlanes << " distinct planes (patch " << name
                << " is curved?)." << nl
                << "    The engine treats walls as infinite planes of a"
                << " convex domain: use walls none, or pairCollision"
                << " with a wall model." << exit(FatalIOError);
        }
        return true;
    };

    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];

        if (!isA<wallPolyPatch>(pp))
        {
            continue;
        }

        forAll(pp, facei)
        {
            // Boundary normals point out of the domain; the plane's points
            // into it, so that a positive distance is inside
            const vector nf
            (
                -pp.faceAreas()[facei]/mag(pp.faceAreas()[facei])
            );
            const point& cf = pp.faceCentres()[facei];

            addPlane(cf, nf, pp.name());
        }
    }

    if (Pstream::parRun())
    {
        List<List<point>> allPoint(Pstream::nProcs());
        List<List<vector>> allNormal(Pstream::nProcs());
        List<wordList> allPatch(Pstream::nProcs());
        allPoint[Pstream::myProcNo()] = wallPoint_;
        allNormal[Pstream::myProcNo()] = wallNormal_;
        allPatch[Pstream::myProcNo()] = planePatch;
        Pstream::gatherList(allPoint);
        Pstream::scatterList(allPoint);
        Pstream::gatherList(allNormal);
        Pstream::scatterList(allNormal);
        Pstream::gatherList(allPatch);
        Pstream::scatterList(allPatch);

        wallPoint_.clear();
        wallNormal_.clear();
        planePatch.clear();
        forAll(allPoint, proci)
        {
            forAll(allPoint[proci], k)
            {
                addPlane
                (
                    allPoint[proci][k],
                    allNormal[proci][k],
                    allPatch[proci][k]
                );
            }
        }
    }

    forAll(wallNormal_, wi)
    {
        Info<< typeName << ": wall plane of patch " << planePatch[wi]
            << " through " << wallPoint_[wi] << ", normal "
            << wallNormal_[wi] << endl;
    }
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::buildList()
{
    // Own particles 0 .. n-1, halos n .. nTot-1 (selectHalos)
    const label n = nOwn_;
    const label nTot = x_.size();

    // Histories of the touching pairs of the old list (indices are stable
    // within a fluid step), and those waiting from the parcels' records
    std::unordered_map<std::uint64_t, pairHistory> oldXi;
    oldXi.swap(pendingXi_);
    for (label i = 0; i + 1 < first_.size(); ++i)
    {
        for (label k = first_[i]; k < first_[i+1]; ++k)
        {
            if (xi_[k].held())
            {
                oldXi[pairKey(i, nbr_[k])] = xi_[k];
            }
        }
    }

    // Those of the own-halo pairs, by identity (selectHalos keeps them)
    haloXiMap oldHaloXi;
    oldHaloXi.swap(pendingHaloXi_);

    first_.setSize(n + 1);
    first_[0] = 0;
    nbr_.clear();
    xi_.clear();
    haloFirst_.setSize(n + 1);
    haloFirst_[0] = 0;
    haloNbr_.clear();
    haloXi_.clear();
    xBuild_ = x_;
    ++nBuilds_;

    const label nW = wallPoint_.size();
    wallCand_.clear();
    for (label i = 0; i < n; ++i)
    {
        for (label wi = 0; wi < nW; ++wi)
        {
            if (((x_[i] - wallPoint_[wi]) & wallNormal_[wi]) < r_[i] + skin_)
            {
                wallCand_.append(i*nW + wi);
            }
        }
    }

    if (n == 0)
    {
        return;
    }

    scalar rMax = 0;
    boundBox bb(x_[0], x_[0]);
    for (label i = 0; i < nTot; ++i)
    {
        rMax = max(rMax, r_[i]);
        bb.add(x_[i]);
    }

    // Bins no smaller than the interaction range, and not more of them
    // than a few per particle (keeps sparse clouds cheap)
    const scalar range = 2*rMax + skin_;
    const vector span(bb.span());
    label nb[3];
    for (direction d = 0; d < 3; ++d)
    {
        nb[d] = max(label(1), label(span[d]/range));
    }
    while (scalar(nb[0])*nb[1]*nb[2] > 8.0*nTot + 27)
    {
        for (direction d = 0; d < 3; ++d)
        {
            nb[d] = max(label(1), nb[d]/2);
        }
    }
    const vector binSize
    (
        span.x()/nb[0] + VSMALL,
        span.y()/nb[1] + VSMALL,
        span.z()/nb[2] + VSMALL
    );

    auto binIndex = [&](const vector& x, label b[3])
    {
        const vector rel(x - bb.min());
        b[0] = min(nb[0] - 1, max(label(0), label(rel.x()/binSize.x())));
        b[1] = min(nb[1] - 1, max(label(0), label(rel.y()/binSize.y())));
        b[2] = min(nb[2] - 1, max(label(0), label(rel.z()/binSize.z())));
    };

    binHead_.setSize(nb[0]*nb[1]*nb[2]);
    binHead_ = -1;
    binNext_.setSize(nTot);
    for (label i = nTot - 1; i >= 0; --i)
    {
        label b[3];
        binIndex(x_[i], b);
        const label bi = b[0] + nb[0]*(b[1] + nb[1]*b[2]);
        binNext_[i] = binHead_[bi];
        binHead_[bi] = i;
    }

    for (label i = 0; i < n; ++i)
    {
        label b[3];
        binIndex(x_[i], b);

        for (label bz = max(0, b[2] - 1); bz <= min(nb[2] - 1, b[2] + 1); ++bz)
        {
            for
            (
                label by = max(0, b[1] - 1);
                by <= min(nb[1] - 1, b[1] + 1);
                ++by
            )
            {
                for
                (
                    label bx = max(0, b[0] - 1);
                    bx <= min(nb[0] - 1, b[0] + 1);
                    ++bx
                )
                {
                    const label bi = bx + nb[0]*(by + nb[1]*bz);
                    for (label j = binHead_[bi]; j >= 0; j = binNext_[j])
                    {
                        if (j <= i)
                        {
                            continue;
                        }
                        const scalar cut = r_[i] + r_[j] + skin_;
                        if (magSqr(x_[i] - x_[j]) >= cut*cut)
                        {
                            continue;
                        }
                        if (j < n)
                        {
                            nbr_.append(j);
                            const auto it = oldXi.find(pairKey(i, j));
                            xi_.append
                            (
                                it == oldXi.end() ? pairHistory() : it->second
                            );
                        }
                        else
                        {
                            // Stored in the evaluation order: I = the
                            // smaller identity
                            haloNbr_.append(j);
                            const auto it = oldHaloXi.find(haloPair{i, id_[j]});
                            pairHistory xi;
                            if (it != oldHaloXi.end())
                            {
                                // A record from the parcel: decoded now that
                                // the halo's (start) position is known
                                xi =
                                    it->second.hMax < 0
                                  ? decodeRecord
                                    (
                                        it->second.xi, pairNormal(i, j)
                                    )
                                  : it->second;
                            }
                            haloXi_.append(id_[j] < id_[i] ? -xi : xi);
                        }
                    }
                }
            }
        }
        first_[i+1] = nbr_.size();
        haloFirst_[i+1] = haloNbr_.size();
    }
}


template<class CloudType>
Foam::label Foam::GranularCollision<CloudType>::evaluateForces
(
    const scalar dt,
    const bool note
)
{
    const label n = nOwn_;
    const label nW = wallPoint_.size();
    label nContacts = 0;
    scalar vn2Max = 0;

    // F_ and T_ hold the fluid force and zero on entry (set by the caller
    // in its drift loop, which saves a pass over the arrays)

    // The law's coefficients without the cohesion, which depends on the
    // pair's alpha (set in pairContact)
    contactLaws::contactParameters par = coeffs_.parameters(0, 0);
    contactLaws::contactGeometry g;
    contactLaws::contactForce cf;

    for (label i = 0; i < n; ++i)
    {
        vector FI(Zero);
        vector TI(Zero);

        for (label k = first_[i]; k < first_[i+1]; ++k)
        {
            const label j = nbr_[k];

            if (!pairContact(i, j, par, dt, xi_[k], vn2Max, g, cf))
            {
                continue;
            }

            if (g.h > 0)
            {
                ++nContacts;
                vn2Max = max(vn2Max, sqr(g.vRel & g.n));

                if (note)
                {
                    coeffs_.noteContact(g, 1/(invM_[i] + invM_[j]));
                }
            }

            const vector Fij(cf.total());
            FI += Fij;
            F_[j] -= Fij;

            // Both contact arms point from the centre to the contact plane
            TI += (-g.rI*g.n) ^ cf.Ft;
            T_[j] += (-g.rJ*g.n) ^ cf.Ft;
        }

        // The halo partners: the force on the own particle only. Both
        // processors evaluate the pair in the same order from the same
        // numbers, so the reaction on the other side is exactly opposite
        // and both histories stay equal
        for (label k = haloFirst_[i]; k < haloFirst_[i+1]; ++k)
        {
            const label j = haloNbr_[k];
            const bool swap = id_[j] < id_[i];

            if
            (
                !pairContact
                (
                    swap ? j : i, swap ? i : j, par, dt, haloXi_[k], vn2Max,
                    g, cf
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

                if (note)
                {
                    coeffs_.noteContact(g, 1/(invM_[i] + invM_[j]));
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

        F_[i] += FI;
        T_[i] += TI;
    }

    if (nW)
    {
        const granularContactCoeffs& wc = wallCoeffsPtr_();

        for (const label iw : wallCand_)
        {
            const label i = iw/nW;
            const label wi = iw - i*nW;
            vector& xi = wallXi_[iw];
            const scalar d = (x_[i] - wallPoint_[wi]) & wallNormal_[wi];

            if (d >= r_[i])
            {
                xi = Zero;
                continue;
            }

            const contactLaws::contactGeometry g =
                contactLaws::makeWallContactGeometry
                (
                    x_[i],
                    x_[i] - d*wallNormal_[wi],
                    r_[i],
                    v_[i],
                    w_[i],
                    Zero
                );

            const contactLaws::contactForce cf =
                contactLaws::granularContact
                (
                    g,
                    wc.parameters(alpha_[i], alpha_[i]),
                    dt,
                    xi
                );

            F_[i] += cf.total();
            T_[i] += (-r_[i]*g.n) ^ cf.Ft;
            vn2Max = max(vn2Max, sqr(g.vRel & g.n));

            if (note)
            {
                wc.noteContact(g, 1/invM_[i]);
            }
        }
    }

    vnMax_ = sqrt(vn2Max);

    return nContacts;
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::noteInitialOverlaps() const
{
    // As granularContact on its first step: a packing that starts
    // compressed has stored energy but no speed yet
    // (the pairs with own partners, then those with halos)
    auto note = [this](const label i, const label j)
    {
        const contactLaws::contactGeometry g =
            contactLaws::makeContactGeometry
            (
                x_[i], x_[j], r_[i], r_[j], Zero, Zero, Zero, Zero
            );
        if (g.h > 0)
        {
            coeffs_.noteContact(g, 1/(invM_[i] + invM_[j]));
        }
    };

    for (label i = 0; i + 1 < first_.size(); ++i)
    {
        for (label k = first_[i]; k < first_[i+1]; ++k)
        {
            note(i, nbr_[k]);
        }
        for (label k = haloFirst_[i]; k < haloFirst_[i+1]; ++k)
        {
            note(i, haloNbr_[k]);
        }
    }
}


template<class CloudType>
Foam::label Foam::GranularCollision<CloudType>::nSubSteps
(
    const scalar deltaT
) const
{
    // The same choice as granularContact and granularWall (smallest pair,
    // largest surface speed, stored elastic energy), so both paths use the
    // same collision step
    label n = coeffs_.nSubCycles(typeName, this->owner(), false);

    if (wallCoeffsPtr_.valid() && wallPoint_.size())
    {
        n = max
        (
            n,
            wallCoeffsPtr_->nSubCycles
            (
                typeName + "(walls)", this->owner(), true
            )
        );
    }

    return min(max(n, minSubSteps_), maxSubSteps_);
}


template<class CloudType>
Foam::scalar Foam::GranularCollision<CloudType>::adaptiveStep
(
    const scalar deltaT,
    const scalar mStar,
    const scalar rBar,
    const scalar tRayleigh
) const
{
    // A pair at rest in the cohesive well still oscillates at the speed it
    // gains falling into it
    const scalar v = max(vnMax_, coeffs_.cohesiveSpeed(mStar, rBar));

    scalar h = rayleighFraction_*tRayleigh;
    if (v > VSMALL)
    {
        h = min
        (
            h,
            contactLaws::hertzContactTime(mStar, rBar, coeffs_.Ebar(), v)
           /coeffs_.collisionResolutionSteps()
        );
    }

    return min(max(h, deltaT/maxSubSteps_), deltaT/minSubSteps_);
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
    wallCoeffsPtr_(),
    skin_
    (
        sprayGranule::readScalarInRangeOrDefault
        (
            this->coeffDict(), "skin", -1, 0, false, GREAT, true,
            "skin > 0 (Verlet skin [m])"
        )
    ),
    minSubSteps_
    (
        sprayGranule::readLabelInRangeOrDefault
        (
            this->coeffDict(), "minSubSteps", 1, 1, labelMax,
            "whole number minSubSteps >= 1"
        )
    ),
    maxSubSteps_
    (
        sprayGranule::readLabelInRangeOrDefault
        (
            this->coeffDict(), "maxSubSteps", 1000000, 1, labelMax,
            "whole number maxSubSteps >= 1"
        )
    ),
    adaptive_
    (
        sprayGranule::readBoolOrDefault
        (
            this->coeffDict(), "adaptiveSubSteps", false
        )
    ),
    rayleighFraction_
    (
        sprayGranule::readScalarInRangeOrDefault
        (
            this->coeffDict(), "rayleighFraction", 0.2, 0, false, 1, true,
            "0 < rayleighFraction <= 1 (largest step / Rayleigh time)"
        )
    ),
    vnMax_(0),
    started_(false),
    dragConservative_
    (
        sprayGranule::readChoiceOrDefault
        (
            this->coeffDict(), "dragCoupling", {"conservative", "stock"},
            "conservative"
        ) == "conservative"
    ),
    capillaryLinear_
    (
        sprayGranule::readChoiceOrDefault
        (
            this->coeffDict(), "capillaryUpdate", {"linear", "frozen"},
            "linear"
        ) == "linear"
    ),
    capSigma_(0),
    capTheta_(0),
    capCoupled_(0),
    nOwn_(0),
    rMaxAll_(0),
    nBuilds_(0),
    nSubSteps_(0),
    nParticleSteps_(0),
    demTime_(0),
    demCpuTime_(0)
{
    if (maxSubSteps_ < minSubSteps_)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "maxSubSteps = " << maxSubSteps_ << " < minSubSteps = "
            << minSubSteps_ << " in dictionary "
            << this->coeffDict().name() << exit(FatalIOError);
    }

    setWalls(this->coeffDict());

    Info<< typeName << ": cohesion (eq. 9) on "
        << (
               coeffs_.cohesionAreaMaximum()
             ? "the largest intersection each contact has had"
               " (cohesionArea maximum)"
             : "the present intersection (cohesionArea current)"
           )
        << "; capillary force in the sub-steps "
        << (capillaryLinear_ ? "linear" : "frozen")
        << ", drag share " << (dragConservative_ ? "conservative" : "stock")
        << endl;
}


template<class CloudType>
Foam::GranularCollision<CloudType>::GranularCollision
(
    const GranularCollision<CloudType>& cm
)
:
    CollisionModel<CloudType>(cm),
    coeffs_(cm.coeffs_),
    wallCoeffsPtr_
    (
        cm.wallCoeffsPtr_.valid()
      ? new granularContactCoeffs(cm.wallCoeffsPtr_())
      : nullptr
    ),
    skin_(cm.skin_),
    minSubSteps_(cm.minSubSteps_),
    maxSubSteps_(cm.maxSubSteps_),
    adaptive_(cm.adaptive_),
    rayleighFraction_(cm.rayleighFraction_),
    vnMax_(cm.vnMax_),
    started_(cm.started_),
    dragConservative_(cm.dragConservative_),
    capillaryLinear_(cm.capillaryLinear_),
    capSigma_(cm.capSigma_),
    capTheta_(cm.capTheta_),
    capCoupled_(cm.capCoupled_),
    wallPoint_(cm.wallPoint_),
    wallNormal_(cm.wallNormal_),
    nOwn_(0),
    rMaxAll_(0),
    nBuilds_(0),
    nSubSteps_(0),
    nParticleSteps_(0),
    demTime_(0),
    demCpuTime_(0)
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
            << " particle-steps/s; " << nBuilds_ << " list builds" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::GranularCollision<CloudType>::nSubCycles() const
{
    // CollidingCloud::motion calls this once per fluid step before it
    // tracks: the only point at which the start state can be taken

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

    // The capillary force's surface is recorded only when the sub-steps
    // move the force with the particle (capillaryUpdate linear)
    const auto* capForcePtr = findCapillaryForce();
    const auto* capPtr = capillaryLinear_ ? capForcePtr : nullptr;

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

        // The capillary force's surface at the start (the same depth and
        // normal its calcCoupled used for the force in FcExp)
        vector capN(Zero);
        const scalar capD = capPtr ? capPtr->depth(p, capN) : GREAT;

        start_[key(p.origProc(), p.origId())] =
            startState
            {
                p.position(), p.U(), p.omega(), p.f(), p.torque(),
                FcExp + Fncp.Su(), FcExp, Fcp.Sp(), capD, capN
            };

        // The leapfrog half-steps of CollidingParcel::move must not act:
        // the DEM integrates the contact forces itself
        p.f() = Zero;
        p.torque() = Zero;
    }

    return 1;
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::collide()
{
    const auto tStart = std::chrono::steady_clock::now();
    const std::clock_t cStart = std::clock();

    CloudType& cloud = this->owner();
    const scalar deltaT = cloud.db().time().deltaTValue();
    const label n = cloud.size();
    const label nW = wallPoint_.size();
    const bool coupled = cloud.solution().coupled();
    const bool par = Pstream::parRun();

    if (par)
    {
        exchangeStartStates(cloud);
    }
    nOwn_ = n;
    id_.setSize(n);

    // 1. Gather, restarting each particle from its start state

    x_.setSize(n);
    v_.setSize(n);
    w_.setSize(n);
    F_.setSize(n);
    T_.setSize(n);
    Ffluid_.setSize(n);
    r_.setSize(n);
    invM_.setSize(n);
    invI_.setSize(n);
    alpha_.setSize(n);
    spInvM_.setSize(n);
    FcExp_.setSize(n);
    capX0_.setSize(n);
    capD0_.setSize(n);
    capN_.setSize(n);
    capF0_.setSize(n);
    dCap_.setSize(n);
    dCap_ = Zero;
    J_.setSize(n);
    J_ = Zero;
    wallXi_.setSize(n*nW);
    wallXi_ = Zero;

    List<parcelType*> parcels(n);
    std::unordered_map<std::uint64_t, label> index;
    index.reserve(n);

    scalar dMax = 0;
    label nNew = 0;
    {
        label i = 0;
        for (parcelType& p : cloud)
        {
            parcels[i] = &p;
            const scalar m = p.mass();
            const std::uint64_t k = key(p.origProc(), p.origId());
            const auto it = start_.find(k);

            if (it != start_.end())
            {
                x_[i] = it->second.x;
                v_[i] = it->second.U;
                w_[i] = it->second.omega;

                // The fluid force at the start, linearised in v
                Ffluid_[i] = it->second.Fexp;
                FcExp_[i] = it->second.FcExp;
                spInvM_[i] = it->second.Sp/m;

                F_[i] = Ffluid_[i] + it->second.f;
                T_[i] = it->second.torque;

                capX0_[i] = it->second.x;
                capD0_[i] = it->second.capDepth;
                capN_[i] = it->second.capNormal;
            }
            else
            {
                // Not seen by nSubCycles(): start where it is
                x_[i] = p.position();
                v_[i] = p.U();
                w_[i] = p.omega();
                Ffluid_[i] = Zero;
                FcExp_[i] = Zero;
                spInvM_[i] = 0;
                F_[i] = p.f();
                T_[i] = p.torque();
                capX0_[i] = x_[i];
                capD0_[i] = GREAT;
                capN_[i] = Zero;
                ++nNew;
            }

            r_[i] = 0.5*p.d();
            capF0_[i] =
                mag(capD0_[i]) < 0.5*GREAT
              ? contactLaws::capillaryForceMag
                (
                    r_[i], capSigma_, capTheta_, capD0_[i]
                )
              : 0;
            invM_[i] = 1/m;
            invI_[i] = 1/p.momentOfInertia();
            alpha_[i] = parcelAlpha(p);
            dMax = max(dMax, p.d());
            index[k] = i;
            id_[i] = k;
            ++i;
        }
    }

    if (nNew)
    {
        WarningInFunction
            << nNew << " parcels had no start state (not present when"
            << " nSubCycles() was called): integrated from their tracked"
            << " position" << endl;
    }

    if (par)
    {
        reduce(dMax, maxOp<scalar>());
    }
    rMaxAll_ = 0.5*dMax;

    if (skin_ <= 0)
    {
        skin_ = 0.1*dMax;
    }

    // 2. Tangential histories from the collision records (granularContact's
    // convention: the record of i about j holds xi with I = i)
    pendingXi_.clear();
    pendingHaloXi_.clear();
    first_.clear();
    haloFirst_.clear();
    haloNbr_.clear();
    haloXi_.clear();
    for (label i = 0; i < n; ++i)
    {
        const parcelType& p = *parcels[i];

        for (const auto& rec : p.collisionRecords().pairRecords())
        {
            const auto it =
                index.find(key(rec.origProcOfOther(), rec.origIdOfOther()));

            if (it == index.end())
            {
                // A partner on another processor: a halo once selected
                if (par)
                {
                    pendingHaloXi_
                    [
                        haloPair
                        {
                            i,
                            key(rec.origProcOfOther(), rec.origIdOfOther())
                        }
                    ] =
                        coeffs_.cohesionAreaMaximum()
                      ? pairHistory(rec.collisionData(), -1)
                      : pairHistory(rec.collisionData(), 0);
                }
                continue;
            }
            const label j = it->second;
            if (i < j)
            {
                pendingXi_[pairKey(i, j)] =
                    decodeRecord(rec.collisionData(), pairNormal(i, j));
            }
            else if (!pendingXi_.count(pairKey(j, i)))
            {
                pendingXi_[pairKey(j, i)] =
                    -decodeRecord(rec.collisionData(), pairNormal(i, j));
            }
        }

        if (nW)
        {
            for (const auto& rec : p.collisionRecords().wallRecords())
            {
                const vector pRel(rec.pRel());
                for (label wi = 0; wi < nW; ++wi)
                {
                    if ((pRel & wallNormal_[wi]) < -0.5*mag(pRel))
                    {
                        wallXi_[i*nW + wi] = rec.collisionData();
                    }
                }
            }
        }
    }

    // 3. The sub-steps: velocity Verlet on the arrays

    // Fixed: the stock path's count for the whole fluid step. Adaptive:
    // chosen before every sub-step (adaptiveStep), from the extremes of
    // the cloud for the smallest pair and the Rayleigh time
    // The list first: the first step's sub-cycle choice sees the
    // initial overlaps
    if (par)
    {
        selectHalos();
    }
    buildList();
    if (!started_)
    {
        noteInitialOverlaps();
        started_ = true;
    }

    const label nFixed = adaptive_ ? 0 : nSubSteps(deltaT);
    scalar mStar = 0, rBar = 0, tRayleigh = 0;
    if (adaptive_)
    {
        const cloudExtremes ext(cloud);
        mStar = 0.5*ext.mMin;
        rBar = 0.5*ext.rMin;
        tRayleigh =
            contactLaws::rayleighTime
            (
                ext.rMin, ext.rhoMax, coeffs_.E(), coeffs_.nu()
            );
    }
    const scalar halfSkinSqr = sqr(0.5*skin_);
    const label nBuilds0 = nBuilds_;

    // The first half-step uses the contact forces of the last sub-step
    // before (kept in f and torque), as the stock leapfrog does: no extra
    // evaluation, and the same force on a restart

    if (adaptive_)
    {
        // The approach speeds of the new list, for the first step
        scalar vn2Max = 0;
        for (label i = 0; i < n; ++i)
        {
            for (label k = first_[i]; k < first_[i+1]; ++k)
            {
                const vector dx(x_[i] - x_[nbr_[k]]);
                const scalar dv = (v_[i] - v_[nbr_[k]]) & dx;
                if (dv < 0)
                {
                    vn2Max = max(vn2Max, dv*dv/(magSqr(dx) + VSMALL));
                }
            }
            for (label k = haloFirst_[i]; k < haloFirst_[i+1]; ++k)
            {
                const vector dx(x_[i] - x_[haloNbr_[k]]);
                const scalar dv = (v_[i] - v_[haloNbr_[k]]) & dx;
                if (dv < 0)
                {
                    vn2Max = max(vn2Max, dv*dv/(magSqr(dx) + VSMALL));
                }
            }
        }
        vnMax_ = sqrt(vn2Max);
    }

    label nContacts = 0;
    label nSub = 0;
    scalar tSub = 0;
    scalar hMin = GREAT;
    scalar hMax = 0;
    for (bool last = false; !last; ++nSub)
    {
        scalar h = 0;
        if (adaptive_)
        {
            // The same step on every processor
            if (par)
            {
                reduce(vnMax_, maxOp<scalar>());
            }
            h = adaptiveStep(deltaT, mStar, rBar, tRayleigh);
            if (tSub + h >= deltaT*(1 - SMALL))
            {
                h = deltaT - tSub;
                last = true;
            }
        }
        else
        {
            h = deltaT/nFixed;
            last = (nSub == nFixed - 1);
        }
        tSub += h;
        hMin = min(hMin, h);
        hMax = max(hMax, h);

        // Half-steps with the drag -Sp v implicit (exactly the explicit
        // Verlet step when Sp = 0)
        bool rebuild = false;
        for (label i = 0; i < n; ++i)
        {
            v_[i] =
                (v_[i] + (0.5*h*invM_[i])*F_[i])
               /(1 + 0.5*h*spInvM_[i]);
            w_[i] += (0.5*h*invI_[i])*T_[i];
            x_[i] += h*v_[i];

            if (coupled)
            {
                // The coupled impulse exactly as this half-kick applied it:
                // the explicit part, the drag implicit at the velocity
                // after the kick, the capillary change at the old position
                J_[i] +=
                    (0.5*h)
                   *(
                        FcExp_[i] - (spInvM_[i]/invM_[i])*v_[i]
                      + capCoupled_*dCap_[i]
                    );
            }
            if (capSigma_ > 0 && capillaryLinear_)
            {
                dCap_[i] = capillaryChange(i);
            }
            F_[i] = Ffluid_[i] + dCap_[i];
            T_[i] = Zero;

            if (magSqr(x_[i] - xBuild_[i]) > halfSkinSqr)
            {
                rebuild = true;
            }
        }

        // All processors build together (the halos change): the halo
        // exchange also tells every processor whether one must
        if (par)
        {
            rebuild = updateHalos(rebuild);
        }
        if (rebuild)
        {
            if (par)
            {
                selectHalos();
            }
            buildList();
        }

        // The stored energy at the end of the step for the next choice
        nContacts = evaluateForces(h, last && !adaptive_);

        for (label i = 0; i < n; ++i)
        {
            v_[i] =
                (v_[i] + (0.5*h*invM_[i])*F_[i])
               /(1 + 0.5*h*spInvM_[i]);
            w_[i] += (0.5*h*invI_[i])*T_[i];

            if (coupled)
            {
                // The second half-kick's coupled impulse (new position)
                J_[i] +=
                    (0.5*h)
                   *(
                        FcExp_[i] - (spInvM_[i]/invM_[i])*v_[i]
                      + capCoupled_*dCap_[i]
                    );
            }
        }
    }

    // 4. Write back: position, velocity, rotation, records

    label nStopped = 0;
    const polyBoundaryMesh& pbm = cloud.pMesh().boundaryMesh();
    DynamicList<parcelType*> leaving;
    DynamicList<vector> leavingRemaining;
    DynamicList<vector> leavingJ;
    DynamicList<scalar> leavingF;
    boolList left(n, false);
    for (label i = 0; i < n; ++i)
    {
        parcelType& p = *parcels[i];

        // The short move from the tracked to the DEM position; the step
        // fraction is left alone (fraction 0)
        const vector delta(x_[i] - p.position());
        if (magSqr(delta) > 0)
        {
            const scalar f = p.track(delta, 0);
            if (p.onBoundaryFace() && f > 0)
            {
                if (isA<processorPolyPatch>(pbm[p.patch()]))
                {
                    // Finishes the move on the neighbour (transferParcels)
                    left[i] = true;
                    leaving.append(&p);
                    leavingRemaining.append(f*delta);
                    leavingJ.append(J_[i]);
                    leavingF.append(1 - exp(-spInvM_[i]*deltaT));
                }
                else
                {
                    ++nStopped;
                }
            }
        }

        const scalar m = 1/invM_[i];

        // f: the contact part of the last force (without the fluid's)
        const vector Fc(F_[i] - Ffluid_[i] - dCap_[i]);

        // CollidingParcel::move adds half a fluid step of f/m and torque
        // after collide(): offset it so that the parcel ends with the DEM
        // velocity and angular momentum exactly
        p.f() = Fc;
        p.torque() = T_[i];
        p.U() = v_[i] - (0.5*deltaT/m)*Fc;
        p.angularMomentum() = w_[i]/invI_[i] - 0.5*deltaT*T_[i];

        // Drop all old records (two updates: the first clears the
        // accessed flags, the second deletes everything)
        p.collisionRecords().update();
        p.collisionRecords().update();
    }

    for (label i = 0; i < n; ++i)
    {
        parcelType& pI = *parcels[i];

        for (label k = first_[i]; k < first_[i+1]; ++k)
        {
            const label j = nbr_[k];
            const scalar rSum = r_[i] + r_[j];
            if (magSqr(x_[i] - x_[j]) >= rSum*rSum)
            {
                continue;
            }
            parcelType& pJ = *parcels[j];

            const vector nIJ(pairNormal(i, j));

            pI.collisionRecords().matchPairRecord
            (
                pJ.origProc(),
                pJ.origId()
            ).collisionData() = encodeRecord(xi_[k], nIJ);

            pJ.collisionRecords().matchPairRecord
            (
                pI.origProc(),
                pI.origId()
            ).collisionData() = encodeRecord(-xi_[k], -nIJ);
        }

        // A halo pair's record on this side, with I = the own particle
        for (label k = haloFirst_[i]; k < haloFirst_[i+1]; ++k)
        {
            const label j = haloNbr_[k];
            const scalar rSum = r_[i] + r_[j];
            if (magSqr(x_[i] - x_[j]) >= rSum*rSum)
            {
                continue;
            }
            pI.collisionRecords().matchPairRecord
            (
                keyProc(id_[j]),
                keyId(id_[j])
            ).collisionData() =
                encodeRecord
                (
                    id_[j] < id_[i] ? -haloXi_[k] : haloXi_[k],
                    pairNormal(i, j)
                );
        }

        for (label wi = 0; wi < nW; ++wi)
        {
            const scalar d = (x_[i] - wallPoint_[wi]) & wallNormal_[wi];
            if (d < r_[i])
            {
                pI.collisionRecords().matchWallRecord
                (
                    -d*wallNormal_[wi],
                    r_[i]
                ).collisionData() = wallXi_[i*nW + wi];
            }
        }
    }

    dragShare_.clear();
    if (coupled)
    {
        // The tracking step filled UTrans (reset at the start of
        // KinematicCloud::evolveCloud) along the tracked path: replace its
        // share with the impulse along the DEM path
        cloud.UTrans().field() = UTrans0_;
        // The impulses' moment about their cells' centres: where the
        // reaction lands (the cell) is not where the force acted (x);
        // injection's share has none (it starts at rest here)
        vectorField& moment = uTransMoment();
        moment = Zero;
        const vectorField& Cc = cloud.mesh().C().primitiveField();
        for (label i = 0; i < n; ++i)
        {
            if (left[i])
            {
                continue;
            }
            const parcelType& p = *parcels[i];
            const label celli = p.cell();
            cloud.UTrans()[celli] -= p.nParticle()*J_[i];
            moment[celli] -= (x_[i] - Cc[celli]) ^ (p.nParticle()*J_[i]);
        }

        if (dragConservative_ && cloud.solution().semiImplicit("U"))
        {
            // The carrier's implicit drag coefficient: how much momentum
            // the parcel would exchange per unit change of the carrier
            // velocity, m (1 - exp(-Sp dt/m)) <= m, not the stock Sp dt,
            // which for a particle relaxing faster than the fluid step
            // (Sp dt/m ~ 5 in the liquid here) overstates it and takes
            // momentum from the carrier that no particle receives.
            // correctDragVelocities() hands the particles their share.
            cloud.UCoeff().field() = 0;
            dragShare_.reserve(n);
            for (label i = 0; i < n; ++i)
            {
                if (left[i])
                {
                    // Deposited where its move ends (transferParcels)
                    continue;
                }
                const parcelType& p = *parcels[i];
                const scalar f = 1 - exp(-spInvM_[i]*deltaT);
                dragShare_[key(p.origProc(), p.origId())] = f;
                cloud.UCoeff()[p.cell()] += p.nParticle()*f/invM_[i];
            }
        }
    }

    if (par)
    {
        // After the last use of parcels: some of them leave
        transferParcels
        (
            leaving, leavingRemaining, leavingJ, leavingF, coupled,
            coupled && dragConservative_ && cloud.solution().semiImplicit("U"),
            nStopped
        );
    }

    if (nStopped)
    {
        WarningInFunction
            << nStopped << " parcels hit a boundary face on the way to"
            << " their DEM position" << endl;
    }

    start_.clear();

    const scalar elapsed =
        std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - tStart
        ).count();

    demTime_ += elapsed;
    demCpuTime_ += scalar(std::clock() - cStart)/CLOCKS_PER_SEC;
    nSubSteps_ += nSub;
    nParticleSteps_ += scalar(n)*nSub;

    if (par)
    {
        reduce(nContacts, sumOp<label>());
    }

    Info<< "    " << typeName << ": " << nSub << " sub-steps of " << hMin;
    if (hMax > hMin*(1 + SMALL))
    {
        Info<< " to " << hMax;
    }
    Info<< " s, " << nContacts << " contacts, "
        << nBuilds_ - nBuilds0 << " list builds, "
        << scalar(n)*nSub/(elapsed + VSMALL) << " particle-steps/s"
        << " (processor 0); DEM wall time " << demTime_ << " s, CPU time "
        << demCpuTime_ << " s so far" << endl;
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::correctDragVelocities
(
    const volVectorField& U
)
{
    if (dragShare_.empty())
    {
        return;
    }
    const volVectorField& U0 = U.oldTime();
    for (parcelType& p : this->owner())
    {
        const auto it = dragShare_.find(key(p.origProc(), p.origId()));
        if (it != dragShare_.end())
        {
            const label celli = p.cell();
            p.U() += it->second*(U[celli] - U0[celli]);
        }
    }
}


// ************************************************************************* //
