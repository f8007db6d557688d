/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Typedef
    Foam::sprayGranuleCloud

Description
    The cloud type the solver evolves and every lagrangian submodel of the
    library registers for. One place to change it: the solver, the pair
    model, the capillary force and the cloud functions all use this name.

    It is basicSprayGranuleCloud: the stock colliding kinematic cloud whose
    parcels carry the liquid fraction alpha (SprayGranuleParcel), so that
    every contact, also across processors, knows both particles' alpha for
    the effective cohesion of eqs. 15-16 (setParcelAlpha, declared here
    too, sets it).

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleCloud_H
#define sprayGranuleCloud_H

#include "basicSprayGranuleCloud.H"

namespace Foam
{
    typedef basicSprayGranuleCloud sprayGranuleCloud;
}

#include "setParcelAlpha.H"

#endif
