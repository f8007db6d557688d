/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::particleHalo

Description
    The DEM engine's halo in a parallel run: the particles of the other
    processors within the interaction range of this processor's own, those
    whose distance to the bounding box of the processor's own DEM positions
    is below r + r_max + skin (complete: a pair of the Verlet list is within
    r_i + r_j + skin). The box is of the DEM positions, not of the mesh:
    within a fluid step particles leave their processor's cells.

    select() chooses them, with their identity, radius, alpha, mass and
    inertia, at every list build (which all processors then do together);
    update() exchanges their position, velocity and angular velocity after
    every drift (one message per neighbour and sub-step). Each processor
    then evaluates every pair of its own particles with their current
    partners and applies the force to its own.

SourceFiles
    particleHalo.C

\*---------------------------------------------------------------------------*/

#ifndef particleHalo_H
#define particleHalo_H

#include "demParticles.H"
#include "verletList.H"
#include "List.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class particleHalo Declaration
\*---------------------------------------------------------------------------*/

class particleHalo
{
    // Private types

        //- A halo particle as sent at a selection
        struct haloParticle
        {
            std::uint64_t id;
            vector x;
            vector v;
            vector w;
            scalar r;
            scalar invM;
            scalar invI;
            scalar alpha;
        };


    // Private data

        //- Own particles sent to each processor as halos
        List<DynamicList<label>> send_;

        //- First halo index and number of halos from each processor
        labelList recvStart_;
        labelList recvSize_;

        //- Message buffers of the sub-step exchange (the rebuild flag,
        //  then x, v, w of each halo)
        List<List<vector>> sendBuf_;
        List<List<vector>> recvBuf_;


public:

    // Member Functions

        //- Choose and receive the halos (replacing the old ones). The list's
        //  own-halo histories are stashed by identity first. rMaxAll is
        //  the largest radius over all processors. Collective.
        void select
        (
            demParticles& p,
            verletList& list,
            const scalar skin,
            const scalar rMaxAll
        );

        //- Bytes held
        std::size_t memoryBytes() const
        {
            std::size_t b = demMemory::bytes(recvStart_) + demMemory::bytes(recvSize_);
            forAll(send_, proci)
            {
                b +=
                    demMemory::bytes(send_[proci])
                  + demMemory::bytes(sendBuf_[proci])
                  + demMemory::bytes(recvBuf_[proci]);
            }
            return b;
        }

        //- Exchange the halos' position, velocity and angular velocity
        //  with this processor's rebuild flag; returns whether any
        //  processor needs a list build. Collective.
        bool update(demParticles& p, const bool rebuild);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
