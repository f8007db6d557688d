/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Typedef
    Foam::basicSprayGranuleParcel

Description
    The stock colliding kinematic parcel with the liquid fraction alpha at
    the particle (SprayGranuleParcel), for the wet/dry cohesion of
    eqs. 15-16.

SourceFiles
    defineBasicSprayGranuleParcel.C

\*---------------------------------------------------------------------------*/

#ifndef basicSprayGranuleParcel_H
#define basicSprayGranuleParcel_H

#include "contiguous.H"
#include "particle.H"
#include "KinematicParcel.H"
#include "CollidingParcel.H"
#include "SprayGranuleParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef SprayGranuleParcel<CollidingParcel<KinematicParcel<particle>>>
        basicSprayGranuleParcel;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
