/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Function
    Foam::setParcelAlpha

Description
    Sets every parcel's alpha (SprayGranuleParcel) from the liquid fraction
    field by cellPoint interpolation at the parcel's position, clipped to
    [0, 1] (cellPoint can overshoot slightly near a sharp interface, and
    eqs. 15-16 are defined on [0, 1]). The effective cohesion of each
    contact (eqs. 15-16) then uses the mean of the two parcels' alpha, also
    for contacts across processors, because alpha travels with the parcel.

    Call it once per fluid step, before the cloud evolves: the interpolator
    is rebuilt at every call because cellPoint caches the point field of
    alpha.

Usage
    \verbatim
        #include "setParcelAlpha.H"
        ...
        setParcelAlpha(cloud, alpha1);
        cloud.evolve();
    \endverbatim

SourceFiles
    setParcelAlpha.C

\*---------------------------------------------------------------------------*/

#ifndef setParcelAlpha_H
#define setParcelAlpha_H

#include "sprayGranuleCloud.H"
#include "volFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Set each parcel's alpha from the cellPoint-interpolated field
void setParcelAlpha(sprayGranuleCloud& cloud, const volScalarField& alpha);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
