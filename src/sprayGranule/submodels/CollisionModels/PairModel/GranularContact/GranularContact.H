/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::GranularContact

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    Pair model for OpenFOAM's PairCollision with the contact law of section
    2.2 of Breinlinger et al. (2015): Hertz elasticity (eq. 7), viscous
    damping (eq. 8), cohesion over the exact intersection circle (eq. 9),
    tangential friction with history (eq. 10) and the effective wet/dry
    cohesion of eqs. 15-16 as corrected in paper-notes.md (omega_i for
    alpha_ij >= 0.5, omega_o for alpha_ij <= 0, linear between).
        \verbatim
        Breinlinger, T., Hashibon, A., Kraft, T. (2015).
        Simulation of the spray drying of single granules: the correlation
        between microscopic forces and granule morphology.
        J. Am. Ceram. Soc. 98(6), 1778-1786.
        \endverbatim

    The force laws are the pure functions of contactLaws/ (unit-tested in
    applications/test/contactLaws); this class only gathers the pair's
    state, keeps the tangential history in the parcels' collision records
    and applies the result:
    - the relative surface velocity includes both rotations, and the
      friction force gives both particles a torque;
    - the history of A about B is evolved; B's record is set to minus it.
      Every operation is odd under swapping A and B, so when B is a referred
      copy from another processor, the owner of B, which evaluates (B, A),
      gets exactly the opposite force and history: the pair is
      antisymmetric, as PairCollision requires for referred particles.
    - each particle's liquid fraction is parcelAlpha(p) (clouds/
      parcelAlpha.H), carried by the parcel so that referred particles bring
      theirs along.

    One parcel is one particle (nParticle is ignored), radius d/2.

    The sub-cycles follow the Hertz contact time at the largest of the
    relative surface speed, the speed of the cohesive well and the speed
    equivalent to the largest elastic energy stored in a contact
    (subCycleChoice). For the first step, before any contact has
    been evaluated, the initial overlaps are checked over all local pairs
    once, so that a compressed start is resolved from its first step.

Usage
    In constant/<cloud>Properties:
    \verbatim
    subModels
    {
        collisionModel pairCollision;

        pairCollisionCoeffs
        {
            maxInteractionDistance 2.5e-5;  // > largest diameter [m]
            writeReferredParticleCloud no;
            pairModel   granularContact;
            granularContactCoeffs
            {
                E           1e7;    // Young's modulus [Pa]
                nu          0.3;    // Poisson's ratio [-]
                gamma       0.3;    // normal damping, eq. 8 [Pa s]
                kappa       1e3;    // tangential stiffness, eq. 10 [N/m]
                mu          2;      // friction coefficient [-]
                omegaWet    20e3;   // omega_i in the liquid [N/m^2]
                omegaDry    150e3;  // omega_o outside [N/m^2]
                collisionResolutionSteps 50;  // optional
            }
            wallModel   noWall;     // or granularWall
        }
    }
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        E           | Young's modulus [Pa], > 0                | yes |
        nu          | Poisson's ratio, in (-1, 0.5)            | yes |
        gamma       | damping coefficient of eq. 8 [Pa s], >= 0 | yes |
        kappa       | tangential stiffness of eq. 10 [N/m], >= 0 | yes |
        mu          | friction coefficient of eq. 10, >= 0     | yes |
        omegaWet    | omega_i [N/m^2], >= 0                    | yes |
        omegaDry    | omega_o [N/m^2], >= 0 (warning if < omegaWet) | yes |
        collisionResolutionSteps | steps per Hertz contact time | no | 50
        forceRampTime | PairModel's ramp of all forces [s]     | no  | 0
    \endtable

SourceFiles
    GranularContact.C

\*---------------------------------------------------------------------------*/

#ifndef GranularContact_H
#define GranularContact_H

#include "PairModel.H"
#include "subCycleChoice.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class GranularContact Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class GranularContact
:
    public PairModel<CloudType>
{
    // Private data

        //- The checked coefficients and their sub-cycle choice
        contactLawCoeffs coeffs_;
        subCycleChoice steps_;

        //- True once the first sub-cycle choice has been made
        mutable bool started_;


    // Private Member Functions

        //- Before the first step no contact has been evaluated: note the
        //  stored elastic energy of the initial overlaps directly (all
        //  local pairs, once)
        void noteInitialOverlaps() const;


public:

    //- Runtime type information
    TypeName("granularContact");


    // Constructors

        //- Construct from dictionary
        GranularContact(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~GranularContact() = default;


    // Member Functions

        //- The coefficients
        const contactLawCoeffs& coeffs() const
        {
            return coeffs_;
        }

        //- The contact law limits the collision step
        virtual bool controlsTimestep() const;

        //- Sub-cycles from the Hertz contact time at the largest relative
        //  speed (see subCycleChoice)
        virtual label nSubCycles() const;

        //- Forces and torques of the contact between pA and pB
        virtual void evaluatePair
        (
            typename CloudType::parcelType& pA,
            typename CloudType::parcelType& pB
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "GranularContact.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
