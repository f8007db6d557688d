/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::linearisedSurface

Description
    The capillary force of eq. 14 (contactLaws/capillaryLaw.H) within the
    DEM sub-steps of one fluid step: the liquid surface seen by each
    particle is the plane through its depth and normal at the start of the
    fluid step (those the ParticleForce capillary used for the start
    force), so the force is a function of the particle's position alone,
    a potential force. Held at its start value it would lag the particle's
    motion by up to a fluid step, which feeds energy into the capillary
    oscillation (a delayed restoring force acts as a negative damping
    k dt, with k = 2 pi sigma).

    The start force is part of the particle's linearised fluid force
    (demParticles::Ffluid, FcExp); change() is the difference since then.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef linearisedSurface_H
#define linearisedSurface_H

#include "capillaryLaw.H"
#include "demMemory.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class linearisedSurface Declaration
\*---------------------------------------------------------------------------*/

class linearisedSurface
{
    // Private data

        //- Surface tension [N/m] (0: no capillary force) and contact angle
        //  [rad] of the cloud's capillary force
        scalar sigma_;
        scalar theta_;

        //- 1 if its reaction acts on the carrier, else 0
        scalar coupled_;

        //- Start position, depth of the centre below the surface [m]
        //  (+-GREAT: none), unit normal into the liquid, and the force's
        //  magnitude there [N]
        DynamicList<vector> x0_;
        DynamicList<scalar> d0_;
        DynamicList<vector> n_;
        DynamicList<scalar> F0_;

        //- The change of the force since the start [N]
        DynamicList<vector> dF_;


public:

    // Constructors

        linearisedSurface()
        :
            sigma_(0),
            theta_(0),
            coupled_(0)
        {}


    // Member Functions

        //- The capillary force's coefficients (sigma = 0: none)
        void setLaw(const scalar sigma, const scalar theta, const bool coupled)
        {
            sigma_ = sigma;
            theta_ = theta;
            coupled_ = coupled ? 1 : 0;
        }

        //- Any capillary force
        bool active() const
        {
            return sigma_ > 0;
        }

        //- 1 if the reaction is coupled, else 0
        scalar coupled() const
        {
            return coupled_;
        }

        //- Size for n particles
        void setSize(const label n)
        {
            x0_.setSize(n);
            d0_.setSize(n);
            n_.setSize(n);
            F0_.setSize(n);
            dF_.setSize(n);
            dF_ = Zero;
        }

        //- The surface of particle i (radius r) at its start position x0
        void start
        (
            const label i,
            const vector& x0,
            const scalar d0,
            const vector& n,
            const scalar r
        )
        {
            x0_[i] = x0;
            d0_[i] = d0;
            n_[i] = n;
            F0_[i] =
                contactLaws::capillaryDepthKnown(d0)
              ? contactLaws::capillaryForceMag(r, sigma_, theta_, d0)
              : 0;
        }

        //- Move particle i (radius r) to x: the change of its force
        void update(const label i, const vector& x, const scalar r)
        {
            if (!contactLaws::capillaryDepthKnown(d0_[i]))
            {
                dF_[i] = Zero;
                return;
            }
            const scalar d = d0_[i] + (n_[i] & (x - x0_[i]));
            dF_[i] =
                (
                    contactLaws::capillaryForceMag(r, sigma_, theta_, d)
                  - F0_[i]
                )*n_[i];
        }

        //- Bytes held
        std::size_t memoryBytes() const
        {
            using demMemory::bytes;
            return
                bytes(x0_) + bytes(d0_) + bytes(n_) + bytes(F0_) + bytes(dF_);
        }

        //- The change of particle i's force since the start [N]
        const vector& change(const label i) const
        {
            return dF_[i];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
