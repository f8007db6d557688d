/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    GranularCollision: the carrier's side of eq. 11 along the DEM path. The
    tracking step filled UTrans along the tracked path; it is replaced by
    minus the coupled impulse each particle received in the sub-steps, so
    the carrier gets exactly the momentum the particles lost, with the
    moment of each impulse about its cell's centre (<cloud>:UTransMoment).
    With the drag coupled semi-implicitly and 'dragCoupling conservative'
    the carrier's implicit coefficient is each particle's exact share
    m (1 - exp(-Sp dt/m)), and correctDragVelocities() hands the particles
    their share of the carrier's velocity change after the fluid solve.

    A parcel whose short move to its DEM position crosses a processor patch
    is sent over (as Cloud::move's transfer does) and finishes the move
    there, where its impulse and drag share are deposited, so that the
    carrier's implicit coefficient and the share the parcel gets back meet
    in the same cell on the same processor.

\*---------------------------------------------------------------------------*/

#include "IDLList.H"
#include <vector>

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
bool Foam::GranularCollision<CloudType>::dragShares() const
{
    // Not with the liquid as a rigid body: its drag's reaction is exact
    // without (demIntegrator)
    const CloudType& cloud = this->owner();
    return
        cloud.solution().coupled() && dragConservative_
     && cloud.solution().semiImplicit("U") && !dem_.bodyActive();
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::couple
(
    const UList<parcelType*>& parcels,
    const UList<leavingParcel>& leaving,
    const scalar deltaT
)
{
    CloudType& cloud = this->owner();
    const demParticles& d = dem_.particles();
    const label n = parcels.size();

    // Parcels that finish their move on another processor are deposited
    // there (transferParcels)
    std::vector<bool> left(parcels.size(), false);
    for (const leavingParcel& lp : leaving)
    {
        left[lp.i] = true;
    }

    // Injection's share stays (UTrans0_); the impulses' moment about their
    // cells' centres: where the reaction lands (the cell) is not where the
    // force acted (x); injection's share has none (it starts at rest here)
    cloud.UTrans().field() = UTrans0_;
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
        cloud.UTrans()[celli] -= p.nParticle()*d.J[i];
        moment[celli] -= p.nParticle()*(d.K[i] - (Cc[celli] ^ d.J[i]));
    }

    if (dragShares())
    {
        // The carrier's implicit drag coefficient: how much momentum the
        // parcel would exchange per unit change of the carrier velocity,
        // m (1 - exp(-Sp dt/m)) <= m, not the stock Sp dt, which for a
        // particle relaxing faster than the fluid step (Sp dt/m ~ 5 in the
        // liquid of the tutorial) overstates it and takes momentum from
        // the carrier that no particle receives
        cloud.UCoeff().field() = 0;
        dragShare_.reserve(n);
        for (label i = 0; i < n; ++i)
        {
            if (left[i])
            {
                continue;
            }
            const parcelType& p = *parcels[i];
            const scalar f = 1 - exp(-d.spInvM[i]*deltaT);
            dragShare_[demParticles::key(p.origProc(), p.origId())] = f;
            cloud.UCoeff()[p.cell()] += p.nParticle()*f/d.invM[i];
        }
    }
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::transferParcels
(
    DynamicList<leavingParcel>& leaving,
    label& nStopped,
    DynamicList<parcelType*>& escaped
)
{
    CloudType& cloud = this->owner();
    const bool coupled = cloud.solution().coupled();
    const bool shares = dragShares();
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
        List<DynamicList<vector>> sendK(nProcs);
        List<DynamicList<scalar>> sendF(nProcs);

        for (const leavingParcel& lp : leaving)
        {
            parcelType& p = *lp.p;
            const label patchi = p.patch();
            const label proci =
                refCast<const processorPolyPatch>(pbm[patchi]).neighbProcNo();

            sendPatch[proci].append(procPatchNeighbours[patchi]);
            sendRemaining[proci].append(lp.remaining);
            sendJ[proci].append(lp.J);
            sendK[proci].append(lp.K);
            sendF[proci].append(lp.dragShare);
            p.prepareForParallelTransfer();
            sendParcels[proci].append(cloud.remove(&p));
        }
        leaving.clear();

        pBufs.clear();
        forAll(sendParcels, proci)
        {
            if (sendParcels[proci].size())
            {
                UOPstream str(proci, pBufs);
                str << sendPatch[proci] << sendRemaining[proci]
                    << sendJ[proci] << sendK[proci] << sendF[proci]
                    << sendParcels[proci];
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
            const List<vector> Kr(str);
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
                    leaving.append
                    (
                        leavingParcel
                        {
                            -1, pPtr, f*rem[k], Jr[k], Kr[k], Fr[k]
                        }
                    );
                }
                else
                {
                    if
                    (
                        pPtr->onBoundaryFace() && f > 0
                     && !hitWall(*pPtr, cloud.db().time().deltaTValue(), escaped)
                    )
                    {
                        ++nStopped;
                    }
                    if (coupled)
                    {
                        const label celli = pPtr->cell();
                        cloud.UTrans()[celli] -= pPtr->nParticle()*Jr[k];
                        moment[celli] -=
                            pPtr->nParticle()*(Kr[k] - (Cc[celli] ^ Jr[k]));
                    }
                    if (shares)
                    {
                        cloud.UCoeff()[pPtr->cell()] +=
                            pPtr->nParticle()*Fr[k]*pPtr->mass();
                        dragShare_
                        [
                            demParticles::key(pPtr->origProc(), pPtr->origId())
                        ] = Fr[k];
                    }
                }
                ++k;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
        const auto it =
            dragShare_.find(demParticles::key(p.origProc(), p.origId()));
        if (it != dragShare_.end())
        {
            const label celli = p.cell();
            p.U() += it->second*(U[celli] - U0[celli]);
        }
    }
}


// ************************************************************************* //
