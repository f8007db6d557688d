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

    const word deposition
    (
        sprayGranule::readChoiceOrDefault
        (
            dict, "deposition",
            {"cell", "massWeighted", "rigidLiquid", "liquidBody", "none"},
            "massWeighted"
        )
    );
    massWeighted = (deposition == "massWeighted");
    rigidLiquid = (deposition == "rigidLiquid");
    liquidBody = (deposition == "liquidBody");
    none = (deposition == "none");
    alphaName = dict.getOrDefault<word>("alpha", "alpha.water");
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

    if ((rigidLiquid || liquidBody || none) && torque)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'deposition rigidLiquid' and 'torque cells' in "
            << dict.name() << ": the rigid deposition keeps the reactions'"
            << " torque exactly; use 'torque none'" << exit(FatalIOError);
    }
}


// ************************************************************************* //
