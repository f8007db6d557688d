/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::granularContactCoeffs

Description
    The checked coefficients of the contact law of section 2.2 (eqs. 7-10)
    and 15-16 of Breinlinger et al. (2015), shared by the pair model
    granularContact and the wall model granularWall, and the time scales
    from which both choose the collision sub-cycles.

    Every keyword is mandatory except collisionResolutionSteps; a missing
    keyword or a value out of range is a FatalIOError naming the keyword, the
    dictionary's file and the rule. omegaWet > omegaDry is allowed with a
    warning (the paper always keeps omega_i <= omega_o).

    Sub-cycles: the collision step is t/collisionResolutionSteps with t the
    Hertz contact time (hertzNormal.H) of the smallest pair (m* = m_min/2,
    rBar = r_min/2; the wall: m* = m_min, rBar = r_min) at the impact speed
        v = max(v_max, v_coh),
    v_max the largest relative surface speed (translation and rotation) in
    the cloud, remembered for two contact times (a pair slows down during
    its contact, but the contact keeps the duration of its impact speed),
    raised to the speed sqrt(2 E_el/m*) equivalent to the largest elastic
    energy stored in a contact during the last fluid step (a preloaded
    contact in a packing at rest oscillates like an impact that reached
    its overlap), and v_coh = sqrt(2 W/m*) the speed a pair at rest reaches
    falling into the cohesive well, of depth W = (pi/5) omega rBar h_eq^2
    with h_eq = (3 pi omega sqrt(rBar)/Ebar)^2 (small-overlap form of the
    balance (2/3) Ebar sqrt(rBar) h^{3/2} = omega A(h)). Without v_coh a
    cohesive packing at rest would get a single sub-cycle and explode.

    cohesionArea: the area of eq. 9. current (the paper's literal law) is
    the present intersection: a dry bond between particles of E = 1e7 Pa
    then resists at most 2e-9 / 6e-8 / 7e-7 N at omega = 50 / 150 / 350
    kN/m^2 (contactLaws::cohesionPullOff). maximum is the intersection at
    the largest overlap the contact has had since it formed (plastic
    flattening of the lumps of primary particles; intersectionCohesion.H):
    a bond then resists omega A(h_max) until the spheres part. Only the
    granularCollision engine keeps the overlap history (in the pair's
    collision record, next to the tangential one); the stock pair path
    (pairCollision with granularContact) refuses maximum. Walls always use
    the present area.

    Restart: the remembered impact speed, its time and the stored-energy
    speed of the last fluid step are part of the state of the run. They are
    written with every time directory to
    <time>/uniform/lagrangian/<cloud>/<model>State (17 digits, whatever
    writePrecision) and read back on a restart, so that the first fluid
    step after the restart takes the sub-cycles the uninterrupted run took.

Usage
    \verbatim
    granularContactCoeffs
    {
        E           1e7;    // Young's modulus [Pa]
        nu          0.3;    // Poisson's ratio [-]
        gamma       0.3;    // normal damping, eq. 8 [Pa s]
        kappa       1e3;    // tangential stiffness, eq. 10 [N/m]
        mu          2;      // friction coefficient, eq. 10 [-]
        omegaWet    20e3;   // omega_i, cohesion in the liquid [N/m^2]
        omegaDry    150e3;  // omega_o, cohesion outside [N/m^2]
        collisionResolutionSteps 50; // steps per contact time (optional)
        cohesionArea current;        // or maximum (optional)
    }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        E           | Young's modulus [Pa], E > 0              | yes |
        nu          | Poisson's ratio, -1 < nu < 0.5           | yes |
        gamma       | damping of eq. 8 [Pa s], >= 0            | yes |
        kappa       | tangential stiffness of eq. 10 [N/m], >= 0 | yes |
        mu          | friction coefficient, >= 0               | yes |
        omegaWet    | wet cohesion omega_i [N/m^2], >= 0       | yes |
        omegaDry    | dry cohesion omega_o [N/m^2], >= 0       | yes |
        collisionResolutionSteps | steps per contact, 1..1e6   | no  | 50
        cohesionArea | current or maximum (below)             | no  | current
    \endtable

SourceFiles
    granularContactCoeffs.C

\*---------------------------------------------------------------------------*/

#ifndef granularContactCoeffs_H
#define granularContactCoeffs_H

#include "dictionary.H"
#include "regIOobject.H"
#include "granularContactLaw.H"
#include "cloudExtremes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class granularContactCoeffs Declaration
\*---------------------------------------------------------------------------*/

class granularContactCoeffs
{
    // Private data

        //- Young's modulus [Pa]
        scalar E_;

        //- Poisson's ratio [-]
        scalar nu_;

        //- Damping coefficient of eq. 8 [Pa s]
        scalar gamma_;

        //- Tangential stiffness of eq. 10 [N/m]
        scalar kappa_;

        //- Friction coefficient [-]
        scalar mu_;

        //- Wet cohesion omega_i [N/m^2]
        scalar omegaWet_;

        //- Dry cohesion omega_o [N/m^2]
        scalar omegaDry_;

        //- Collision steps per contact time [-]
        scalar collisionResolutionSteps_;

        //- Cohesion on the largest intersection the contact has had
        //  (cohesionArea maximum) instead of the present one
        bool cohesionAreaMaximum_;

        //- Sub-cycles printed last (to print only changes)
        mutable label nSubCyclesOld_;

        //- Impact speed remembered for the sub-cycle choice [m/s]
        mutable scalar vRef_;

        //- Time at which vRef_ was set [s]
        mutable scalar tRef_;

        //- Largest speed equivalent to a contact's stored elastic energy
        //  since the last sub-cycle choice, sqrt(2 E_el/m*) [m/s]
        mutable scalar vElastic_;

        //- The memory above on disk (restart); attached by the first
        //  nSubCycles(who, cloud, wall) call
        mutable autoPtr<regIOobject> statePtr_;


    // Private Member Functions

        //- Attach the state to the registry db (the mesh) as the object
        //  <who>State in local (uniform/lagrangian/<cloud>) and, if the
        //  start time has it, read the memory back
        void attachState
        (
            const objectRegistry& db,
            const word& who,
            const fileName& local
        ) const;


public:

    //- The state object writes the memory
    friend class granularContactState;

    //- Fewer steps per contact than this under-resolve the contact
    static const scalar minResolutionSteps;


    // Constructors

        //- Read and check from the model's Coeffs dictionary
        explicit granularContactCoeffs(const dictionary& coeffDict);

        //- Copy the coefficients and the memory; the copy attaches its own
        //  state object (a copy of a model is not written)
        granularContactCoeffs(const granularContactCoeffs& c);


    //- Destructor
    ~granularContactCoeffs();


    // Access

        scalar E() const
        {
            return E_;
        }

        scalar nu() const
        {
            return nu_;
        }

        scalar omegaWet() const
        {
            return omegaWet_;
        }

        scalar omegaDry() const
        {
            return omegaDry_;
        }

        scalar collisionResolutionSteps() const
        {
            return collisionResolutionSteps_;
        }

        //- True for cohesionArea maximum
        bool cohesionAreaMaximum() const
        {
            return cohesionAreaMaximum_;
        }

        //- Ebar = E/(1 - nu^2) of eq. 7 [Pa]
        scalar Ebar() const
        {
            return contactLaws::effectiveModulus(E_, nu_);
        }


    // Evaluation

        //- The law's parameters for a contact with mean liquid fraction
        //  of the two particles alphaI, alphaJ (eqs. 15-16)
        contactLaws::contactParameters parameters
        (
            const scalar alphaI,
            const scalar alphaJ
        ) const;

        //- Note a contact's stored elastic energy for the next sub-cycle
        //  choice (called by the models for every contact they evaluate)
        void noteContact
        (
            const contactLaws::contactGeometry& g,
            const scalar mStar
        ) const
        {
            const scalar E = contactLaws::hertzEnergy(Ebar(), g.rBar, g.h);
            vElastic_ = max(vElastic_, sqrt(2*E/mStar));
        }

        //- Speed a pair at rest gains in the cohesive well [m/s]
        scalar cohesiveSpeed(const scalar mStar, const scalar rBar) const;

        //- Collision sub-cycles for the fluid step deltaT, printed when
        //  they change. All arguments are global (reduced) values.
        //  \param who     the model's name for the message
        //  \param time    the current time [s]
        //  \param mStar   smallest effective mass [kg]
        //  \param rBar    smallest effective radius [m]
        //  \param vMax    largest relative surface speed [m/s]
        //  \param rMin    smallest radius [m] (Rayleigh time)
        //  \param rhoMax  largest density [kg/m^3] (Rayleigh time)
        label nSubCycles
        (
            const word& who,
            const scalar time,
            const scalar deltaT,
            const scalar mStar,
            const scalar rBar,
            const scalar vMax,
            const scalar rMin,
            const scalar rhoMax
        ) const;

        //- Collision sub-cycles of a cloud's contacts: between particles
        //  (wall = false: the smallest pair, m* = m_min/2, rBar = r_min/2,
        //  twice the largest surface speed) or with a wall (wall = true:
        //  m* = m_min, rBar = r_min, the largest surface speed), raised to
        //  the stored-energy speed of noteContact. Collective:
        //  every processor must call it.
        template<class CloudType>
        label nSubCycles
        (
            const word& who,
            const CloudType& cloud,
            const bool wall
        ) const
        {
            const cloudExtremes ext(cloud);

            if (!statePtr_.valid())
            {
                attachState
                (
                    cloud.mesh(),
                    who,
                    fileName("uniform")/CloudType::prefix/cloud.name()
                );
            }

            if (!ext.any)
            {
                return 1;
            }

            const scalar f = wall ? 1 : 0.5;

            // Stored elastic energy of the last fluid step's contacts
            const scalar vElastic = returnReduce(vElastic_, maxOp<scalar>());
            vElastic_ = 0;

            return nSubCycles
            (
                who,
                cloud.time().value(),
                cloud.time().deltaTValue(),
                f*ext.mMin,
                f*ext.rMin,
                max(ext.vMax/f, vElastic),
                ext.rMin,
                ext.rhoMax
            );
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
