/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::stabilityChecks

Description
    Stops a run before it turns into garbage (validation/stability): at the
    end of every fluid step, before it is written, the particle state and
    the liquid fraction are checked against the limits of the optional
    controlDict dictionary 'stabilityChecks'; a violation ends the run with
    a FatalError naming the limit, the value found and the parameters that
    set it. The last written time stays the last good state.

    Why these limits: Hertz's law (eq. 7) and the intersection-area
    cohesion (eq. 9) hold for h << r, and at h = 0.2 r a particle overlaps
    the neighbours of its neighbours, so pairs no longer add up; the
    capillary well gives a released particle at most
    sqrt(2 pi r^2 sigma (1 + |cos Theta|)^2/m) (1-5 m/s in the stability
    suite), so 100 m/s is a diverged integration, not physics; alpha's
    bound is the one MULES with the evaporation source keeps
    (validation/d2Law: |error| < 1e-13).

    Pairs are searched on each processor (pointBins): a pair across a
    processor boundary is not checked. Without a collision model particles
    pass through each other by design: their overlaps are not checked.

Usage
    In system/controlDict (all optional):
    \verbatim
    stabilityChecks
    {
        maxOverlap          0.2;    // largest overlap h/r_min of a pair
        maxParticleSpeed    100;    // [m/s]
        alphaTolerance      1e-6;   // alpha within [-tol, 1 + tol], tol > 0
    }
    \endverbatim

SourceFiles
    stabilityChecks.C

\*---------------------------------------------------------------------------*/

#ifndef stabilityChecks_H
#define stabilityChecks_H

#include "sprayGranuleCloud.H"
#include "contactLawCoeffs.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class stabilityChecks Declaration
\*---------------------------------------------------------------------------*/

class stabilityChecks
{
    // Private data

        const Time& runTime_;

        //- Largest overlap h/min(r_i, r_j) of a pair [-]
        scalar maxOverlap_;

        //- Largest particle speed [m/s]
        scalar maxParticleSpeed_;

        //- alpha within [-tol, 1 + tol]
        scalar alphaTolerance_;

        //- The cloud's collision model ("none": overlaps not checked)
        word collisionModel_;

        //- Its contact law's coefficients and their dictionary, to name
        //  them in a message (none without a granular law)
        autoPtr<contactLawCoeffs> law_;
        word lawDictName_;


    // Private Member Functions

        //- Where: " (controlDict stabilityChecks, <file>) at time t"
        string where() const;

        //- Check the particles: finite, no faster than the limit, no
        //  overlap above the limit
        void checkCloud
        (
            const sprayGranuleCloud& cloud,
            const scalar sigma,
            const scalar alphaMin,
            const scalar alphaMax
        ) const;


public:

    // Constructors

        //- Read the limits (a bad value is a FatalIOError naming keyword
        //  and file) and find the cloud's contact law
        stabilityChecks
        (
            const Time& runTime,
            const sprayGranuleCloud* cloudPtr
        );


    // Member Functions

        //- Check the fluid and the cloud at the end of a step; sigma the
        //  surface tension [N/m] for the message of the overlap limit
        void check
        (
            const volScalarField& alpha,
            const volVectorField& U,
            const sprayGranuleCloud* cloudPtr,
            const scalar sigma
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
