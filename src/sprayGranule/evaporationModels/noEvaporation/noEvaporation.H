/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::evaporationModels::none

Description
    No evaporation. The solver skips the source entirely (active() is false),
    so a case without drying costs nothing extra.

Usage
    \verbatim
    evaporationModel none;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef noEvaporation_H
#define noEvaporation_H

#include "evaporationModel.H"

namespace Foam
{
namespace evaporationModels
{

class none
:
    public evaporationModel
{
public:

    TypeName("none");

    none
    (
        const IOdictionary& dict,
        const volScalarField& alpha1,
        const dimensionedScalar& rhoLiquid
    )
    :
        evaporationModel(dict, alpha1, rhoLiquid)
    {}

    virtual ~none() = default;
};

} // End namespace evaporationModels
} // End namespace Foam

#endif
