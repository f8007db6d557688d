/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::cloudExtremes

Description
    The extremes of a cloud that set the collision sub-step: smallest radius
    and mass, largest density and largest surface speed |U| + |omega| r,
    reduced over all processors. Every processor must construct it (it
    communicates), also those without parcels.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef cloudExtremes_H
#define cloudExtremes_H

#include "scalar.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Struct cloudExtremes Declaration
\*---------------------------------------------------------------------------*/

struct cloudExtremes
{
    //- True if any processor has a parcel
    bool any;

    //- Smallest radius [m]
    scalar rMin;

    //- Smallest parcel mass [kg]
    scalar mMin;

    //- Largest density [kg/m^3]
    scalar rhoMax;

    //- Largest surface speed |U| + |omega| r [m/s]
    scalar vMax;

    template<class CloudType>
    explicit cloudExtremes(const CloudType& cloud)
    :
        any(cloud.size() > 0),
        rMin(VGREAT),
        mMin(VGREAT),
        rhoMax(0),
        vMax(0)
    {
        for (const typename CloudType::parcelType& p : cloud)
        {
            const scalar r = 0.5*p.d();
            rMin = min(rMin, r);
            mMin = min(mMin, p.mass());
            rhoMax = max(rhoMax, p.rho());
            vMax = max(vMax, mag(p.U()) + mag(p.omega())*r);
        }
        reduce(any, orOp<bool>());
        reduce(rMin, minOp<scalar>());
        reduce(mMin, minOp<scalar>());
        reduce(rhoMax, maxOp<scalar>());
        reduce(vMax, maxOp<scalar>());
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
