/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::SprayGranuleParcel

Description
    A parcel layer that carries the liquid fraction alpha at the particle,
    for the effective wet/dry cohesion of eqs. 15-16 of Breinlinger et al.
    (2015): every contact needs alpha_ij = (alpha_i + alpha_j)/2, also when
    particle j lives on another processor.

    A new parcel (injected, or read from a cloud without an alpha field)
    starts with alpha = -1, "not set"; on its first move, which comes before
    its first collision (OpenFOAM moves every injected parcel once), it
    takes the cell value of the registered field named alphaName
    (setParcelAlpha records the name; default "alpha.water"; 0 if there is
    no such field). Without this an injected parcel would see dry cohesion
    for its first fluid step, and the jump of omega at the next step puts
    energy into resting cohesive contacts.

    Carrying alpha with the parcel makes that work everywhere: the parcel's
    stream operator sends it with every parcel that crosses a processor
    boundary and with every referred copy PairCollision sends for
    inter-processor contacts, and readFields/writeFields store it as the
    lagrangian field "alpha" (restart, post-processing). It is set once per
    fluid step from the interpolated alpha field (setParcelAlpha.H), so
    within a fluid step all collision sub-cycles see the same alpha, which
    is consistent with alpha being frozen over the cloud's evolution.

    Template layer over any colliding parcel, like MPPICParcel over
    KinematicParcel; basicSprayGranuleParcel is
    SprayGranuleParcel<CollidingParcel<KinematicParcel<particle>>>.

SourceFiles
    SprayGranuleParcelI.H
    SprayGranuleParcel.C
    SprayGranuleParcelIO.C

\*---------------------------------------------------------------------------*/

#ifndef SprayGranuleParcel_H
#define SprayGranuleParcel_H

#include "particle.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward declarations
template<class ParcelType>
class SprayGranuleParcel;

template<class ParcelType>
Ostream& operator<<
(
    Ostream&,
    const SprayGranuleParcel<ParcelType>&
);


/*---------------------------------------------------------------------------*\
                     Class SprayGranuleParcel Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class SprayGranuleParcel
:
    public ParcelType
{
protected:

    // Protected data

        //- Liquid fraction at the particle (1 in the liquid) [-]
        scalar alpha_;


public:

    //- Use the base tracking data
    typedef typename ParcelType::trackingData trackingData;


    // Static data members

        //- Runtime type information
        TypeName("SprayGranuleParcel");

        //- Name of the field new parcels take their first alpha from
        static word alphaName;

        //- String representation of properties
        AddToPropertyList
        (
            ParcelType,
            " alpha"
        );


    // Constructors

        //- Construct from mesh, coordinates and topology; alpha not set
        inline SprayGranuleParcel
        (
            const polyMesh& mesh,
            const barycentric& coordinates,
            const label celli,
            const label tetFacei,
            const label tetPti
        );

        //- Construct from a position and a cell, searching for the rest of
        //  the topology (the injectors' constructor); alpha not set
        inline SprayGranuleParcel
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli
        );

        //- Construct from Istream (parallel transfer, referral, reading)
        SprayGranuleParcel
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct as a copy
        SprayGranuleParcel(const SprayGranuleParcel& p);

        //- Construct as a copy
        SprayGranuleParcel(const SprayGranuleParcel& p, const polyMesh& mesh);

        //- Construct and return a (basic particle) clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new SprayGranuleParcel(*this));
        }

        //- Construct and return a (basic particle) clone
        virtual autoPtr<particle> clone(const polyMesh& mesh) const
        {
            return autoPtr<particle>(new SprayGranuleParcel(*this, mesh));
        }

        //- Factory class to read-construct particles used for parallel
        //  transfer
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<SprayGranuleParcel<ParcelType>> operator()
            (
                Istream& is
            ) const
            {
                return autoPtr<SprayGranuleParcel<ParcelType>>
                (
                    new SprayGranuleParcel<ParcelType>(mesh_, is, true)
                );
            }
        };


    // Member Functions

        // Access

            //- The liquid fraction at the particle [-]
            inline scalar alpha() const;

            //- Non-const access to the liquid fraction [-]
            inline scalar& alpha();


        // Tracking

            //- Move the parcel; a parcel without alpha first takes the cell
            //  value of the alphaName field
            template<class TrackCloudType>
            bool move
            (
                TrackCloudType& cloud,
                trackingData& td,
                const scalar trackTime
            );


        // I-O

            //- Read the fields (alpha is optional: a stock colliding cloud
            //  can be restarted as this one, alpha is then not set)
            template<class CloudType>
            static void readFields(CloudType& c);

            //- Write the fields
            template<class CloudType>
            static void writeFields(const CloudType& c);

            //- Write individual parcel properties to stream
            void writeProperties
            (
                Ostream& os,
                const wordRes& filters,
                const word& delim,
                const bool namesOnly = false
            ) const;

            //- Read particle fields as objects from the obr registry
            template<class CloudType>
            static void readObjects(CloudType& c, const objectRegistry& obr);

            //- Write particle fields as objects into the obr registry
            template<class CloudType>
            static void writeObjects(const CloudType& c, objectRegistry& obr);


    // Ostream Operator

        friend Ostream& operator<< <ParcelType>
        (
            Ostream&,
            const SprayGranuleParcel<ParcelType>&
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "SprayGranuleParcelI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SprayGranuleParcel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
