/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "correctCloudDrag.H"
#include "GranularCollision.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::correctCloudDrag(sprayGranuleCloud& cloud, const volVectorField& U)
{
    // An inactive cloud (solution { active false; }) builds no submodels
    if (!cloud.solution().active())
    {
        return;
    }

    auto* enginePtr =
        dynamic_cast<GranularCollision<sprayGranuleCloud>*>
        (
            &cloud.collision()
        );

    if (enginePtr)
    {
        enginePtr->correctDragVelocities(U);
    }
}


// ************************************************************************* //
