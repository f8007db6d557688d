/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::demIntegrator

Description
    The DEM engine's sub-steps over one fluid step, on arrays: the
    particles (demParticles), their neighbour list (verletList), the halo
    of a parallel run (particleHalo), the wall planes (wallPlanes) and the
    linearised capillary surface (linearisedSurface).

    Velocity Verlet with the contact forces of the law (contactLaws/
    contactLaw.H, the same pure functions as the pair model
    granularContact) plus the fluid force Fexp - Sp v: its explicit part
    frozen at the start of the fluid step, its implicit part (Stokes drag)
    integrated implicitly in each half-step, so a drag relaxation time far
    below the sub-step stays stable; the capillary force moves with the
    particle against the linearised surface. The list is rebuilt (with the
    halos, on all processors together) once a particle has moved more than
    half the skin. With a coupled cloud every particle's coupled impulse J
    is summed exactly as the half-kicks apply it, so the carrier can get
    exactly the momentum the particles lost.

    The sub-step is either fixed for the fluid step (the caller's count,
    the stock path's choice: subCycleChoice) or, adaptive, sized by what
    the contacts need and chosen before every sub-step: the Hertz contact
    time of the smallest pair at the largest of the relative normal speeds
    of the touching or approaching pairs of the list, the speed of an
    impact that stores the largest contact's elastic energy (a preloaded
    contact at rest oscillates like one) and the cohesive-well speed, over
    collisionResolutionSteps; no step longer than the shortest damping time
    m_i/lambda_max(D_i) over dampingResolutionSteps (default and least
    1.25) of eq. 8's damping, D_i = sum_j c_ij n n
    over particle i's contacts, c_ij = gamma sqrt(rBar h) (the damping is
    explicit and stable while h lambda < ~1.9 for every eigenvalue lambda
    of M^-1 C, and v.C v <= 2 sum_i v_i.D_i v_i bounds those by
    2 max_i lambda_max(D_i)/m_i; a pair approaching adds what its c/m
    grows by within two steps at its approach speed, so that a contact
    starting within a step is damped stably from its first step; an
    overdamped contact, as small particles have (the damping time
    falls as r^2, the contact time as r), otherwise gains energy every
    step); no particle moves more than a
    tenth of the smallest radius in a step (a fast particle outside every
    contact);
    optionally capped by rayleighFraction times the Rayleigh time; within
    the minSubSteps/maxSubSteps bounds. The last step of a fluid step is
    shortened to end on it. One outlier's speed away from every contact
    does not shrink every particle's step.

    The first half-step uses the contact forces of the last sub-step
    before (the parcels' f and torque), as the stock leapfrog does.

    rigidMotion held (keyword of the engine's coefficients; default free):
    after every sub-step the particles' total momentum and the angular
    momentum of their motion are set back to what they were at the start
    of the fluid step by a rigid velocity correction of the particles in
    the liquid (those with a liquid fraction or a fluid force at the start
    of the fluid step; momentumHold.H), so that the fluid forces only move
    the particles against each other. Why: a drop is force-free, and with
    the particles' reactions held by its frame (coupling { deposition
    none; }) the liquid stands still; the particles' total momentum and
    angular momentum must then stay what they were. Without the hold the
    forces of a VoF surface a few cells across (which do not sum to zero)
    and the drag of the wet particles against the resting liquid (which
    takes momentum from the wet particles' internal motion only) drift
    and spin the granule as a whole (validation/couplingArtefacts). The
    correction acts where those forces act: spread over every particle,
    it accelerated a particle that had left the drop by the resultant of
    the VoF forces per unit mass (~6000 m/s^2 at 10 sigma0). Needs
    deposition none, walls none and no liquid body (liquidFrameDrag frame
    body): each would take momentum the hold gives back.

    rotation none (default free): the particles do not rotate (eq. 6 of
    the paper integrates the translation only); their angular velocity
    stays zero, so the contact torques do nothing and a tangential
    displacement can be taken up only by sliding, not by rolling.

    A pair across processors is evaluated on both sides in the same order
    (I = the smaller identity) from the same numbers, so both sides carry
    the same history bit for bit and the forces are exactly opposite. The
    sums over a particle's contacts come in another order than in serial,
    so serial and parallel runs agree to round-off.

SourceFiles
    demIntegrator.C
    demIntegratorForces.C
    demIntegratorSubSteps.C
    demIntegratorBody.C

\*---------------------------------------------------------------------------*/

#ifndef demIntegrator_H
#define demIntegrator_H

#include "demParticles.H"
#include "momentumHold.H"
#include "verletList.H"
#include "particleHalo.H"
#include "wallPlanes.H"
#include "linearisedSurface.H"
#include "liquidBody.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class demIntegrator Declaration
\*---------------------------------------------------------------------------*/

class demIntegrator
{
public:

    //- What the sub-steps of a fluid step did
    struct stepReport
    {
        label nSub;
        scalar hMin;
        scalar hMax;
        label nContacts;
        label nBuilds;
    };

    //- The adaptive step's bounds for the cloud's smallest pair
    struct adaptiveBounds
    {
        //- Smallest effective mass [kg] and radius [m]
        scalar mStar;
        scalar rBar;

        //- Rayleigh time of the smallest particle [s]
        scalar tRayleigh;

        //- Smallest particle radius [m]
        scalar rMin;
    };


private:

    // Private data

        //- The pairs' law and their sub-cycle choice
        const contactLawCoeffs& coeffs_;
        const subCycleChoice& steps_;

        //- Verlet skin [m]
        scalar skin_;

        //- Bounds of the sub-step count
        label minSubSteps_;
        label maxSubSteps_;

        //- Largest sub-step as a fraction of the Rayleigh time (adaptive)
        scalar rayleighFraction_;

        //- Adaptive steps per damping time m_i/lambda_max(D_i) (>= 1.25:
        //  stable; more resolve an overdamped contact's transient)
        scalar dampingResolutionSteps_;

        //- The particles' rigid motion held at its start of the fluid step
        //  (rigidMotion held)
        bool holdRigidMotion_;

        //- Do the particles rotate? (rotation free; none: eq. 6 as the
        //  paper prints it, translation only, so a contact's friction
        //  cannot be undone by rolling)
        bool rotation_;

        //- Does a rolling resistance act (contactLawCoeffs)?
        bool rolling_;

        //- The own particles the fluid forces act on (the hold's set)
        DynamicList<bool> inLiquid_;

        //- Largest relative normal speed of the list's approaching or
        //  touching pairs at the last evaluation [m/s]
        scalar vnMax_;

        //- Largest particle speed after the last sub-step [m/s]
        scalar vParticleMax_;

        //- Each own particle's damping tensor sum_j c_ij n n over its
        //  contacts, c_ij = gamma sqrt(rBar h) of eq. 8 [kg/s] (adaptive),
        //  and the largest bound of its eigenvalues over the particle's
        //  mass at the last evaluation, plus what a contact about to start
        //  can add [1/s]: the explicit damping's stability limit
        DynamicList<symmTensor> dampingTensor_;
        scalar dampingRateMax_;

        //- The liquid as a rigid body that the drag in the liquid's frame
        //  (liquidFrameDrag) couples to every particle, integrated
        //  implicitly with them (active: bodyActive_)
        liquidBody body_;
        bool bodyActive_;

        //- The half-kick's factors for the current step h: h/(2m),
        //  1/(1 + h Sp/(2m)) (the implicit drag) and h/(2I)
        DynamicList<scalar> kickF_;
        DynamicList<scalar> kickV_;
        DynamicList<scalar> kickT_;

        //- Each particle's velocity after a half-kick without the drag's
        //  reference, and the reference's share in it (body half-kicks)
        DynamicList<vector> kickA_;
        DynamicList<scalar> kickB_;

        //- The system
        demParticles particles_;
        verletList list_;
        particleHalo halo_;
        wallPlanes walls_;
        linearisedSurface surface_;


    // Private Member Functions

        //- The law for the pair I, J with history hist; false (history
        //  cleared, the approach speed noted in vn2Max when adaptive) when
        //  apart. Adaptive, a pair apart that can touch within 'reach' [s]
        //  notes the damping rate its impact can reach in newRate
        inline bool pairContact
        (
            const label I,
            const label J,
            contactLaws::contactParameters& par,
            const scalar dt,
            pairHistory& hist,
            const bool adaptive,
            const scalar reach,
            scalar& vn2Max,
            scalar& newRate,
            contactLaws::contactGeometry& g,
            contactLaws::contactForce& cf
        ) const;

        //- What the damping rate c/m of eq. 8 [1/s] (m the lighter one's
        //  mass) of the pair I, J with damping coefficient gamma [Pa s]
        //  grows by from overlap h to h + dh [m]
        scalar reachDampingRate
        (
            const label I,
            const label J,
            const scalar gamma,
            const scalar h,
            const scalar dh
        ) const;

        //- The same from the pair's roots sqrt(rBar), sqrt(h) (a contact's
        //  geometry has them) and the larger inverse mass
        static scalar reachDampingRate
        (
            const scalar gamma,
            const scalar sqrtRBar,
            const scalar h,
            const scalar sqrtH,
            const scalar dh,
            const scalar invMMax
        )
        {
            return gamma*sqrtRBar*(std::sqrt(h + dh) - sqrtH)*invMMax;
        }

        //- A touching pair's share of the step limit: c n n into the
        //  damping tensors D of I and (own) J, and, while it approaches,
        //  what its c/m grows by within reach [s] into newRate
        void contactDamping
        (
            const label I,
            const label J,
            const bool ownJ,
            const contactLaws::contactGeometry& g,
            const scalar gamma,
            const scalar reach,
            UList<symmTensor>& D,
            scalar& newRate
        ) const;

        //- Add the contact forces and torques at the current state to F
        //  and T (which hold the fluid force and zero on entry); the
        //  histories advance by dt. With note, every contact's stored
        //  elastic energy goes to the sub-cycle choice. Adaptive, the
        //  damping rate counts the pairs that can touch within reach [s].
        //  Returns the number of touching pairs
        label evaluateForces
        (
            const scalar dt,
            const bool note,
            const bool adaptive,
            const scalar reach
        );

        //- The rolling resistance's torque on I of the listed pair (I, J)
        //  at the current state (zero apart) [N m]
        vector rollingTorque
        (
            const label I,
            const label J,
            const pairHistory& hist,
            const scalar dt
        ) const;

        //- Add the rolling resistance's torques (contactLawCoeffs'
        //  rollingResistance) of every touching listed pair to T: a pass
        //  after evaluateForces, so that the paper's law costs nothing for
        //  it
        void addRollingTorques(const scalar dt);

        //- The half-kick of every own particle's velocity by h/2 with the
        //  liquid body's motion implicit: the particles' drag towards the
        //  body's rigid motion and the body's reaction to every coupled
        //  impulse solved together (a 6x6 system, reduced over all
        //  processors); adds the coupled impulses to J
        void bodyHalfKick
        (
            const scalar h,
            const scalar capCoupled,
            const bool parallel
        );

        //- Largest normal speed of the list's pairs, as evaluateForces
        //  has it (the adaptive first step) [m/s]
        scalar approachSpeed() const;

        //- Largest damping rate lambda_max(D_i)/m_i (bounded above) of the
        //  own particles at the current positions, plus the largest growth
        //  of a pair's c/m within reach [s], touching or about to
        //  (the adaptive first step) [1/s]
        scalar dampingRate(const scalar reach) const;

        //- Adaptive sub-step from vnMax_ and dampingRateMax_ within the
        //  user bounds; hContact: the step without the damping's bound
        //  (which sizes the reach of a contact about to start)
        scalar adaptiveStep
        (
            const scalar deltaT,
            const adaptiveBounds& b,
            scalar& hContact
        ) const;


public:

    // Constructors

        //- For the law's coefficients and sub-cycle choice, reading the
        //  walls and the step bounds from the engine's dictionary
        demIntegrator
        (
            const contactLawCoeffs& coeffs,
            const subCycleChoice& steps,
            const polyMesh& mesh,
            const dictionary& dict
        );

        //- Copy the settings and walls for another law's owner
        demIntegrator
        (
            const demIntegrator& d,
            const contactLawCoeffs& coeffs,
            const subCycleChoice& steps
        );


    // Member Functions

        // Access

            demParticles& particles()
            {
                return particles_;
            }

            verletList& list()
            {
                return list_;
            }

            wallPlanes& walls()
            {
                return walls_;
            }

            const wallPlanes& walls() const
            {
                return walls_;
            }

            const verletList& list() const
            {
                return list_;
            }

            linearisedSurface& surface()
            {
                return surface_;
            }

            label minSubSteps() const
            {
                return minSubSteps_;
            }

            label maxSubSteps() const
            {
                return maxSubSteps_;
            }

            //- Couple the particles' drag to the liquid as a rigid body for
            //  this fluid step (their Ffluid and FcExp without the drag's
            //  reference); an invalid body switches it off
            void setLiquidBody(const liquidBody& body)
            {
                body_ = body;
                bodyActive_ = body.valid();
            }

            //- The liquid body after the sub-steps
            const liquidBody& body() const
            {
                return body_;
            }

            bool bodyActive() const
            {
                return bodyActive_;
            }

            //- Do the particles rotate (rotation free)?
            bool rotates() const
            {
                return rotation_;
            }

            //- Is the particles' rigid motion held (rigidMotion held)?
            bool holdsRigidMotion() const
            {
                return holdRigidMotion_;
            }

            //- Set the skin from the largest diameter if not given
            void setSkin(const scalar dMax)
            {
                if (skin_ <= 0)
                {
                    skin_ = 0.1*dMax;
                }
            }


        // Evaluation

            //- Bytes of the arrays this object holds (capacity, not size)
            std::size_t memoryBytes() const;

            //- Choose the halos (parallel) and build the list and the wall
            //  candidates; rMaxAll the largest radius over all processors
            void build(const bool parallel, const scalar rMaxAll);

            //- Pass the list's initial overlaps to the sub-cycle choice (a
            //  packing that starts compressed has stored energy but no
            //  speed yet)
            void noteInitialOverlaps() const;

            //- All sub-steps of the fluid step deltaT: nFixed of them, or
            //  adaptive (nFixed = 0, within b); coupled: sum the coupled
            //  impulses J
            stepReport integrate
            (
                const scalar deltaT,
                const label nFixed,
                const adaptiveBounds& b,
                const bool coupled,
                const bool parallel,
                const scalar rMaxAll
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
