/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "cloudCouplingCoeffs.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudCouplingCoeffs::cloudCouplingCoeffs
(
    const dictionary& cloudProperties
)
{
    const dictionary dict(cloudProperties.subOrEmptyDict("coupling"));

    massWeighted =
        sprayGranule::readChoiceOrDefault
        (
            dict, "deposition", {"cell", "massWeighted"}, "massWeighted"
        ) == "massWeighted";
    forceInFaces =
        sprayGranule::readChoiceOrDefault
        (
            dict, "forceIn", {"cells", "faces"}, "faces"
        ) == "faces";
    torque =
        sprayGranule::readChoiceOrDefault
        (
            dict, "torque", {"none", "cells"}, "none"
        ) == "cells";
    conservativeDrag =
        sprayGranule::readChoiceOrDefault
        (
            dict, "drag", {"conservative", "stock"}, "conservative"
        ) == "conservative";
}


// ************************************************************************* //
