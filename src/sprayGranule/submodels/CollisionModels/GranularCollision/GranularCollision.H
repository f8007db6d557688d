/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::GranularCollision

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    Fast DEM engine for the contact law of section 2.2 of Breinlinger et al.
    (2015) (eqs. 7-10, 15-16): the same pure functions of contactLaws/ as the
    pair model granularContact, evaluated on contiguous arrays instead of
    through PairCollision's interaction lists, serial or parallel.

    This class is the engine's face to the cloud: in each fluid step
    nSubCycles() records every parcel's start state (and returns 1: the
    stock sub-cycling is not used), the parcels are tracked once through
    the mesh, and collide() runs the DEM sub-steps from the start states
    (demIntegrator), then puts every parcel where the DEM says, with the
    DEM velocity and its contact histories in its collision records, and
    hands the carrier the coupled impulses along the DEM path. How and why,
    step by step: doc/granularCollision.md.

    Files: GranularCollisionState.C (start states, gathering, the parcels'
    write-back), GranularCollisionRecords.C (collision records <-> contact
    histories), GranularCollisionCoupling.C (the carrier's momentum source
    and drag shares, parcels that finish their move on another processor);
    engine/ the sub-steps on arrays (demIntegrator, verletList,
    particleHalo, wallPlanes, linearisedSurface).

    One parcel is one particle (nParticle is ignored), radius d/2.

Usage
    In constant/<cloud>Properties:
    \verbatim
    subModels
    {
        collisionModel granularCollision;

        granularCollisionCoeffs
        {
            E           1e7;    // Young's modulus [Pa]
            nu          0.3;    // Poisson's ratio [-]
            gamma       0.3;    // normal damping, eq. 8 [Pa s]
            kappa       1e3;    // tangential stiffness, eq. 10 [N/m]
            mu          2;      // friction coefficient [-]
            omegaWet    20e3;   // omega_i in the liquid [N/m^2]
            omegaDry    150e3;  // omega_o outside [N/m^2]
            collisionResolutionSteps 50;  // optional
            cohesionArea current;         // or maximum (optional)

            skin        2e-6;   // Verlet skin [m] (optional)
            minSubSteps 1;      // optional
            maxSubSteps 100000; // optional
            adaptiveSubSteps no; // optional
            rayleighFraction 0.2; // optional, adaptive only (default: none)
            dampingResolutionSteps 1.25; // optional, adaptive only
            walls       none;   // or planes
            wallCoeffs          // optional, walls planes only
            {
                // the same keywords as above; default: the pair values
            }
        }
    }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        E, nu, gamma, kappa, mu, omegaWet, omegaDry | the law's coefficients (contactLawCoeffs) | yes |
        collisionResolutionSteps | steps per Hertz contact time | no | 50
        cohesionArea | current or maximum (contactLawCoeffs) | no | current
        skin        | Verlet skin [m], > 0                 | no  | 0.1 d_max
        minSubSteps | fewest DEM sub-steps per fluid step  | no  | 1
        maxSubSteps | most DEM sub-steps per fluid step    | no  | 1000000
        adaptiveSubSteps | step from the current contacts  | no  | no
        rayleighFraction | largest step / Rayleigh time (adaptive) | no | none
        dampingResolutionSteps | steps per damping time of eq. 8, 1.25 to 1e6 (adaptive) | no | 1.25
        walls       | none or planes (flat wall patches)   | no  | none
        wallCoeffs  | particle-wall coefficients           | no  | the pair ones
    \endtable

SourceFiles
    GranularCollision.C
    GranularCollisionState.C
    GranularCollisionRecords.C
    GranularCollisionCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef GranularCollision_H
#define GranularCollision_H

#include "CollisionModel.H"
#include "contactLawCoeffs.H"
#include "subCycleChoice.H"
#include "demIntegrator.H"
#include <unordered_map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType> class CapillaryForce;
template<class CloudType> class LiquidFrameDragForce;

/*---------------------------------------------------------------------------*\
                      Class GranularCollision Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class GranularCollision
:
    public CollisionModel<CloudType>
{
    // Private types

        typedef typename CloudType::parcelType parcelType;

        //- Start state of a parcel at the beginning of the fluid step (its
        //  angular velocity is the parcel's: the tracking between does not
        //  change it, nSubCycles zeroes the torque of its half-steps)
        struct startState
        {
            vector x;
            vector U;

            //- Contact force and torque of the last sub-step before, which
            //  the first half-step uses (as the stock leapfrog does)
            vector f;
            vector torque;

            //- The ParticleForces at the start, linearised as
            //  F(v) = Fexp - Sp v (KinematicParcel's Su + Sp (Uc - v)):
            //  all explicit parts, Sp Uc included [N]
            vector Fexp;

            //- The coupled explicit part (for the carrier's UTrans) [N]
            vector FcExp;

            //- The implicit coefficient Sp (coupled forces only, as in
            //  KinematicParcel::calcVelocity) [kg/s]
            scalar Sp;

            //- The capillary force's depth of the centre below the
            //  liquid surface [m] (+-GREAT: none) and the unit normal
            //  into the liquid at the start (linearisedSurface)
            scalar capDepth;
            vector capNormal;
        };

        //- A parcel whose move to its DEM position goes on on another
        //  processor, with its coupled impulse and drag share
        struct leavingParcel
        {
            label i;
            parcelType* p;
            vector remaining;
            vector J;
            vector K;
            scalar dragShare;
        };


    // Private data

        //- The law's checked coefficients (pairs) and their sub-cycles
        contactLawCoeffs coeffs_;
        subCycleChoice steps_;

        //- The sub-steps on arrays, with the walls and step bounds
        demIntegrator dem_;

        //- Adapt the sub-step within the fluid step to the current Hertz
        //  contact time at the largest relative normal speed
        bool adaptive_;

        //- True once the first fluid step has been done
        bool started_;

        //- Semi-implicit drag: the carrier's coefficient m (1 - exp(-Sp
        //  dt/m)) with the particles' share handed back after the fluid
        //  solve (true, cloudCoupling's 'drag conservative'), or the stock
        //  Sp dt and no share ('drag stock': steadier, not momentum-exact)
        bool dragConservative_;

        //- Largest radius over all processors in this fluid step [m]
        scalar rMaxAll_;

        //- The carrier's momentum source before the tracking step
        //  (injection moves new parcels through the mesh before
        //  nSubCycles(); their share stays in UTrans) [kg m/s]
        mutable vectorField UTrans0_;

        //- Drag relaxation share f = 1 - exp(-Sp dt/m) of every parcel in
        //  the last collide(), by identity (semi-implicit drag only)
        std::unordered_map<std::uint64_t, scalar> dragShare_;

        //- Start states by identity, recorded in nSubCycles()
        mutable std::unordered_map<std::uint64_t, startState> start_;

        //- Array index of each parcel by identity (this fluid step)
        std::unordered_map<std::uint64_t, label> index_;


        // Statistics

            //- Sub-steps and particle-steps done in the run
            label nSubSteps_;
            scalar nParticleSteps_;

            //- Wall-clock and CPU time spent in collide() [s] (on a shared
            //  machine the CPU time is the fair measure)
            scalar demTime_;
            scalar demCpuTime_;

            //- Largest bytes per own particle the engine's own data held
            //  (arrays, lists, halos, maps; not the mesh or the cloud)
            scalar memoryPerParticle_;


    // Private Member Functions

        // Start states and write-back (GranularCollisionState.C)

            //- The cloud's capillary force (nullptr without one); passes
            //  its coefficients to the linearised surface
            const CapillaryForce<typename CloudType::kinematicCloudType>*
            findCapillaryForce() const;

            //- The cloud's drag in the liquid's frame (nullptr without one)
            const LiquidFrameDragForce<typename CloudType::kinematicCloudType>*
            findFrameDrag() const;

            //- Parallel: send the start states of parcels that the tracking
            //  step moved to another processor after them
            void exchangeStartStates(const CloudType& cloud) const;

            //- The parcels into the engine's arrays, each restarted from its
            //  start state; returns the parcels in array order
            List<parcelType*> gather(CloudType& cloud);

            //- Move every parcel to its DEM position (the short track from
            //  its tracked one) with the DEM velocity and rotation; those
            //  whose move stops on a processor patch are returned, those
            //  the patch interaction lets escape at a wall collected
            DynamicList<leavingParcel> writeBack
            (
                const UList<parcelType*>& parcels,
                const scalar deltaT,
                label& nStopped,
                DynamicList<parcelType*>& escaped
            );

            //- A parcel whose move to its DEM position stopped on a wall
            //  face: the cloud's patch interaction (rebound, stick, escape)
            //  acts on its DEM velocity as on a tracked parcel's. False if
            //  the model leaves the wall alone (patchInteractionModel none)
            bool hitWall
            (
                parcelType& p,
                const scalar deltaT,
                DynamicList<parcelType*>& escaped
            );


        // Collision records (GranularCollisionRecords.C)

            //- The contact histories from the parcels' records, pending
            //  for the list's first build (granularContact's convention:
            //  the record of i about j holds the history with I = i)
            void readRecords(const UList<parcelType*>& parcels);

            //- The histories of the current contacts into the records
            void writeRecords(const UList<parcelType*>& parcels);


        // The carrier (GranularCollisionCoupling.C)

            //- The moment of the coupled impulses about their cells'
            //  centres, <cloud>:UTransMoment [kg m^2/s] (found, or made and
            //  registered): the solver restores the torque that UTrans's
            //  cell average loses (couplingTorque.H)
            vectorField& uTransMoment() const;

            //- Replace the tracking step's UTrans with the impulses along
            //  the DEM path; the semi-implicit drag's coefficient and
            //  shares (parcels in leaving are deposited where they go)
            void couple
            (
                const UList<parcelType*>& parcels,
                const UList<leavingParcel>& leaving,
                const scalar deltaT
            );

            //- Parallel: send the leaving parcels to their neighbours,
            //  which finish the move and deposit their impulse and share
            void transferParcels
            (
                DynamicList<leavingParcel>& leaving,
                label& nStopped,
                DynamicList<parcelType*>& escaped
            );

            //- The drag share is handed back after the fluid solve
            bool dragShares() const;


        //- The fixed sub-step count for the fluid step (pairs and walls)
        label nSubSteps() const;

        //- The adaptive step's bounds from the cloud's extremes
        demIntegrator::adaptiveBounds adaptiveBounds() const;

        //- Print the fluid step's sub-steps and the DEM time so far
        void report
        (
            const demIntegrator::stepReport& s,
            const label n,
            const scalar elapsed
        ) const;


public:

    //- Runtime type information
    TypeName("granularCollision");


    // Constructors

        //- Construct from components
        GranularCollision(const dictionary& dict, CloudType& owner);

        //- Construct copy
        GranularCollision(const GranularCollision<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<CollisionModel<CloudType>> clone() const
        {
            return autoPtr<CollisionModel<CloudType>>
            (
                new GranularCollision<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~GranularCollision();


    // Member Functions

        //- Record the start state of the fluid step and return 1: the
        //  sub-steps are done inside collide()
        virtual label nSubCycles() const;

        //- All the DEM sub-steps of the fluid step, then the write-back
        virtual void collide();

        //- With the drag coupled semi-implicitly (sourceTerms U
        //  semiImplicit): give every parcel the share of the carrier's
        //  velocity change over the fluid step that the carrier's implicit
        //  drag term took from it, dv = f (U - U.oldTime()) at its cell,
        //  f = 1 - exp(-Sp dt/m) (couple() put f m into UCoeff). The
        //  momentum exchange is then exact; call after the fluid solve
        void correctDragVelocities(const volVectorField& U);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "GranularCollision.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
