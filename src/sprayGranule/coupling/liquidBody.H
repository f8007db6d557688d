/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::liquidBody

Description
    The liquid of a VoF field as a rigid body: its mass M = sum rho_l alpha V,
    centroid X, inertia tensor I about X, and the rigid motion that carries
    its momentum and its angular momentum about X, U = P/M and
    Omega = I^-1 L (the cells' alpha clipped to [0, 1]).

    Why: in a drying drop the liquid has no physical flow but its drift and
    spin; the VoF's spurious currents and the cell-scale wrinkles of the
    surface are artefacts. A particle drag relative to the liquid's rigid
    motion (liquidFrameDrag) follows the drop without following the
    currents, and a reaction deposited as a rigid acceleration of the
    liquid (forceDensity, cloudCoupling's deposition rigidLiquid) moves the
    drop as a whole without driving currents, with its total force and its
    torque about X exactly the reactions' (sum V f = F and
    sum V (x - X) x f = T over the cells).

SourceFiles
    liquidBody.C

\*---------------------------------------------------------------------------*/

#ifndef liquidBody_H
#define liquidBody_H

#include "volFields.H"
#include "symmTensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class liquidBody Declaration
\*---------------------------------------------------------------------------*/

class liquidBody
{
    // Private data

        //- Mass [kg]
        scalar M_;

        //- Centroid [m]
        point X_;

        //- Inertia tensor about X [kg m^2]
        symmTensor I_;

        //- Velocity of the centroid [m/s] and angular velocity [1/s]
        vector U_;
        vector Omega_;


    // Private Member Functions

        //- Set the mass, centroid and inertia of the liquid of alpha
        //  (collective); the cells' masses, empty where there is no liquid
        tmp<scalarField> setMassProperties
        (
            const volScalarField& alpha,
            const scalar rhoL
        );


public:

    // Constructors

        //- No liquid
        liquidBody();

        //- The liquid of alpha, density rhoL [kg/m^3], moving with U
        //  (collective)
        liquidBody
        (
            const volScalarField& alpha,
            const scalar rhoL,
            const volVectorField& U
        );

        //- The liquid of alpha, density rhoL [kg/m^3], with the given
        //  rigid motion (collective)
        liquidBody
        (
            const volScalarField& alpha,
            const scalar rhoL,
            const vector& U,
            const vector& Omega
        );


    // Member Functions

        // Access

            scalar mass() const
            {
                return M_;
            }

            const point& centroid() const
            {
                return X_;
            }

            const symmTensor& inertia() const
            {
                return I_;
            }

            const vector& velocity() const
            {
                return U_;
            }

            const vector& omega() const
            {
                return Omega_;
            }

            //- Any liquid to speak of
            bool valid() const
            {
                return M_ > VSMALL && det(I_) > VSMALL*pow3(tr(I_));
            }


        // Edit

            //- Set the rigid motion (the DEM engine integrates it with the
            //  particles within a fluid step)
            void setMotion(const vector& U, const vector& Omega)
            {
                U_ = U;
                Omega_ = Omega;
            }


        // Evaluation

            //- The rigid motion's velocity at x [m/s]
            vector velocity(const point& x) const
            {
                return U_ + (Omega_ ^ (x - X_));
            }

            //- The force density [N/m^3] over the cells of alpha that gives
            //  the liquid the force F [N] and the torque T [N m] about X as
            //  a rigid acceleration, rhoL alpha (F/M + (I^-1 T) x (x - X))
            tmp<vectorField> forceDensity
            (
                const volScalarField& alpha,
                const scalar rhoL,
                const vector& F,
                const vector& T
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
