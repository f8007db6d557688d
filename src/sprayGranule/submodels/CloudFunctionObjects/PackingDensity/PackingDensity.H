/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::PackingDensity

Description
    Cloud function object: the granule's packing density (section 2.6 of
    Breinlinger et al. 2015) at every write time, so that a run shows how
    the granule compacts while it dries. The same code as granuleAnalysis
    (src/sprayGranule/granuleGeometry): the sum of the particle volumes over
    the volume of the convex hull of the centres shifted outwards by
    shiftFactor*r; with profile on, also the Voronoi radial profile and the
    extents of the dense shell and the porous core (threshold rule in
    granuleGeometry.H). One particle per parcel (nParticle 1) is assumed:
    the hull is of the parcels' centres and the volumes of their diameters.

    In parallel the parcels are gathered on the master, which computes and
    writes; the other ranks only send. Fewer than minParticles parcels (for
    instance before the injection): the row is skipped.

    The last two columns are the largest cluster of touching particles
    (granuleGeometry::largestCluster: |x_i - x_j| < (1 + clusterTolerance)
    (r_i + r_j)) and its packing density: the granule without the particles
    that came off it, meaningful once the granule is dry (the particles of
    the wet suspension float apart).

    Output: postProcessing/lagrangian/<cloud>/<name>/packingDensity.dat,
    one row per write time (appended on a restart):
        time N packingDensity hullVolume particleVolume outerRadius
        coreRadius shellThickness

Usage
    In <cloud>Properties:
    \verbatim
    cloudFunctions
    {
        packingDensity1
        {
            type            packingDensity;
            shiftFactor     0.5;      // hull points out by s*r
            shiftMethod     normal;   // or radial
            profile         true;     // Voronoi shell/core too
            threshold       0.75;     // dense: >= t x densest shell
            minParticles    4;
        }
    }
    \endverbatim

    \table
        Property     | Description                             | Required | Default
        shiftFactor  | outward shift of hull points in radii, 0..2 | no | 0.5
        shiftMethod  | normal or radial (granuleGeometry.H)    | no  | normal
        profile      | compute shell and core (Voronoi)        | no  | false
        threshold    | dense-shell threshold (0 < t < 1)       | no  | 0.75
        clusterTolerance | touching (largest cluster): gap < f (r_i + r_j) | no | 0.02
        minParticles | fewest parcels for a row                | no  | 4
    \endtable

SourceFiles
    PackingDensity.C
    makePackingDensity.C

\*---------------------------------------------------------------------------*/

#ifndef PackingDensity_H
#define PackingDensity_H

#include "CloudFunctionObject.H"
#include "OFstream.H"
#include "granuleGeometry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class PackingDensity Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class PackingDensity
:
    public CloudFunctionObject<CloudType>
{
    // Private Data

        typedef typename CloudType::parcelType parcelType;

        //- Hull shift, wall, profile and threshold settings
        granuleGeometry::analysisOptions opts_;

        //- Also compute the Voronoi profile, shell and core
        bool profile_;

        //- Fewest parcels for a row [-]
        label minParticles_;

        //- The time series (master only)
        autoPtr<OFstream> filePtr_;


protected:

    // Protected Member Functions

        //- Compute and write one row
        virtual void write();


public:

    //- Runtime type information
    TypeName("packingDensity");


    // Constructors

        //- Construct from dictionary
        PackingDensity
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        PackingDensity(const PackingDensity<CloudType>& pd);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new PackingDensity<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~PackingDensity() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "PackingDensity.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
