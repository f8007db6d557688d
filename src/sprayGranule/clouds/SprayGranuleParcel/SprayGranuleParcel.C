/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "SprayGranuleParcel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::SprayGranuleParcel<ParcelType>::SprayGranuleParcel
(
    const SprayGranuleParcel<ParcelType>& p
)
:
    ParcelType(p),
    alpha_(p.alpha_)
{}


template<class ParcelType>
Foam::SprayGranuleParcel<ParcelType>::SprayGranuleParcel
(
    const SprayGranuleParcel<ParcelType>& p,
    const polyMesh& mesh
)
:
    ParcelType(p, mesh),
    alpha_(p.alpha_)
{}


// * * * * * * * * * * * * * * IOStream operators  * * * * * * * * * * * * * //

#include "SprayGranuleParcelIO.C"

// ************************************************************************* //
