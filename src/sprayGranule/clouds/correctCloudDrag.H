/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Function
    Foam::correctCloudDrag

Description
    Closes the momentum exchange of the semi-implicit drag coupling
    (sourceTerms { schemes { U semiImplicit 1; } }) after the carrier's
    velocity has been solved: with the fast DEM engine granularCollision,
    the carrier's momentum equation holds the implicit term
    -UCoeff/(V dt) (U - U^n) with UCoeff = sum m (1 - exp(-Sp dt/m)), the
    momentum the parcels of the cell would exchange per unit change of the
    carrier's velocity; this function gives each parcel its share,
    dv = (1 - exp(-Sp dt/m)) (U - U^n) at its cell, so that what the
    carrier loses the particles gain (validation/momentum).
    Explicit drag coupling is exact by itself but unstable once a cell's
    fluid relaxes faster than a fluid step against its particles' drag
    (light gas cells, or liquid with many particles per cell); this keeps
    the implicit coupling's stability without its momentum defect.
    Does nothing for other collision models or an explicit coupling.

SourceFiles
    correctCloudDrag.C

\*---------------------------------------------------------------------------*/

#ifndef correctCloudDrag_H
#define correctCloudDrag_H

#include "sprayGranuleCloud.H"
#include "volFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Give the parcels their share of the carrier's velocity change (see above)
void correctCloudDrag(sprayGranuleCloud& cloud, const volVectorField& U);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
