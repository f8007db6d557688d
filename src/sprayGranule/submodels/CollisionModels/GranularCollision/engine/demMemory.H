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
