/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::demParticles

Description
    The DEM engine's particles during one fluid step, as contiguous arrays
    (index = the parcel's order in the cloud). Entries 0 .. nOwn-1 are this
    processor's parcels; in a parallel run the halo particles of the other
    processors follow (particleHalo): they have a state and an identity but
    no force, fluid force or coupled impulse.

    The fluid's force on an own particle is linearised at the start of the
    fluid step as KinematicParcel does, F(v) = Fexp - Sp v (Fexp holds
    Su + Sp Uc); the sub-steps integrate its implicit part exactly
    (demIntegrator).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef demParticles_H
#define demParticles_H

#include "demMemory.H"
#include "vector.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Struct demParticles Declaration
\*---------------------------------------------------------------------------*/

struct demParticles
{
    // State of own and halo particles

        //- Position [m], velocity [m/s], angular velocity [1/s]
        DynamicList<vector> x;
        DynamicList<vector> v;
        DynamicList<vector> w;

        //- Radius [m], inverse mass [1/kg] and moment of inertia
        //  [1/(kg m^2)], liquid fraction at the start of the step (eqs.
        //  15-16)
        DynamicList<scalar> r;
        DynamicList<scalar> invM;
        DynamicList<scalar> invI;
        DynamicList<scalar> alpha;

        //- Identity (origProc, origId) as one key
        DynamicList<std::uint64_t> id;


    // Own particles only

        //- Number of own particles
        label nOwn = 0;

        //- Force [N] and torque [N m] of the current sub-step
        DynamicList<vector> F;
        DynamicList<vector> T;

        //- The fluid force at the start, explicit part Fexp [N]
        DynamicList<vector> Ffluid;

        //- Its implicit coefficient over the mass, Sp/m [1/s]
        DynamicList<scalar> spInvM;

        //- The coupled explicit part (for the carrier's UTrans) [N]
        DynamicList<vector> FcExp;

        //- The coupled impulse received over the fluid step [kg m/s] and
        //  its moment about the origin, sum x dJ over the half-kicks
        //  [kg m^2/s]
        DynamicList<vector> J;
        DynamicList<vector> K;


    // Member Functions

        //- Identity key of a parcel
        static std::uint64_t key(const label proc, const label id)
        {
            return
                (std::uint64_t(std::uint32_t(proc)) << 32)
              | std::uint64_t(std::uint32_t(id));
        }

        //- Origin processor and id of an identity key
        static label keyProc(const std::uint64_t k)
        {
            return label(std::uint32_t(k >> 32));
        }

        static label keyId(const std::uint64_t k)
        {
            return label(std::uint32_t(k & 0xffffffffu));
        }

        //- Own and halo particles
        label size() const
        {
            return x.size();
        }

        //- Size l for n, its capacity grown with 1/16 slack
        template<class T>
        static void fit(DynamicList<T>& l, const label n)
        {
            demMemory::reserve(l, n, 16);
            l.setSize(n);
        }

        //- Size every array for n own particles and no halo
        void setOwn(const label n)
        {
            nOwn = n;
            fit(x, n);
            fit(v, n);
            fit(w, n);
            fit(r, n);
            fit(invM, n);
            fit(invI, n);
            fit(alpha, n);
            fit(id, n);
            fit(F, n);
            fit(T, n);
            fit(Ffluid, n);
            fit(spInvM, n);
            fit(FcExp, n);
            fit(J, n);
            fit(K, n);
        }

        //- Drop the halo particles and make room for nHalo new ones in
        //  the shared arrays (their appends would double the capacity)
        void dropHalos(const label nHalo)
        {
            const label n = nOwn + nHalo;
            demMemory::reserve(x, n, 16);
            demMemory::reserve(v, n, 16);
            demMemory::reserve(w, n, 16);
            demMemory::reserve(r, n, 16);
            demMemory::reserve(invM, n, 16);
            demMemory::reserve(invI, n, 16);
            demMemory::reserve(alpha, n, 16);
            demMemory::reserve(id, n, 16);
            x.setSize(nOwn);
            v.setSize(nOwn);
            w.setSize(nOwn);
            r.setSize(nOwn);
            invM.setSize(nOwn);
            invI.setSize(nOwn);
            alpha.setSize(nOwn);
            id.setSize(nOwn);
        }

        //- Bytes held
        std::size_t memoryBytes() const
        {
            using demMemory::bytes;
            return
                bytes(x) + bytes(v) + bytes(w) + bytes(r) + bytes(invM)
              + bytes(invI) + bytes(alpha) + bytes(id) + bytes(F) + bytes(T)
              + bytes(Ffluid) + bytes(spInvM) + bytes(FcExp) + bytes(J)
              + bytes(K);
        }

        //- Unit normal from particle J to particle I
        vector pairNormal(const label I, const label J) const
        {
            const vector d(x[I] - x[J]);
            return d/(mag(d) + VSMALL);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
