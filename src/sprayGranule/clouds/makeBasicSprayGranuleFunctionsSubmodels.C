/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Selection tables and stock submodels for basicSprayGranuleCloud, made
    with OpenFOAM's macros as in
    parcels/derived/basicKinematicCollidingParcel/
    makeBasicKinematicCollidingParcelSubmodels.C. Split into a few files
    only to keep each compilation small (the whole set is one of
    OpenFOAM's slowest translation units).

\*---------------------------------------------------------------------------*/

#include "basicSprayGranuleCloud.H"

#include "makeParcelCloudFunctionObjects.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParcelCloudFunctionObjects(basicSprayGranuleCloud);

// ************************************************************************* //
