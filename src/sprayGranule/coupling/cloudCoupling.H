/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::cloudCoupling

Description
    The particles' reaction on the carrier, eq. 11 of Breinlinger et al.
    (2015): the sum of the coupling forces of the particles in a cell over
    the cell's volume, f_c = F^coup/V_cell, in the momentum equation.

    After the cloud has evolved, its momentum source (UTrans: minus the
    coupled impulses along each particle's DEM path, and UCoeff: the
    semi-implicit drag's coefficient) becomes
    - SU(): the momentum matrix source, the semi-implicit drag's two parts
      -Sp(UCoeff/(V dt), U) and UCoeff/(V dt) U^n together, cell-centred
      like the ddt term they resemble (split between matrix and face
      fluxes they do not cancel where UCoeff varies: the carrier lost ~18 %
      of the momentum the particles handed over, validation/momentum);
    - force(): the particles' impulse as a force density [N/m^3], which
      (forceIn faces) also enters the pressure equation's body-force flux
      like gravity (faceFlux()), so that the pressure can balance its
      irrotational part, or (forceIn cells) goes into SU() as well;
    - and, after the fluid solve, correctParticles() hands every particle
      its share of the carrier's velocity change that the implicit drag
      term took from it (the engine's drag conservative), so the momentum
      exchange is exact.

    How a reaction is deposited (deposition):
    - cell: in the particle's cell, eq. 11 as printed;
    - massWeighted: spread by mass over the cell and its face neighbours,
      total kept (massWeightedSpread.H), so the reaction of a capillary
      force lands on the liquid, not on a gas-filled cell of density 1;
    - rigidLiquid: the reactions' total force and their torque about the
      liquid's centroid as a rigid acceleration of the liquid (liquidBody):
      momentum and angular momentum are handed over exactly, and no
      reaction drives a current. For the drying drop, whose liquid does not
      see the unresolved menisci between the particles: a capillary force
      pulls a particle by its contact line, and the pull's reaction on the
      resolved liquid is a force on the drop as a whole, not a jet in the
      particle's cell. With the engine and liquidFrameDrag the liquid's
      rigid motion is integrated with the particles (exact and stable);
    - liquidBody: the reactions stay with the liquid body of the drag in the
      liquid's frame (liquidFrameDrag frame body), which the DEM integrates
      with the particles: momentum and angular momentum of particles and
      liquid body are exact, and the resolved VoF liquid, which evolves by
      evaporation and surface tension, is not driven by the particles;
    - none: the reactions are held by the drop's frame (liquidFrameDrag
      frame fixed: a drop that rests), their sum reported every step; the
      resolved liquid is not driven.
    The reactions' moment about their cells' centres, which the cell
    average loses, can be restored as a couple per cell (torque cells:
    torqueCouple.H; engine only).

Usage
    In constant/<cloud>Properties (all optional, defaults shown):
    \verbatim
    coupling
    {
        deposition  massWeighted;   // or cell, rigidLiquid, liquidBody, none
        alpha       alpha.water;    // the liquid of rigidLiquid
        forceIn     faces;          // or cells
        torque      none;           // or cells
        drag        conservative;   // or stock (engine's drag share)
    }
    \endverbatim

    \table
        Property    | Description                              | Required | Default
        deposition  | cell, massWeighted, rigidLiquid, liquidBody, none | no | massWeighted
        alpha       | the liquid's volume fraction (rigidLiquid) | no | alpha.water
        forceIn     | faces (body-force flux) or cells (matrix) | no  | faces
        torque      | none or cells (the lost couple restored)  | no  | none
        drag        | conservative (exact share) or stock (Sp dt) | no | conservative
    \endtable

SourceFiles
    cloudCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef cloudCoupling_H
#define cloudCoupling_H

#include "sprayGranuleCloud.H"
#include "cloudCouplingCoeffs.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatrices.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class cloudCoupling Declaration
\*---------------------------------------------------------------------------*/

class cloudCoupling
{
    // Private data

        //- The carrier's density (mass-weighted deposition)
        const volScalarField& rho_;

        //- The liquid's density (rigidLiquid) [kg/m^3]
        scalar rhoL_;

        //- The choices (the coupling sub-dictionary; defaults without a
        //  cloud)
        cloudCouplingCoeffs coeffs_;

        //- Explicit part: the particles' impulse as a force density
        //  [N/m^3] (cloudForce, written with the fields)
        volVectorField force_;

        //- The momentum matrix source
        tmp<fvVectorMatrix> SU_;


    // Private Member Functions

        //- The reactions as a rigid acceleration of the liquid
        void depositRigid(sprayGranuleCloud& cloud, const volVectorField& U);


public:

    // Constructors

        //- For the carrier U, rho and the cloud (null: none)
        cloudCoupling
        (
            const volVectorField& U,
            const volScalarField& rho,
            const sprayGranuleCloud* cloudPtr
        );


    // Member Functions

        //- The reaction of the evolved cloud, for the carrier U
        void correct(sprayGranuleCloud& cloud, volVectorField& U);

        //- The momentum matrix source
        const fvVectorMatrix& SU() const
        {
            return SU_();
        }

        //- The explicit force density [N/m^3]
        const volVectorField& force() const
        {
            return force_;
        }

        //- Its body-force flux in the pressure equation, rAUf (f_f & S_f)
        //  as gravity's (the form fvc::flux(rAU*F) dropped about half of a
        //  liquid cell's force on a face to a gas cell, where rAU is 1000x
        //  larger: validation/momentum)
        tmp<surfaceScalarField> faceFlux(const surfaceScalarField& rAUf) const
        {
            return rAUf*(fvc::interpolate(force_) & force_.mesh().Sf());
        }

        //- After the fluid solve: every particle's share of the carrier's
        //  velocity change that the semi-implicit drag took from it
        //  (engine, drag conservative)
        void correctParticles
        (
            sprayGranuleCloud& cloud,
            const volVectorField& U
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
