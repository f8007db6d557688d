/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
inline Foam::SprayGranuleParcel<ParcelType>::SprayGranuleParcel
(
    const polyMesh& mesh,
    const barycentric& coordinates,
    const label celli,
    const label tetFacei,
    const label tetPti
)
:
    ParcelType(mesh, coordinates, celli, tetFacei, tetPti),
    alpha_(-1)
{}


template<class ParcelType>
inline Foam::SprayGranuleParcel<ParcelType>::SprayGranuleParcel
(
    const polyMesh& mesh,
    const vector& position,
    const label celli
)
:
    ParcelType(mesh, position, celli),
    alpha_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
inline Foam::scalar Foam::SprayGranuleParcel<ParcelType>::alpha() const
{
    return alpha_;
}


template<class ParcelType>
inline Foam::scalar& Foam::SprayGranuleParcel<ParcelType>::alpha()
{
    return alpha_;
}


// ************************************************************************* //
