/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::contactLawCoeffs

Description
    The checked coefficients of the contact law of section 2.2 (eqs. 7-10)
    and 15-16 of Breinlinger et al. (2015), read from a model's Coeffs
    dictionary: the pair model granularContact, the wall model
    granularWall and the engine granularCollision (pairs and walls). The
    law itself is the pure functions of contactLaws/; the collision
    sub-cycles the coefficients imply are subCycleChoice's.

    Every keyword is mandatory except collisionResolutionSteps,
    cohesionArea and wetness; a missing keyword or a value out of range is a
    FatalIOError naming the keyword, the dictionary's file and the rule.
    omegaWet > omegaDry is allowed with a warning (the paper always keeps
    omega_i <= omega_o).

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

    wetness: the alpha_i of eq. 16 for each particle. cell (the default) is
    the VoF alpha interpolated at its centre (setParcelAlpha): over an
    interface cell it blends wet and dry across a cell width, 1.65 particle
    diameters at the tutorial's resolution, so a particle the surface has
    left still counts as a third wet. immersion is the particle's own
    immersed volume fraction from the depth of the capillary force (eq. 14,
    the same signed depth): 0 once the surface has passed it, 1 once it is
    under. Needs the engine (the depth is its linearised surface's) and the
    capillary force.

    rollingResistance: a model extension (eq. 10 resists sliding only; a
    bonded pair rolls round itself freely). none (the default, the paper's
    law), or a torque against the pair's relative rolling with the limit
    rollingFriction rBar L (contactLaws/rollingResistance.H), L the bond
    (cohesion: eq. 9's force, none between particles without cohesion) or
    the whole normal force (normal: LIGGGHTS' rolling_friction cdt).
    Viscous below rollingViscousSpeed. rollingFriction and
    rollingViscousSpeed are refused with rollingResistance none. Only the
    granularCollision engine applies it, to particle pairs (not walls).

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
        wetness     cell;            // or immersion (optional)
        rollingResistance none;      // or cohesion, normal (optional)
        rollingFriction   0.1;       // mu_r, with cohesion or normal
        rollingViscousSpeed 100;     // [rad/s] (optional)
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
        cohesionArea | current or maximum (above)             | no  | current
        wetness     | cell or immersion (above)                | no  | cell
        rollingResistance | none, cohesion or normal (above)   | no  | none
        rollingFriction | mu_r, 0 < mu_r <= 1 (not with none)  | with cohesion, normal |
        rollingViscousSpeed | [rad/s], > 0 (not with none)     | no  | 100
    \endtable

SourceFiles
    contactLawCoeffs.C

\*---------------------------------------------------------------------------*/

#ifndef contactLawCoeffs_H
#define contactLawCoeffs_H

#include "dictionary.H"
#include "Enum.H"
#include "contactLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The load L of the rolling resistance's limit mu_r rBar L
enum class rollingLoad
{
    none,
    cohesion,
    normal
};


/*---------------------------------------------------------------------------*\
                      Class contactLawCoeffs Declaration
\*---------------------------------------------------------------------------*/

class contactLawCoeffs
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

        //- alpha of eq. 16 from the particle's immersion (wetness
        //  immersion) instead of the cell's alpha
        bool wetnessImmersion_;

        //- The load of the rolling resistance (rollingResistance)
        rollingLoad rollingLoad_;

        //- mu_r of the rolling resistance [-]
        scalar rollingFriction_;

        //- Relative rolling speed below which it is viscous [1/s]
        scalar rollingViscousSpeed_;


public:

    //- The choices of rollingResistance
    static const Enum<rollingLoad> rollingLoadNames;

    //- Fewer steps per contact than this under-resolve the contact
    static const scalar minResolutionSteps;


    // Constructors

        //- Read and check from the model's Coeffs dictionary
        explicit contactLawCoeffs(const dictionary& coeffDict);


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

        //- True for wetness immersion
        bool wetnessImmersion() const
        {
            return wetnessImmersion_;
        }

        //- The rolling resistance's load (rollingLoad::none: off)
        rollingLoad rollingResistance() const
        {
            return rollingLoad_;
        }

        //- mu_r [-] (0 without rolling resistance)
        scalar rollingFriction() const
        {
            return rollingFriction_;
        }

        //- The rolling resistance's viscous speed [1/s]
        scalar rollingViscousSpeed() const
        {
            return rollingViscousSpeed_;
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

        //- Speed a pair at rest gains falling into the cohesive well [m/s]:
        //  sqrt(2 W/m*) with W = (pi/5) omega rBar h_eq^2, h_eq =
        //  (3 pi omega sqrt(rBar)/Ebar)^2 (small-overlap form of the balance
        //  (2/3) Ebar sqrt(rBar) h^{3/2} = omega A(h)), omega the larger
        //  of the two cohesions
        scalar cohesiveSpeed(const scalar mStar, const scalar rBar) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
