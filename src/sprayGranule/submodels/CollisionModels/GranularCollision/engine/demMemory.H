/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Namespace
    Foam::demMemory

Description
    The bytes the DEM engine's containers hold: a DynamicList's capacity,
    a List's size, an unordered_map's buckets and nodes (each node holds
    its value and a link; the hash is not cached for integer keys).
    Reported per particle apart from the mesh and the cloud
    (validation/performance/demBed).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef demMemory_H
#define demMemory_H

#include "DynamicList.H"
#include <unordered_map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demMemory
{

template<class T, int SizeMin>
inline std::size_t bytes(const DynamicList<T, SizeMin>& l)
{
    return l.capacity()*sizeof(T);
}

template<class T>
inline std::size_t bytes(const UList<T>& l)
{
    return l.size()*sizeof(T);
}

//- Room for n in l before it is sized or filled to n. DynamicList's own
//  growth doubles the capacity: one element more than it holds (a
//  processor transfer, a list build with a pair more) would hold room for
//  twice the elements. Here the capacity becomes n and n/slack when below
//  n (exactly n the first time), so that a list refilled at a slowly
//  growing size is reallocated, and its new pages touched, rarely
template<class T, int SizeMin>
inline void reserve(DynamicList<T, SizeMin>& l, const label n, const label slack)
{
    if (l.capacity() < n)
    {
        l.setCapacity(l.capacity() ? n + n/slack : n);
    }
}


//- Give back what the appends' doubling left over: the capacity cut to the
//  size and a quarter when it exceeds it by more than a half
template<class T, int SizeMin>
inline void trim(DynamicList<T, SizeMin>& l)
{
    const label n = l.size();
    if (l.capacity() > n + n/2 + SizeMin)
    {
        l.setCapacity(n + n/4);
    }
}


template<class K, class V, class H, class E, class A>
inline std::size_t bytes(const std::unordered_map<K, V, H, E, A>& m)
{
    return
        m.bucket_count()*sizeof(void*)
      + m.size()*(sizeof(std::pair<const K, V>) + sizeof(void*));
}

} // End namespace demMemory
} // End namespace Foam

#endif

// ************************************************************************* //
