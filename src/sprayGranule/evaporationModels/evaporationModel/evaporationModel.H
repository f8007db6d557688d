/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::evaporationModel

Description
    Base class of the evaporation source in the liquid phase-fraction
    equation (eq. 4 of Breinlinger et al. 2015):

        d(alpha)/dt + div(U alpha) = alphaDotEv

    The model returns the explicit source Su = alphaDotEv [1/s] for one
    (sub-)step of the alpha equation, keeps the liquid-volume bookkeeping
    (initial volume, volume evaporated this step and in total) and writes it
    to <time>/uniform/evaporationState so that a restart continues it.

    Evaporation turns liquid volume into gas volume: the mixture stays
    incompressible (div(U) = 0), as in the paper.

Usage
    constant/evaporationProperties:
    \verbatim
    evaporationModel    diffusionControlled;   // or none
    diffusionControlledCoeffs { ... }
    \endverbatim

SourceFiles
    evaporationModel.C
    evaporationModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef evaporationModel_H
#define evaporationModel_H

#include "IOdictionary.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "HashPtrTable.H"
#include "HashTable.H"

namespace Foam
{

class evaporationModel
{
protected:

    // Protected data

        //- Liquid phase fraction (phase 1 of the mixture)
        const volScalarField& alpha1_;

        //- Liquid density [kg/m^3]
        const dimensionedScalar rhoLiquid_;

        //- The evaporationProperties dictionary
        const IOdictionary& dict_;

        //- Bookkeeping written with every time: initial liquid volume and
        //  volume evaporated so far [m^3] (global, identical on all ranks)
        IOdictionary state_;

        //- Liquid volume when the bookkeeping started [m^3]
        scalar initialLiquidVolume_;

        //- Liquid volume evaporated since the start [m^3]
        scalar evaporatedVolume_;

        //- Source of each alpha sub-step of the current time step, keyed by
        //  the sub-step's time index. The first evaluation in a sub-step is
        //  the one MULES applies (predictor or explicit solve from the old
        //  alpha); later includes of alphaSuSp.H in the same sub-step (alpha
        //  correctors, PIMPLE outer correctors) reuse it, so the bookkeeping
        //  counts each sub-step once.
        HashPtrTable<volScalarField::Internal, label, Hash<label>> SuCache_;

        //- Volume removed by each cached sub-step source [m^3]
        HashTable<scalar, label, Hash<label>> stepVolumes_;


    // Protected Member Functions

        //- Source [1/s] for a sub-step of length deltaT; sets the volume it
        //  removes [m^3]. The base gives zero.
        virtual tmp<scalarField> calcSu(const scalar deltaT, scalar& volume);


public:

    //- Runtime type information
    TypeName("evaporationModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        evaporationModel,
        dictionary,
        (
            const IOdictionary& dict,
            const volScalarField& alpha1,
            const dimensionedScalar& rhoLiquid
        ),
        (dict, alpha1, rhoLiquid)
    );


    // Constructors

        evaporationModel
        (
            const IOdictionary& dict,
            const volScalarField& alpha1,
            const dimensionedScalar& rhoLiquid
        );

        //- Select from constant/evaporationProperties (read and registered
        //  on the mesh, so the model's dictionary lives as long as the mesh)
        static autoPtr<evaporationModel> New
        (
            const volScalarField& alpha1,
            const dimensionedScalar& rhoLiquid
        );

    //- Destructor
    virtual ~evaporationModel() = default;


    // Member Functions

        //- False for the 'none' model: the solver then skips everything
        virtual bool active() const
        {
            return false;
        }

        //- Update the evaporation rate from the current interface; called
        //  once per fluid time step, before the PIMPLE loop. Derived
        //  models call the base to start the step's bookkeeping.
        virtual void correct();

        //- Explicit source [1/s] of the alpha sub-step of length deltaT now
        //  being solved, limited so that no cell is emptied below zero
        const volScalarField::Internal& Su(const scalar deltaT);

        //- Largest time step for which the evaporating interface moves
        //  less than maxCo cells [s]; GREAT when it does not move
        virtual scalar maxDeltaT(const scalar maxCo) const
        {
            return GREAT;
        }

        //- False once no cell is left in which the source can act (the
        //  liquid left is a haze below the interface band, which eq. 5,
        //  proportional to |grad(alpha)|, no longer evaporates)
        virtual bool interfaceLeft() const
        {
            return true;
        }

        //- Liquid volume in the domain [m^3]
        scalar liquidVolume() const;

        //- Liquid volume evaporated so far [m^3]
        scalar evaporatedVolume() const
        {
            return evaporatedVolume_;
        }

        //- Initial liquid volume [m^3]
        scalar initialLiquidVolume() const
        {
            return initialLiquidVolume_;
        }

        //- Close the time step's bookkeeping and print one log line:
        //  liquid volume, evaporated this step and in total, balance error
        void report();
};


} // End namespace Foam

#endif
