/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "verletList.H"
#include "pointBins.H"
#include "boundBox.H"
#include "cpuDispatch.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::verletList::clear()
{
    pending_.clear();
    pendingHalo_.clear();
    first_.clear();
    haloFirst_.clear();
    haloNbr_.clear();
    haloHistory_.clear();
}


void Foam::verletList::stashHaloHistories(const demParticles& p)
{
    for (label i = 0; i + 1 < haloFirst_.size(); ++i)
    {
        for (label k = haloFirst_[i]; k < haloFirst_[i+1]; ++k)
        {
            if (haloHistory_[k].held())
            {
                const label j = haloNbr_[k];
                pendingHalo_[haloPair{i, p.id[j]}] =
                    p.id[j] < p.id[i] ? -haloHistory_[k] : haloHistory_[k];
            }
        }
    }
    haloFirst_.clear();
    haloNbr_.clear();
    haloHistory_.clear();
}


SPRAYGRANULE_CPU_DISPATCH
void Foam::verletList::build
(
    const demParticles& p,
    const scalar skin,
    const bool cohesionAreaMaximum
)
{
    // Own particles 0 .. n-1, halos n .. nTot-1
    const label n = p.nOwn;
    const label nTot = p.size();

    // Histories of the touching pairs of the old list (indices are stable
    // within a fluid step), and those waiting from the parcels' records
    pairHistoryMap old;
    old.swap(pending_);
    for (label i = 0; i + 1 < first_.size(); ++i)
    {
        for (label k = first_[i]; k < first_[i+1]; ++k)
        {
            if (history_[k].held())
            {
                old[pairKey(i, nbr_[k])] = history_[k];
            }
        }
    }

    // Those of the own-halo pairs, by identity (stashHaloHistories)
    haloHistoryMap oldHalo;
    oldHalo.swap(pendingHalo_);

    // Room for as many pairs as the last build had, and 1/8
    const label nPairs0 = nbr_.size() + nbr_.size()/8;
    const label nHaloPairs0 = haloNbr_.size() + haloNbr_.size()/8;
    first_.setSize(n + 1);
    first_[0] = 0;
    nbr_.clear();
    history_.clear();
    demMemory::reserve(nbr_, nPairs0, 4);
    demMemory::reserve(history_, nPairs0, 4);
    haloFirst_.setSize(n + 1);
    haloFirst_[0] = 0;
    haloNbr_.clear();
    haloHistory_.clear();
    demMemory::reserve(haloNbr_, nHaloPairs0, 4);
    demMemory::reserve(haloHistory_, nHaloPairs0, 4);
    xBuild_ = p.x;
    ++nBuilds_;

    if (n == 0)
    {
        return;
    }

    scalar rMax = 0;
    boundBox bb(p.x[0], p.x[0]);
    for (label i = 0; i < nTot; ++i)
    {
        rMax = max(rMax, p.r[i]);
        bb.add(p.x[i]);
    }

    // Bins no smaller than the interaction range, and not more of them
    // than a few per particle (keeps sparse clouds cheap)
    pointBins bins(pointBins::covering(bb, 2*rMax + skin, nTot));
    bins.build(p.x);

    for (label i = 0; i < n; ++i)
    {
        bins.forNeighbours
        (
            p.x[i],
            [&](const label j)
            {
                if (j <= i)
                {
                    return;
                }
                const scalar cut = p.r[i] + p.r[j] + skin;
                if (magSqr(p.x[i] - p.x[j]) >= cut*cut)
                {
                    return;
                }
                if (j < n)
                {
                    nbr_.append(j);
                    const auto it = old.find(pairKey(i, j));
                    history_.append
                    (
                        it == old.end() ? pairHistory() : it->second
                    );
                }
                else
                {
                    // Stored in the evaluation order: I = the smaller
                    // identity
                    haloNbr_.append(j);
                    const auto it = oldHalo.find(haloPair{i, p.id[j]});
                    pairHistory h;
                    if (it != oldHalo.end())
                    {
                        // A record from the parcel: decoded now that the
                        // halo's (start) position is known
                        h =
                            it->second.hMax < 0
                          ? pairHistory::fromRecord
                            (
                                it->second.xi, p.pairNormal(i, j),
                                cohesionAreaMaximum
                            )
                          : it->second;
                    }
                    haloHistory_.append(p.id[j] < p.id[i] ? -h : h);
                }
            }
        );
        first_[i+1] = nbr_.size();
        haloFirst_[i+1] = haloNbr_.size();
    }

    // Kept until the next build: what the first build's (or a larger
    // one's) doubling left over given back
    demMemory::trim(xBuild_);
    demMemory::trim(nbr_);
    demMemory::trim(history_);
    demMemory::trim(haloNbr_);
    demMemory::trim(haloHistory_);
}


// ************************************************************************* //
