/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Description
    Type names of the parcel that carries alpha and of its Cloud.

\*---------------------------------------------------------------------------*/

#include "basicSprayGranuleParcel.H"
#include "Cloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(basicSprayGranuleParcel, 0);
    defineTemplateTypeNameAndDebug(Cloud<basicSprayGranuleParcel>, 0);
}

// ************************************************************************* //
