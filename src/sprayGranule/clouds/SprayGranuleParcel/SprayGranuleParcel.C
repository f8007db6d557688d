/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "SprayGranuleParcel.H"
#include "volFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class ParcelType>
Foam::word Foam::SprayGranuleParcel<ParcelType>::alphaName("alpha.water");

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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
template<class TrackCloudType>
bool Foam::SprayGranuleParcel<ParcelType>::move
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    if (alpha_ < 0)
    {
        // The cell value: exact enough for the one step until the next
        // setParcelAlpha, and valid for any parcel on its own processor
        const volScalarField* alphaPtr =
            this->mesh().template findObject<volScalarField>(alphaName);

        alpha_ =
            alphaPtr
          ? min(max((*alphaPtr)[this->cell()], scalar(0)), scalar(1))
          : 0;
    }

    return ParcelType::move(cloud, td, trackTime);
}


// * * * * * * * * * * * * * * IOStream operators  * * * * * * * * * * * * * //

#include "SprayGranuleParcelIO.C"

// ************************************************************************* //
