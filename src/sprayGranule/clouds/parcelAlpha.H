/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Function
    Foam::parcelAlpha

Description
    The liquid fraction alpha a parcel carries (SprayGranuleParcel), for the
    effective cohesion of eqs. 15-16 (alpha = 1 in the liquid).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef parcelAlpha_H
#define parcelAlpha_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The alpha a parcel carries; a parcel that has never moved (alpha not
//  yet set, -1) counts as dry
template<class ParcelType>
inline scalar parcelAlpha(const ParcelType& p)
{
    return max(p.alpha(), scalar(0));
}


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
