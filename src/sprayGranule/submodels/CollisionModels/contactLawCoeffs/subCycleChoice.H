/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::subCycleChoice

Description
    The collision sub-cycles of a fluid step for a contact law's
    coefficients, shared by the pair model granularContact, the wall model
    granularWall and the engine granularCollision, so that the stock path
    and the engine use the same collision step.

    The collision step is t/collisionResolutionSteps with t the Hertz
    contact time (hertzNormal.H) of the smallest pair (m* = m_min/2,
    rBar = r_min/2; the wall: m* = m_min, rBar = r_min) at the impact speed
        v = max(v_max, v_coh),
    v_max the largest relative surface speed (translation and rotation) in
    the cloud, remembered for two contact times (a pair slows down during
    its contact, but the contact keeps the duration of its impact speed),
    raised to the speed sqrt(2 E_el/m*) equivalent to the largest elastic
    energy stored in a contact during the last fluid step (noteContact: a
    preloaded contact in a packing at rest oscillates like an impact that
    reached its overlap), and v_coh the speed a pair at rest reaches
    falling into the cohesive well (contactLawCoeffs::cohesiveSpeed).
    Without v_coh a cohesive packing at rest would get a single sub-cycle
    and explode.

    Restart: the remembered impact speed, its time and the stored-energy
    speed of the last fluid step are part of the state of the run. They are
    written with every time directory to
    <time>/uniform/lagrangian/<cloud>/<model>State (17 digits, whatever
    writePrecision) and read back on a restart, so that the first fluid
    step after the restart takes the sub-cycles the uninterrupted run took.

SourceFiles
    subCycleChoice.C

\*---------------------------------------------------------------------------*/

#ifndef subCycleChoice_H
#define subCycleChoice_H

#include "contactLawCoeffs.H"
#include "regIOobject.H"
#include "autoPtr.H"
#include "cloudExtremes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class subCycleChoice Declaration
\*---------------------------------------------------------------------------*/

class subCycleChoice
{
    // Private data

        //- The law's coefficients (a copy: the choice outlives no model)
        const contactLawCoeffs coeffs_;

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
    friend class subCycleChoiceState;


    // Constructors

        //- For the coefficients
        explicit subCycleChoice(const contactLawCoeffs& coeffs);

        //- Copy the coefficients and the memory; the copy attaches its own
        //  state object (a copy of a model is not written)
        subCycleChoice(const subCycleChoice& c);


    //- Destructor
    ~subCycleChoice();


    // Member Functions

        //- Note a contact's stored elastic energy for the next sub-cycle
        //  choice (called by the models for every contact they evaluate)
        void noteContact
        (
            const contactLaws::contactGeometry& g,
            const scalar mStar
        ) const
        {
            const scalar E =
                contactLaws::hertzEnergy(coeffs_.Ebar(), g.rBar, g.h);
            vElastic_ = max(vElastic_, sqrt(2*E/mStar));
        }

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
