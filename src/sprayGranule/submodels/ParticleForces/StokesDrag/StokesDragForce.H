/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::StokesDragForce

Group
    grpLagrangianIntermediateForceSubModels

Description
    Stokes drag, eq. 12 of
        \verbatim
        Breinlinger, Hashibon, Kraft (2015).
        Simulation of the spray drying of single granules: the correlation
        between microscopic forces and granule morphology.
        J. Am. Ceram. Soc. 98(6), 1778-1786.
        \endverbatim
    with the relative velocity, as the paper's text asks:
        \f[
            \vec{F} = 6 \pi \mu r (\vec{u} - \vec{v})
        \f]
    with mu the dynamic viscosity interpolated to the particle (the VoF
    mixture's in a two-phase run), u the fluid and v the particle velocity.

    Why not the stock sphereDrag: it gives
    6 pi mu r (1 + Re^{2/3}/6) (Schiller-Naumann in Putnam's form), which
    tends to Stokes only as Re -> 0 (+0.8 % at Re = 0.01, +3.6 % at
    Re = 0.1, +17 % at Re = 1), and its Re needs the carrier density rhoc,
    which jumps 1000-fold across the VoF interface. This force is exactly
    eq. 12 at every Re and does not depend on rhoc.

    Returned as the implicit coefficient Sp = 6 pi mu r of a coupled force,
    so the parcel integrator treats it implicitly (stable at any step) and
    its reaction enters the carrier through UTrans/UCoeff (eq. 11).

    The paper's granule runs switch drag off (section 2.3): leave
    stokesDrag out of particleForces there.

Usage
    \verbatim
    particleForces
    {
        stokesDrag;
    }
    \endverbatim

    \table
        Property    | Description                              | Required | Default
        (none)      | mu comes from the cloud's carrier viscosity field | - | -
    \endtable

SourceFiles
    StokesDragForce.C

\*---------------------------------------------------------------------------*/

#ifndef StokesDragForce_H
#define StokesDragForce_H

#include "ParticleForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class StokesDragForce Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class StokesDragForce
:
    public ParticleForce<CloudType>
{
public:

    //- Runtime type information
    TypeName("stokesDrag");


    // Constructors

        //- Construct from mesh
        StokesDragForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        //- Construct copy
        StokesDragForce(const StokesDragForce& df) = default;

        //- Construct and return a clone
        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new StokesDragForce<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~StokesDragForce() = default;


    // Member Functions

        // Evaluation

            //- Drag as the implicit coupled coefficient 6 pi mu r [kg/s]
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
    #include "StokesDragForce.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
