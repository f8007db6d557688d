/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Registers the packing-density cloud function (type 'packingDensity')
    for the project's cloud type.

\*---------------------------------------------------------------------------*/

#include "sprayGranuleCloud.H"
#include "PackingDensity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeCloudFunctionObjectType(PackingDensity, sprayGranuleCloud);

// ************************************************************************* //
