/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::pairHistory

Description
    A contact's history: the tangential spring xi of eq. 10 and the largest
    overlap hMax of cohesionArea maximum (0 otherwise), with the encoding
    in a parcel's collision record (one vector per partner, as the stock
    PairCollision keeps): the record of I about J holds xi plus hMax along
    the unit normal from J to I. xi lies in the tangent plane, so the
    normal component is free; records are written and read with the
    particles at the same positions, so the normal is the same both times.
    With cohesionArea current the record is xi alone, as granularContact's.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef pairHistory_H
#define pairHistory_H

#include "vector.H"
#include <cstdint>
#include <functional>
#include <unordered_map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Struct pairHistory Declaration
\*---------------------------------------------------------------------------*/

struct pairHistory
{
    //- Tangential spring of eq. 10 [m]
    vector xi;

    //- Largest overlap since the contact formed [m]; < 0: a record not
    //  decoded yet (its partner's position was unknown)
    scalar hMax;

    pairHistory()
    :
        xi(Zero),
        hMax(0)
    {}

    pairHistory(const vector& x, const scalar h)
    :
        xi(x),
        hMax(h)
    {}

    //- The history as the partner sees it: xi changes sign
    pairHistory operator-() const
    {
        return pairHistory(-xi, hMax);
    }

    //- Anything to keep
    bool held() const
    {
        return hMax > 0 || magSqr(xi) > 0;
    }

    //- The record of I about J (nIJ the unit normal from J to I)
    vector record(const vector& nIJ, const bool withHMax) const
    {
        return withHMax ? vector(xi + hMax*nIJ) : xi;
    }

    //- The history from a record of I about J (record's inverse)
    static pairHistory fromRecord
    (
        const vector& rec,
        const vector& nIJ,
        const bool withHMax
    )
    {
        if (!withHMax)
        {
            return pairHistory(rec, 0);
        }
        const scalar h = rec & nIJ;
        return pairHistory(rec - h*nIJ, max(h, scalar(0)));
    }
};


//- Key of (own particle index, identity of a partner on another processor)
struct haloPair
{
    label i;
    std::uint64_t id;

    bool operator==(const haloPair& b) const
    {
        return i == b.i && id == b.id;
    }
};

struct haloPairHash
{
    std::size_t operator()(const haloPair& a) const
    {
        return
            std::hash<std::uint64_t>()
            (
                a.id ^ (std::uint64_t(a.i)*0x9E3779B97F4A7C15ull)
            );
    }
};

//- Histories of own-halo pairs by (own index, partner identity)
typedef std::unordered_map<haloPair, pairHistory, haloPairHash>
    haloHistoryMap;

//- Histories of own-own pairs by pairKey(i, j), i < j
typedef std::unordered_map<std::uint64_t, pairHistory> pairHistoryMap;

//- Key of the pair of particle indices i < j
inline std::uint64_t pairKey(const label i, const label j)
{
    return (std::uint64_t(i) << 32) | std::uint64_t(j);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
