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

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleCloud_H
#define sprayGranuleCloud_H

#include "basicKinematicCollidingCloud.H"

namespace Foam
{
    typedef basicKinematicCollidingCloud sprayGranuleCloud;
}

#endif
