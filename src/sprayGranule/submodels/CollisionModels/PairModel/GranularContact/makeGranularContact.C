/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Registers the pair model GranularContact for the project's cloud type
    (clouds/sprayGranuleCloud.H). The PairModel selection table itself
    comes with the cloud type.

\*---------------------------------------------------------------------------*/

#include "sprayGranuleCloud.H"
#include "GranularContact.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makePairModelType(GranularContact, sprayGranuleCloud);

// ************************************************************************* //
