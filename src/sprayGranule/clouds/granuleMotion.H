/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::granuleMotion

Description
    How a granule's particles move, split into its rigid parts (the same
    split as bin/granuleMotion does for written fields): the centre-of-mass
    velocity V, the angular velocity Omega of the best rigid rotation about
    the centre of mass (I Omega = L of the particle centres), and what is
    left; with the rms and the 99th percentile of the particles' speeds.

    Why: the morphology is decided by the particles' motion relative to
    each other and to the receding surface; drift and spin of the whole
    granule come from forces on the drop as a whole, which a drying drop
    does not have (validation/couplingArtefacts).

    Collective: every processor must construct it. The percentile gathers
    every speed on the master.

SourceFiles
    granuleMotion.C

\*---------------------------------------------------------------------------*/

#ifndef granuleMotion_H
#define granuleMotion_H

#include "sprayGranuleCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Struct granuleMotion Declaration
\*---------------------------------------------------------------------------*/

struct granuleMotion
{
    //- Number of particles
    label n;

    //- Centre of mass [m], its velocity [m/s]
    point X;
    vector V;

    //- Angular velocity of the best rigid rotation about X [1/s]
    vector Omega;

    //- rms speed, rms of the residual after V + Omega x r, 99th percentile
    //  and largest speed [m/s]
    scalar rmsU;
    scalar rmsResidual;
    scalar p99;
    scalar maxU;

    //- Of the cloud's particles
    explicit granuleMotion(const sprayGranuleCloud& cloud);

    //- One log line
    void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
