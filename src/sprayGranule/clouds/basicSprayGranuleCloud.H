/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Typedef
    Foam::basicSprayGranuleCloud

Description
    The stock colliding kinematic cloud of parcels that carry alpha
    (basicSprayGranuleParcel). Its submodel selection tables (forces,
    injection, collision, patch interaction, ...) are instantiated in
    makeBasicSprayGranuleSubmodels*.C with OpenFOAM's stock macros, so every
    stock submodel is selectable as for basicKinematicCollidingCloud.

\*---------------------------------------------------------------------------*/

#ifndef basicSprayGranuleCloud_H
#define basicSprayGranuleCloud_H

#include "Cloud.H"
#include "KinematicCloud.H"
#include "CollidingCloud.H"
#include "basicSprayGranuleParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef CollidingCloud
    <
        KinematicCloud
        <
            Cloud
            <
                basicSprayGranuleParcel
            >
        >
    > basicSprayGranuleCloud;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
