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
    through PairCollision's interaction lists and barycentric positions.

    One fluid step of the cloud (CollidingCloud::motion) with this model:
    -# nSubCycles(), which motion calls before any tracking, records every
       parcel's start state (position, velocity, angular velocity, and the
       contact force and torque of the last sub-step, which the first
       half-step uses as the stock leapfrog does) under its identity
       (origProc, origId), zeroes f and torque so that the leapfrog
       half-steps of CollidingParcel::move do nothing, and returns 1: the
       stock sub-cycling is not used;
       nSubCycles() also evaluates the ParticleForces (gravity, drag,
       capillary, ...) once per parcel at its start position, linearised as
       KinematicParcel does, F(v) = Su + Sp (Uc - v);
    -# the parcels are tracked once through the mesh with their start
       velocity (KinematicParcel::move, which also applies the forces and
       fills UTrans: both are overwritten below);
    -# collide() gathers the parcels into arrays, restarts each particle
       from its start state and runs all the DEM sub-steps on the arrays:
       velocity Verlet with the contact forces of the law plus the fluid
       force Su + Sp (Uc - v), its explicit part frozen at the start of
       the fluid step and its implicit part (Stokes drag) integrated
       implicitly in each half-step, so a drag relaxation time far below
       the sub-step stays stable; a Verlet neighbour list built on a cell
       list is rebuilt only when a particle moved more than half the skin;
       with a coupled cloud, UTrans is replaced by minus the coupled
       impulse each particle received along its DEM path, so the carrier
       gets exactly the momentum the particles lost;
    -# every parcel is then moved by the small difference between the DEM
       end position and its tracked position (particle::track with zero
       step fraction: the same cell or a neighbour), gets the DEM velocity
       and angular momentum, and its collision records receive the
       tangential histories of its current contacts (with granularContact's
       convention: A's record about B holds xi_AB, B's holds -xi_AB), so a
       restart, or a switch to pairCollision + granularContact, keeps them.
    f and torque keep the last sub-step's contact force and torque for
    output; U and the angular momentum are offset by minus the half-step
    that CollidingParcel::move applies after collide(), so that the parcel
    ends the fluid step with the DEM velocity exactly.

    Why this hook: CollidingCloud::motion tracks before it calls collide(),
    so the DEM cannot run before the one tracking step of the fluid step.
    Tracking with the start velocity and correcting by a short track keeps
    the coupling of the stock parcel (drag against the carrier, UTrans) and
    puts the parcel where the DEM says. The cost is one short track per
    parcel per fluid step, against one full track plus an interaction-list
    pass per sub-step in the stock path.

    Tangential histories live per neighbour-list entry and are carried
    across list rebuilds by a hash on the pair; between fluid steps they
    live in the parcels' collision records. Walls are infinite planes, one
    per distinct (normal, offset) of the mesh's wall faces (walls planes:
    exact for a convex domain of flat walls, such as a box), or none; their
    history lives in the parcels' wall records, keyed like granularWall's.

    The sub-step count is the same as granularContact's (the Hertz contact
    time of the smallest pair at the largest relative surface speed, with
    the cohesive-well speed and the stored-elastic-energy speed of the
    contacts as floors; see granularContactCoeffs), so the engine and the
    stock path use the same collision step, bounded by minSubSteps and
    maxSubSteps. The engine notes the stored energy of the contacts of the
    last sub-step of each fluid step (and the initial overlaps), the stock
    path of all its sub-cycles: the counts can differ when the largest
    overlap of a step is not at its end.

    With adaptiveSubSteps yes, the step is instead chosen before every
    sub-step from the arrays: the Hertz contact time (hertzNormal.H) of
    the smallest pair at the largest relative normal speed among the
    touching or approaching pairs of the neighbour list (no pair outside
    the list can touch within a step), at least the cohesive-well speed,
    divided by collisionResolutionSteps; capped by rayleighFraction times
    the Rayleigh time (in a quasi-static packing the speeds vanish and the
    Rayleigh time is what keeps the contact springs resolved) and by the
    minSubSteps/maxSubSteps bounds. The last step of a fluid step is
    shortened to end on it. The global bound from the largest absolute
    speed (2 |U|max) is too strict for a bed that falls as a whole.

    Differences to the stock path: the fluid forces are frozen over a
    fluid step (the stock path re-evaluates them every sub-cycle);
    forceRampTime is not supported; a parcel injected during the step is
    integrated over the whole step.

    In parallel every processor integrates its own parcels. Its halo is
    the parcels of the other processors within the interaction range of
    its own: those whose distance to the bounding box of the processor's
    own DEM positions is below r + r_max + skin (complete: a pair of the
    Verlet list is within r_i + r_j + skin). Halos are chosen, with their
    identity, radius, alpha, mass and inertia, at every list build (which
    all processors then do together), and their position, velocity and
    angular velocity are exchanged after every drift (one message per
    neighbour and sub-step): so each processor evaluates every pair of its
    own parcels with their current partners and applies the force to its
    own. A pair across processors is evaluated on both sides in the same
    order (I = the smaller identity (origProc, origId)) from the same
    numbers, so both sides carry the same tangential history bit for bit
    and the forces are exactly opposite; its history lives in both
    parcels' collision records, so it moves with a parcel to another
    processor. Start states of parcels that the tracking step moved to
    another processor are sent after them; a parcel whose short move to
    its DEM position crosses a processor patch is sent over and finishes
    it there (with its coupled impulse for UTrans). Wall planes are
    collected from the wall faces of all processors. The sums over a
    particle's contacts come in another order than in serial, so serial
    and parallel runs agree to round-off, which a granular packing then
    amplifies. Known gap: with dragCoupling conservative, a parcel whose
    short move crosses a processor patch leaves its share of the carrier's
    drag coefficient (UCoeff) in the sending processor's cell and gets no
    correctDragVelocities() share for that fluid step.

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

            skin        2e-6;   // Verlet skin [m] (optional)
            minSubSteps 1;      // optional
            maxSubSteps 100000; // optional
            adaptiveSubSteps no; // optional
            rayleighFraction 0.2; // optional, adaptive only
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
        E, nu, gamma, kappa, mu, omegaWet, omegaDry | the law's coefficients, as granularContactCoeffs | yes |
        collisionResolutionSteps | steps per Hertz contact time | no | 50
        skin        | Verlet skin [m], > 0                 | no  | 0.1 d_max
        minSubSteps | fewest DEM sub-steps per fluid step  | no  | 1
        maxSubSteps | most DEM sub-steps per fluid step    | no  | 1000000
        adaptiveSubSteps | step from the current contacts  | no  | no
        rayleighFraction | largest step / Rayleigh time (adaptive) | no | 0.2
        walls       | none or planes (flat wall patches)   | no  | none
        wallCoeffs  | particle-wall coefficients           | no  | the pair ones
    \endtable

SourceFiles
    GranularCollision.C

\*---------------------------------------------------------------------------*/

#ifndef GranularCollision_H
#define GranularCollision_H

#include "CollisionModel.H"
#include "granularContactCoeffs.H"
#include "DynamicList.H"
#include "boundBox.H"
#include <unordered_map>
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType> class CapillaryForce;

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

        //- Start state of a parcel at the beginning of the fluid step
        struct startState
        {
            vector x;
            vector U;
            vector omega;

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
            //  into the liquid at the start: the linearised surface that
            //  the sub-steps move the particle against
            scalar capDepth;
            vector capNormal;
        };


        //- A halo particle as sent at a list build
        struct haloParticle
        {
            std::uint64_t id;
            vector x;
            vector v;
            vector w;
            scalar r;
            scalar invM;
            scalar invI;
            scalar alpha;
        };

        //- Key of (own particle index, identity of a halo partner)
        struct haloPair
        {
            label i;
            std::uint64_t id;

            bool operator==(const haloPair& b) const
            {
                return i == b.i && id == b.id;
            }
        };

        struct haloPairHash
        {
            std::size_t operator()(const haloPair& a) const
            {
                return
                    std::hash<std::uint64_t>()
                    (
                        a.id ^ (std::uint64_t(a.i)*0x9E3779B97F4A7C15ull)
                    );
            }
        };

        //- A pair's contact history: the tangential spring xi of eq. 10 and
        //  the largest overlap hMax of cohesionArea maximum (0 otherwise)
        struct pairHistory
        {
            vector xi;
            scalar hMax;

            pairHistory()
            :
                xi(Zero),
                hMax(0)
            {}

            pairHistory(const vector& x, const scalar h)
            :
                xi(x),
                hMax(h)
            {}

            //- The history as the partner sees it: xi changes sign
            pairHistory operator-() const
            {
                return pairHistory(-xi, hMax);
            }

            //- Anything to keep
            bool held() const
            {
                return hMax > 0 || magSqr(xi) > 0;
            }
        };

        typedef std::unordered_map<haloPair, pairHistory, haloPairHash>
            haloXiMap;


    // Private data

        //- The law's checked coefficients (pairs)
        granularContactCoeffs coeffs_;

        //- The particle-wall coefficients (walls planes)
        autoPtr<granularContactCoeffs> wallCoeffsPtr_;

        //- Verlet skin [m]; <= 0 until set from the largest diameter
        scalar skin_;

        //- Bounds of the sub-step count
        label minSubSteps_;
        label maxSubSteps_;

        //- Adapt the sub-step within the fluid step to the current Hertz
        //  contact time at the largest relative normal speed
        bool adaptive_;

        //- Largest sub-step as a fraction of the Rayleigh time (adaptive)
        scalar rayleighFraction_;

        //- Largest relative normal speed of the list's approaching or
        //  touching pairs at the last evaluation [m/s]
        scalar vnMax_;

        //- True once the first fluid step has been done
        bool started_;

        //- Semi-implicit drag: the carrier's coefficient m (1 - exp(-Sp
        //  dt/m)) with the particles' share handed back after the fluid
        //  solve (true, 'dragCoupling conservative'), or the stock Sp dt
        //  and no share ('dragCoupling stock': steadier, not momentum-exact)
        bool dragConservative_;

        //- Move the capillary force with the particle within a fluid step
        //  (capillaryUpdate linear) or hold it (frozen)
        bool capillaryLinear_;

        //- Surface tension and contact angle of the cloud's capillary
        //  force (found in nSubCycles(); sigma = 0: none)
        mutable scalar capSigma_;
        mutable scalar capTheta_;

        //- 1 if its reaction is coupled to the carrier, else 0
        mutable scalar capCoupled_;

        //- Wall planes: a point and the unit normal into the domain
        DynamicList<point> wallPoint_;
        DynamicList<vector> wallNormal_;

        //- The carrier's momentum source before the tracking step
        //  (injection moves new parcels through the mesh before
        //  nSubCycles(); their share stays in UTrans) [kg m/s]
        mutable vectorField UTrans0_;

        //- Drag relaxation share f = 1 - exp(-Sp dt/m) of every parcel in
        //  the last collide(), by identity (semi-implicit drag only)
        std::unordered_map<std::uint64_t, scalar> dragShare_;

        //- Start states by identity, recorded in nSubCycles()
        mutable std::unordered_map<std::uint64_t, startState> start_;


        // Arrays of the current fluid step (index = parcel order)

            //- Particle state
            DynamicList<vector> x_;
            DynamicList<vector> v_;
            DynamicList<vector> w_;
            DynamicList<vector> F_;
            DynamicList<vector> T_;
            DynamicList<vector> Ffluid_;
            DynamicList<scalar> r_;
            DynamicList<scalar> invM_;
            DynamicList<scalar> invI_;
            DynamicList<scalar> alpha_;

            //- Implicit fluid coefficient Sp/m [1/s]
            DynamicList<scalar> spInvM_;

            //- Coupled explicit fluid force and the coupled impulse the
            //  particle received over the fluid step [N, kg m/s]
            DynamicList<vector> FcExp_;
            DynamicList<vector> J_;

            //- The capillary force during the fluid step (capillaryUpdate
            //  linear): start position, depth and normal, the magnitude
            //  at the start (in Ffluid_ and FcExp_) and the change since
            DynamicList<vector> capX0_;
            DynamicList<scalar> capD0_;
            DynamicList<vector> capN_;
            DynamicList<scalar> capF0_;
            DynamicList<vector> dCap_;

            //- Positions at the last list build
            DynamicList<vector> xBuild_;

            //- Verlet list in compressed rows: neighbours j > i of i are
            //  nbr_[first_[i]] .. nbr_[first_[i+1]-1]
            DynamicList<label> first_;
            DynamicList<label> nbr_;

            //- Tangential history of each list entry (law's xi, I = i)
            DynamicList<pairHistory> xi_;

            //- Wall histories, nWalls per particle
            DynamicList<vector> wallXi_;

            //- (particle, wall) pairs within the skin at the last list
            //  build, as index i*nWalls + wall: no other can touch before
            //  the next build
            DynamicList<label> wallCand_;

            //- Cell list: head of each bin and the next particle in it
            DynamicList<label> binHead_;
            DynamicList<label> binNext_;

            //- Histories waiting for the first list build (from records)
            std::unordered_map<std::uint64_t, pairHistory> pendingXi_;


        // Halos (parallel runs): entries n .. n + nHalo - 1 of x_, v_,
        // w_, r_, invM_, invI_, alpha_ and id_, n the number of own parcels

            //- Identity key of own and halo particles
            DynamicList<std::uint64_t> id_;

            //- Own parcels
            label nOwn_;

            //- Own particles sent to each processor as halos
            List<DynamicList<label>> haloSend_;

            //- First halo index and number of halos from each processor
            labelList haloRecvStart_;
            labelList haloRecvSize_;

            //- Message buffers of the sub-step exchange (x, v, w)
            List<List<vector>> haloSendBuf_;
            List<List<vector>> haloRecvBuf_;

            //- Verlet list of own-halo pairs in compressed rows (the halo
            //  partners of own particle i), and their histories in the
            //  evaluation order (I = the smaller identity)
            DynamicList<label> haloFirst_;
            DynamicList<label> haloNbr_;
            DynamicList<pairHistory> haloXi_;

            //- Histories of own-halo pairs waiting for the first list
            //  build, with I = the own particle; hMax < 0 marks a record
            //  not decoded yet (the halo's position was unknown)
            haloXiMap pendingHaloXi_;

            //- Largest radius over all processors [m]
            scalar rMaxAll_;


        // Statistics

            //- Number of list builds in the run
            label nBuilds_;

            //- Sub-steps done in the run
            label nSubSteps_;

            //- Particle-steps done in the run
            scalar nParticleSteps_;

            //- Wall-clock time spent in collide() [s]
            scalar demTime_;

            //- CPU time of the process in collide() [s] (on a shared
            //  machine the fair measure)
            scalar demCpuTime_;


    // Private Member Functions

        //- Identity key of a parcel
        static std::uint64_t key(const label proc, const label id)
        {
            return
                (std::uint64_t(std::uint32_t(proc)) << 32)
              | std::uint64_t(std::uint32_t(id));
        }

        //- Key of the pair of particle indices i < j
        static std::uint64_t pairKey(const label i, const label j)
        {
            return (std::uint64_t(i) << 32) | std::uint64_t(j);
        }

        //- Origin processor and id of an identity key
        static label keyProc(const std::uint64_t k)
        {
            return label(std::uint32_t(k >> 32));
        }

        static label keyId(const std::uint64_t k)
        {
            return label(std::uint32_t(k & 0xffffffffu));
        }

        //- Parallel: send the start states of parcels that the tracking
        //  step moved to another processor after them
        void exchangeStartStates(const CloudType& cloud) const;

        //- Parallel: choose and receive the halos at a list build
        void selectHalos();

        //- Parallel: exchange the halos' position, velocity and angular
        //  velocity after a drift, with this processor's rebuild flag;
        //  returns whether any processor needs a list build (then the
        //  halos are chosen anew)
        bool updateHalos(const bool rebuild);

        //- Parallel: send parcels whose short move to the DEM position
        //  stopped on a processor patch to the neighbour, which finishes
        //  the move and adds their coupled impulse J to its UTrans
        void transferParcels
        (
            DynamicList<parcelType*>& parcels,
            DynamicList<vector>& remaining,
            DynamicList<vector>& J,
            DynamicList<scalar>& dragF,
            const bool coupled,
            const bool dragShares,
            label& nStopped
        );

        //- The law for the pair I, J with history xi; false (history
        //  cleared, the approach speed noted in vn2Max) when apart
        inline bool pairContact
        (
            const label I,
            const label J,
            contactLaws::contactParameters& par,
            const scalar dt,
            pairHistory& hist,
            scalar& vn2Max,
            contactLaws::contactGeometry& g,
            contactLaws::contactForce& cf
        ) const;

        //- A pair history as stored in the record of I about J: the
        //  tangential history, plus hMax along the unit normal nIJ from J
        //  to I (cohesionArea maximum; xi lies in the tangent plane, so the
        //  normal component is free). Records are written and read with the
        //  particles at the same positions, so nIJ is the same both times
        inline vector encodeRecord
        (
            const pairHistory& hist,
            const vector& nIJ
        ) const;

        //- The history from a record of I about J (encodeRecord's inverse)
        inline pairHistory decodeRecord
        (
            const vector& rec,
            const vector& nIJ
        ) const;

        //- Unit normal from particle J to particle I
        inline vector pairNormal(const label I, const label J) const;

        //- The moment of the coupled impulses about their cells' centres,
        //  <cloud>:UTransMoment [kg m^2/s] (found, or made and registered):
        //  the solver restores the torque that UTrans's cell average loses
        //  (couplingTorque.H)
        vectorField& uTransMoment() const;

        //- The cloud's capillary force (nullptr without one); sets
        //  capSigma_, capTheta_ and capCoupled_ (capSigma_ = 0 without one)
        const CapillaryForce<typename CloudType::kinematicCloudType>*
        findCapillaryForce() const;

        //- The change of the capillary force of particle i since the
        //  start of the fluid step, at its current position x_[i] against
        //  the surface linearised at the start [N]
        inline vector capillaryChange(const label i) const;

        //- Read walls: planes from the mesh's flat wall patches
        void setWalls(const dictionary& coeffDict);

        //- Build the Verlet list, carrying the histories over
        void buildList();

        //- Add the contact forces and torques at the current state to F_
        //  and T_ (which the caller sets to the fluid force and zero); the
        //  history advances by dt
        //  With note, every contact's stored elastic energy is passed to
        //  the coefficients' sub-cycle choice (noteContact)
        label evaluateForces(const scalar dt, const bool note);

        //- Pass the list's initial overlaps to the sub-cycle choice
        void noteInitialOverlaps() const;

        //- Sub-steps for the fluid step deltaT
        label nSubSteps(const scalar deltaT) const;

        //- Adaptive sub-step from vnMax_ within the user bounds
        scalar adaptiveStep
        (
            const scalar deltaT,
            const scalar mStar,
            const scalar rBar,
            const scalar tRayleigh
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
        //  f = 1 - exp(-Sp dt/m) (collide() put f m into UCoeff). The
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
