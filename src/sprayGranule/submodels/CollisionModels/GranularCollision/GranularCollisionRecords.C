/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    GranularCollision: the contact histories in the parcels' collision
    records between fluid steps, with granularContact's convention (A's
    record about B holds the history with I = A, B's holds its negative;
    pairHistory encodes h_max of cohesionArea maximum in the same vector),
    so a restart, or a switch to pairCollision + granularContact, keeps
    them. A pair across processors has its history in both parcels'
    records, so it moves with a parcel to another processor.

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::GranularCollision<CloudType>::readRecords
(
    const UList<parcelType*>& parcels
)
{
    const demParticles& d = dem_.particles();
    verletList& list = dem_.list();
    wallPlanes& walls = dem_.walls();
    const bool withHMax = coeffs_.cohesionAreaMaximum();
    const label nW = walls.size();

    list.clear();
    pairHistoryMap& pending = list.pending();
    haloHistoryMap& pendingHalo = list.pendingHalo();

    forAll(parcels, i)
    {
        const parcelType& p = *parcels[i];

        for (const auto& rec : p.collisionRecords().pairRecords())
        {
            const std::uint64_t other =
                demParticles::key(rec.origProcOfOther(), rec.origIdOfOther());
            const auto it = index_.find(other);

            if (it == index_.end())
            {
                // A partner on another processor: a halo once selected,
                // decoded then (hMax < 0: not decoded yet)
                if (Pstream::parRun())
                {
                    pendingHalo[haloPair{i, other}] =
                        pairHistory(rec.collisionData(), withHMax ? -1 : 0);
                }
                continue;
            }
            const label j = it->second;
            if (i < j)
            {
                pending[pairKey(i, j)] =
                    pairHistory::fromRecord
                    (
                        rec.collisionData(), d.pairNormal(i, j), withHMax
                    );
            }
            else if (!pending.count(pairKey(j, i)))
            {
                pending[pairKey(j, i)] =
                    -pairHistory::fromRecord
                    (
                        rec.collisionData(), d.pairNormal(i, j), withHMax
                    );
            }
        }

        if (nW)
        {
            for (const auto& rec : p.collisionRecords().wallRecords())
            {
                const vector pRel(rec.pRel());
                for (label wi = 0; wi < nW; ++wi)
                {
                    if ((pRel & walls.normal(wi)) < -0.5*mag(pRel))
                    {
                        walls.setPending(i, wi, rec.collisionData());
                    }
                }
            }
        }
    }
}


template<class CloudType>
void Foam::GranularCollision<CloudType>::writeRecords
(
    const UList<parcelType*>& parcels
)
{
    const demParticles& d = dem_.particles();
    const verletList& list = dem_.list();
    const wallPlanes& walls = dem_.walls();
    const bool withHMax = coeffs_.cohesionAreaMaximum();

    const DynamicList<label>& first = list.first();
    const DynamicList<label>& nbr = list.nbr();
    const DynamicList<pairHistory>& hist = list.history();
    const DynamicList<label>& haloFirst = list.haloFirst();
    const DynamicList<label>& haloNbr = list.haloNbr();
    const DynamicList<pairHistory>& haloHist = list.haloHistory();

    forAll(parcels, i)
    {
        parcelType& pI = *parcels[i];

        for (label k = first[i]; k < first[i+1]; ++k)
        {
            const label j = nbr[k];
            const scalar rSum = d.r[i] + d.r[j];
            if (magSqr(d.x[i] - d.x[j]) >= rSum*rSum)
            {
                continue;
            }
            parcelType& pJ = *parcels[j];

            const vector nIJ(d.pairNormal(i, j));

            pI.collisionRecords().matchPairRecord
            (
                pJ.origProc(),
                pJ.origId()
            ).collisionData() = hist[k].record(nIJ, withHMax);

            pJ.collisionRecords().matchPairRecord
            (
                pI.origProc(),
                pI.origId()
            ).collisionData() = (-hist[k]).record(-nIJ, withHMax);
        }

        // A halo pair's record on this side, with I = the own particle
        for (label k = haloFirst[i]; k < haloFirst[i+1]; ++k)
        {
            const label j = haloNbr[k];
            const scalar rSum = d.r[i] + d.r[j];
            if (magSqr(d.x[i] - d.x[j]) >= rSum*rSum)
            {
                continue;
            }
            pI.collisionRecords().matchPairRecord
            (
                demParticles::keyProc(d.id[j]),
                demParticles::keyId(d.id[j])
            ).collisionData() =
                (d.id[j] < d.id[i] ? -haloHist[k] : haloHist[k])
               .record(d.pairNormal(i, j), withHMax);
        }

    }

    // The walls' histories of the particles that touch them
    walls.forCandidates
    (
        [&](const label i, const label wi, const vector& xi)
        {
            const scalar dist = walls.distance(wi, d.x[i]);
            if (dist < d.r[i])
            {
                parcels[i]->collisionRecords().matchWallRecord
                (
                    -dist*walls.normal(wi),
                    d.r[i]
                ).collisionData() = xi;
            }
        }
    );
}


// ************************************************************************* //
