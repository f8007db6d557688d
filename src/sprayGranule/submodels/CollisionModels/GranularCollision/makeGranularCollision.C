/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Registers the collision model GranularCollision (the fast DEM engine)
    for the project's cloud type (clouds/sprayGranuleCloud.H). The
    CollisionModel selection table itself comes with the cloud type.

\*---------------------------------------------------------------------------*/

#include "sprayGranuleCloud.H"
#include "GranularCollision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeCollisionModelType(GranularCollision, sprayGranuleCloud);

// ************************************************************************* //
