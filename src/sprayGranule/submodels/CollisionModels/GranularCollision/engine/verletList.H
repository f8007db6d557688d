/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::verletList

Description
    The DEM engine's neighbour list: every pair of particles closer than
    r_i + r_j + skin at the last build, own-own pairs (i < j) and own-halo
    pairs apart, in compressed rows, each entry with its contact history
    (pairHistory). Built on the project's pointBins; rebuilt by the caller
    once a particle has moved more than half the skin since the build (no
    pair outside the list can touch before that).

    Histories are carried across builds: those of the own-own pairs by the
    pair's indices (stable within a fluid step), those of own-halo pairs by
    the partner's identity (halo indices change at every halo selection:
    stashHaloHistories keeps them before). Between fluid steps they live
    in the parcels' collision records (GranularCollisionRecords.C), which
    fill pending() and pendingHalo() before the first build of the step.

    An own-halo pair is evaluated on both processors in the same order,
    I = the smaller identity, so its history is stored in that order.

SourceFiles
    verletList.C

\*---------------------------------------------------------------------------*/

#ifndef verletList_H
#define verletList_H

#include "demParticles.H"
#include "pairHistory.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class verletList Declaration
\*---------------------------------------------------------------------------*/

class verletList
{
    // Private data

        //- Positions at the last build (own and halo)
        DynamicList<vector> xBuild_;

        //- Own-own pairs: neighbours j > i of i are
        //  nbr_[first_[i]] .. nbr_[first_[i+1]-1]
        DynamicList<label> first_;
        DynamicList<label> nbr_;
        DynamicList<pairHistory> history_;

        //- Own-halo pairs in the same form (histories with I = the
        //  smaller identity)
        DynamicList<label> haloFirst_;
        DynamicList<label> haloNbr_;
        DynamicList<pairHistory> haloHistory_;

        //- Histories waiting for the next build: own-own pairs by
        //  pairKey(i, j), own-halo pairs with I = the own particle
        pairHistoryMap pending_;
        haloHistoryMap pendingHalo_;

        //- Number of builds since construction
        label nBuilds_;


public:

    // Constructors

        verletList()
        :
            nBuilds_(0)
        {}


    // Member Functions

        // Access

            //- Rows of the own particles (0 before the first build)
            label nRows() const
            {
                return first_.size() ? first_.size() - 1 : 0;
            }

            const DynamicList<label>& first() const
            {
                return first_;
            }

            const DynamicList<label>& nbr() const
            {
                return nbr_;
            }

            DynamicList<pairHistory>& history()
            {
                return history_;
            }

            const DynamicList<pairHistory>& history() const
            {
                return history_;
            }

            const DynamicList<label>& haloFirst() const
            {
                return haloFirst_;
            }

            const DynamicList<label>& haloNbr() const
            {
                return haloNbr_;
            }

            DynamicList<pairHistory>& haloHistory()
            {
                return haloHistory_;
            }

            const DynamicList<pairHistory>& haloHistory() const
            {
                return haloHistory_;
            }

            //- Histories from the records, for the next build
            pairHistoryMap& pending()
            {
                return pending_;
            }

            haloHistoryMap& pendingHalo()
            {
                return pendingHalo_;
            }

            label nBuilds() const
            {
                return nBuilds_;
            }

            //- Bytes held
            std::size_t memoryBytes() const
            {
                using demMemory::bytes;
                return
                    bytes(xBuild_) + bytes(first_) + bytes(nbr_)
                  + bytes(history_) + bytes(haloFirst_) + bytes(haloNbr_)
                  + bytes(haloHistory_) + bytes(pending_)
                  + bytes(pendingHalo_);
            }


        // Edit

            //- Forget the list and the pending histories (a new fluid step)
            void clear();

            //- Keep the histories of the own-halo pairs by identity before
            //  the halo indices change (particleHalo::select)
            void stashHaloHistories(const demParticles& p);

            //- Build from the particles' positions, carrying the histories
            //  over. With cohesionAreaMaximum, pending halo records not yet
            //  decoded (hMax < 0) are decoded with the halo's position
            void build
            (
                const demParticles& p,
                const scalar skin,
                const bool cohesionAreaMaximum
            );

            //- Has particle i moved more than sqrt(limitSqr) since the build
            bool moved
            (
                const label i,
                const vector& x,
                const scalar limitSqr
            ) const
            {
                return magSqr(x - xBuild_[i]) > limitSqr;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
