/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    The C library's allocator set to keep freed memory for the next
    allocation. A fluid step creates and frees hundreds of temporary fields
    of 0.2-2 MB (27k cells); with glibc's defaults many of them are
    mapped from the kernel and unmapped again, and every page of every one
    is faulted in afresh. Measured on tutorials/singleGranule's fluid step
    (validation/performance/fluidStep): 110 ms with the defaults, 80 ms
    with these settings, results bit for bit; the peak resident memory
    3.5 % larger on that case (169 against 163 MB), 1 % on the 200 um test
    granule.
        M_MMAP_THRESHOLD  32 MB (glibc's largest): smaller blocks come from
                          the heap
        M_TRIM_THRESHOLD  1 GB: the heap is not given back while running
        M_TOP_PAD         64 MB: the heap grows in large steps
    The environment variable SPRAYGRANULE_MALLOC_DEFAULTS (set, not 0)
    leaves glibc's defaults, for side-by-side benchmarks.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleHeapSettings_H
#define sprayGranuleHeapSettings_H

#include <cstdlib>
#include <cstring>
#include <malloc.h>

namespace Foam
{
namespace sprayGranule
{

//- Set the allocator (see above); false when left at its defaults
inline bool keepFreedMemory()
{
    const char* defaults = std::getenv("SPRAYGRANULE_MALLOC_DEFAULTS");
    if (defaults && *defaults && std::strcmp(defaults, "0") != 0)
    {
        return false;
    }
    mallopt(M_MMAP_THRESHOLD, 32*1024*1024);
    mallopt(M_TRIM_THRESHOLD, 1024*1024*1024);
    mallopt(M_TOP_PAD, 64*1024*1024);
    return true;
}

} // End namespace sprayGranule
} // End namespace Foam

#endif

// ************************************************************************* //
