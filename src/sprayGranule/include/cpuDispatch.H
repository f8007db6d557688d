/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    SPRAYGRANULE_CPU_DISPATCH: the DEM engine's hot loops are compiled
    for generic x86-64, x86-64-v3 (AVX2) and x86-64-v4 (AVX-512, whose 32
    vector registers spare the force loop its stack spills), and the loader
    picks the best one the CPU runs (GCC's target_clones, an ifunc). The
    library is compiled with -ffp-contract=off (Make/options), so no clone
    fuses a multiply-add: every clone does the same IEEE operations in the
    same order and the results are bit for bit equal on every CPU; only the
    encoding differs. Off with -DSPRAYGRANULE_NO_CPU_DISPATCH, and where the
    compiler or platform has no ifuncs.

\*---------------------------------------------------------------------------*/

#ifndef cpuDispatch_H
#define cpuDispatch_H

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) \
 && !defined(__AVX2__) && !defined(SPRAYGRANULE_NO_CPU_DISPATCH)
    #define SPRAYGRANULE_CPU_DISPATCH \
        __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
    #define SPRAYGRANULE_CPU_DISPATCH
#endif

#endif

// ************************************************************************* //
