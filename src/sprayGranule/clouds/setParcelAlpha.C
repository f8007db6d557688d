/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "setParcelAlpha.H"
#include "volFields.H"
#include "interpolation.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::setParcelAlpha
(
    sprayGranuleCloud& cloud,
    const volScalarField& alpha
)
{
    // Parcels injected during the coming evolve take their first alpha
    // from this field (SprayGranuleParcel::move)
    sprayGranuleCloud::parcelType::alphaName = alpha.name();

    autoPtr<interpolation<scalar>> interp =
        interpolation<scalar>::New("cellPoint", alpha);

    for (sprayGranuleCloud::parcelType& p : cloud)
    {
        // The real parcels' topology is valid here (not referred copies),
        // so the tet-based interpolation is exact and cheap
        const scalar a =
            interp->interpolate(p.coordinates(), p.currentTetIndices());

        p.alpha() = min(max(a, scalar(0)), scalar(1));
    }
}


// ************************************************************************* //
