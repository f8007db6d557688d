/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "noEvaporation.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace evaporationModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(evaporationModel, none, dictionary);
}
}
