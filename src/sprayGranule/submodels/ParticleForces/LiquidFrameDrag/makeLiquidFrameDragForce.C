/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Registers the drag in the liquid's frame (type 'liquidFrameDrag') for
    the project's cloud type.

\*---------------------------------------------------------------------------*/

#include "sprayGranuleCloud.H"
#include "LiquidFrameDragForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParticleForceModelType(LiquidFrameDragForce, sprayGranuleCloud);

// ************************************************************************* //
