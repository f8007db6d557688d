/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::cloudCouplingCoeffs

Description
    The choices of the cloud's coupling (eq. 11) from the 'coupling'
    sub-dictionary of the cloud's properties, read and checked once for
    cloudCoupling (the carrier's side) and the DEM engine (the drag share).
    Their meaning: cloudCoupling.H.

SourceFiles
    cloudCouplingCoeffs.C

\*---------------------------------------------------------------------------*/

#ifndef cloudCouplingCoeffs_H
#define cloudCouplingCoeffs_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class cloudCouplingCoeffs Declaration
\*---------------------------------------------------------------------------*/

struct cloudCouplingCoeffs
{
    //- Spread each reaction by mass over its cell's neighbourhood
    //  (deposition massWeighted) or keep it in its cell (cell)
    bool massWeighted;

    //- The reactions' total force and torque as a rigid acceleration of
    //  the liquid (deposition rigidLiquid)
    bool rigidLiquid;

    //- The reactions stay with the liquid body of the drag in the liquid's
    //  frame; the VoF liquid is not driven (deposition liquidBody)
    bool liquidBody;

    //- The reactions are held by the drop's frame; the VoF liquid is not
    //  driven (deposition none)
    bool none;

    //- The liquid volume fraction field of rigidLiquid
    word alphaName;

    //- The particles' impulse in the face fluxes (forceIn faces) or in
    //  the momentum matrix (cells)
    bool forceInFaces;

    //- Restore the reactions' moment about their cells' centres (torque
    //  cells) or not (none)
    bool torque;

    //- The engine's semi-implicit drag share: exact (drag conservative) or
    //  OpenFOAM's Sp dt (stock)
    bool conservativeDrag;

    //- Read from the cloud's properties (every entry optional); refuse the
    //  keywords that used to live in controlDict
    explicit cloudCouplingCoeffs(const dictionary& cloudProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
