/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::LiquidFrameDragForce

Group
    grpLagrangianIntermediateForceSubModels

Description
    Stokes drag (eq. 12 of Breinlinger et al. 2015) relative to the liquid's
    rigid-body motion, on the particle's immersed volume fraction:
        \f[
            \vec{F} = 6 \pi \mu_d r f (\vec{U}_l + \vec{\Omega}_l \times
            (\vec{x} - \vec{X}_l) - \vec{v})
        \f]
    with U_l, Omega_l the translation and rotation of the liquid as a rigid
    body about its centroid X_l (liquidBody), f the
    fraction of the sphere's volume below the liquid surface, from the
    capillary force's depth (contactLaws::immersedFraction; without a
    capillary force the particle's alpha), and mu_d the drag viscosity.

    Why not the relative velocity to the local fluid (stokesDrag): in a
    drying drop the liquid has no physical flow but its drift and spin
    (paper, section 2.3); the VoF's spurious currents (13 mm/s on a static
    drop at 10 sigma0, 0.6 m/s among the particles) would drive every
    particle, whose response time in the liquid is a fraction of a
    microsecond. In the drop's frame the drag damps the particles' own
    motion (the capillary snap, the rattling in the packing) and keeps the
    granule with its liquid, and nothing else.

    Which rigid motion (frame):
    - fixed (default): rest in the mesh's frame, eq. 12 as printed
      (6 pi mu r v, the particle's own velocity), for a drop whose liquid
      is not driven by the particles ('deposition none') and carries no net
      surface-tension force (transportProperties surfaceTensionNetForce
      removed): the drop then rests, and the drag damps every motion of the
      particles against it, their drift and spin as a whole included. The
      reactions of the particles' coupled forces are held by that frame
      (the engine reports their sum): the liquid of the VoF, which the
      unresolved menisci between the particles would hold, is not driven;
    - body: the liquid as a body of the DEM: its mass, centroid
      and inertia from alpha at every fluid step, its motion its own, kept
      from step to step (and for a restart in
      <time>/uniform/lagrangian/<cloud>/liquidFrameDragState), changed only
      by the particles' coupled impulses (drag, capillary). Momentum and
      angular momentum of particles and liquid are then exact, and nothing
      of the VoF's velocity field (its spurious currents, the ragged flow
      of the last liquid among the particles) reaches the particles. Use it
      with cloudCoupling's 'deposition liquidBody': the resolved VoF liquid
      is not driven by the particles' unresolved reactions.
    - fluid: the translation and rotation that carry the VoF liquid's
      momentum and angular momentum, measured at every fluid step (use it
      with 'deposition rigidLiquid', which hands the reactions back to the
      VoF liquid as a rigid acceleration).
    With the engine granularCollision and a coupled cloud the liquid's
    rigid motion is integrated implicitly with the particles in every
    sub-step (it receives every coupled impulse), so the exchange is exact
    and stable for any ratio of particle to liquid mass (late in the drying
    the particles outweigh the liquid). The stock path takes the liquid's
    motion at the start of the fluid step (frame body: at rest).

    Why fixed is the default: measured on a 200 um granule (validation/
    couplingArtefacts), the VoF liquid's rigid-motion estimate of the last
    liquid among the particles reaches cm/s and hundreds of rad/s from its
    ragged currents, and a particle that follows it drifts with it; and a
    liquid body that only the particles push (frame body) becomes lighter
    than they are as it dries, so nothing keeps the granule from drifting
    and spinning under the fluctuating net of the capillary pulls.

    Not together with stokesDrag (FatalError).

Usage
    \verbatim
    particleForces
    {
        liquidFrameDrag
        {
            alpha   alpha.water;    // optional
            mu      6.5e-3;         // drag viscosity [Pa s], optional
            frame   fixed;          // or body, fluid; optional
        }
    }
    \endverbatim

    \table
        Property    | Description                              | Required | Default
        alpha       | liquid volume fraction field             | no  | alpha.water
        mu          | drag viscosity mu_d [Pa s], > 0          | no  | the liquid's rho nu (transportProperties)
        frame       | fixed, body or fluid (above)             | no  | fixed
    \endtable

SourceFiles
    LiquidFrameDragForce.C

\*---------------------------------------------------------------------------*/

#ifndef LiquidFrameDragForce_H
#define LiquidFrameDragForce_H

#include "ParticleForce.H"
#include "liquidBody.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType> class CapillaryForce;

/*---------------------------------------------------------------------------*\
                     Class LiquidFrameDragForce Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class LiquidFrameDragForce
:
    public ParticleForce<CloudType>
{
    // Private data

        //- Name of the liquid volume fraction field
        const word alphaName_;

        //- Density of the liquid [kg/m^3]
        scalar rhoL_;

        //- Drag viscosity [Pa s]
        scalar mu_;

        //- The frame: at rest, the liquid's own motion (body) or the VoF's
        //  (fluid)
        word frame_;
        bool frameBody_;

        //- The liquid as a rigid body at the start of the fluid step
        liquidBody body_;

        //- The body's motion at the end of the last fluid step (frame
        //  body), and its record for a restart
        mutable vector bodyU_;
        mutable vector bodyOmega_;
        autoPtr<regIOobject> statePtr_;

        //- The cloud's capillary force, for the depth (nullptr: alpha)
        mutable const CapillaryForce<CloudType>* capPtr_;

        //- The other forces have been looked at
        mutable bool checked_;


    // Private Member Functions

        //- Find the capillary force; refuse a second drag
        void checkForces() const;


public:

    //- The state object writes the body's motion
    friend class liquidFrameDragState;

    //- Runtime type information
    TypeName("liquidFrameDrag");


    // Constructors

        //- Construct from mesh
        LiquidFrameDragForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        //- Construct copy
        LiquidFrameDragForce(const LiquidFrameDragForce& df);

        //- Construct and return a clone
        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new LiquidFrameDragForce<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~LiquidFrameDragForce() = default;


    // Member Functions

        // Access

            //- The liquid at the start of the fluid step
            const liquidBody& body() const
            {
                return body_;
            }

            //- The liquid's density [kg/m^3]
            scalar rhoL() const
            {
                return rhoL_;
            }

            //- True for frame body
            bool frameBody() const
            {
                return frameBody_;
            }

            //- The body's motion at the end of the fluid step (the engine
            //  integrated it), for the next step (frame body)
            void setBodyMotion(const vector& U, const vector& Omega) const
            {
                bodyU_ = U;
                bodyOmega_ = Omega;
            }

            //- The particle's immersed volume fraction
            scalar immersedFraction
            (
                const typename CloudType::parcelType& p
            ) const;


        // Evaluation

            //- The liquid's rigid motion for this fluid step
            virtual void cacheFields(const bool store);

            //- Drag as the implicit coupled coefficient 6 pi mu_d r f
            //  [kg/s] towards the liquid's rigid motion at the particle
            virtual forceSuSp calcCoupled
            (
                const typename CloudType::parcelType& p,
                const typename CloudType::parcelType::trackingData& td,
                const scalar dt,
                const scalar mass,
                const scalar Re,
                const scalar muc
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "LiquidFrameDragForce.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
