/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::NoWall

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    The "none" wall model: no wall force, never limits the collision step.
    OpenFOAM's PairCollision always requires a wallModel and v1912 has no
    null one; the droplet cases never touch a wall.

    Its effective radius is zero, so PairCollision's wall search finds no
    site: what remains is one nearest-point test per wall face within
    maxInteractionDistance of each parcel near a wall, and nothing away
    from walls.

Usage
    \verbatim
    pairCollisionCoeffs
    {
        ...
        wallModel   noWall;
        noWallCoeffs {}
    }
    \endverbatim
    No coefficients, but OpenFOAM's WallModel base insists on a
    noWallCoeffs dictionary: give it empty.

SourceFiles
    NoWall.C

\*---------------------------------------------------------------------------*/

#ifndef NoWall_H
#define NoWall_H

#include "WallModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                            Class NoWall Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class NoWall
:
    public WallModel<CloudType>
{
public:

    //- Runtime type information
    TypeName("noWall");


    // Constructors

        //- Construct from dictionary
        NoWall(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~NoWall() = default;


    // Member Functions

        //- Zero: no wall site is ever in range
        virtual scalar pREff(const typename CloudType::parcelType&) const
        {
            return 0;
        }

        //- Never limits the collision step
        virtual bool controlsTimestep() const
        {
            return false;
        }

        //- One sub-cycle (not used: controlsTimestep is false)
        virtual label nSubCycles() const
        {
            return 1;
        }

        //- Nothing
        virtual void evaluateWall
        (
            typename CloudType::parcelType&,
            const List<point>&,
            const List<WallSiteData<vector>>&,
            const List<point>&,
            const List<WallSiteData<vector>>&
        ) const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "NoWall.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
