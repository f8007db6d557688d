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

// GCC 12 at -O3 sees List<bool>(nCells) in OpenFOAM's
// InteractionLists::buildInteractionLists and warns that a negative label
// could exceed the object size: a known false positive in code we do not
// own, silenced for this translation unit only
#pragma GCC diagnostic ignored "-Walloc-size-larger-than="

#include "basicSprayGranuleCloud.H"

#include "makeParcelCollisionModels.H"
#include "makeParcelStochasticCollisionModels.H"
#include "makeParcelSurfaceFilmModels.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParcelCollisionModels(basicSprayGranuleCloud);
makeParcelStochasticCollisionModels(basicSprayGranuleCloud);
makeParcelSurfaceFilmModels(basicSprayGranuleCloud);

// ************************************************************************* //
