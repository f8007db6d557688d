/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::GranularWall

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    Wall model for OpenFOAM's PairCollision with the same contact law as
    granularContact (eqs. 7-10 and 15-16 of Breinlinger et al. 2015), the
    wall being a body of infinite radius and mass: rBar = r, the cohesive
    area is the disc pi (r^2 - d^2) the wall cuts from the sphere, and
    omega_eff uses the particle's own alpha (a wall has none). The
    coefficients describe the particle-wall contact, with the same
    keywords, meaning and checks as granularContact's.

    Edge and corner ("sharp") sites get elasticity, damping and friction but
    no cohesion, as in OpenFOAM's wallSpringSliderDashpot: a disc area is
    meaningless there. The droplet cases never touch a wall (use noWall);
    this model serves the verification cases.

Usage
    \verbatim
    pairCollisionCoeffs
    {
        ...
        wallModel   granularWall;
        granularWallCoeffs
        {
            E           1e7;
            nu          0.3;
            gamma       0;
            kappa       1e3;
            mu          0.3;
            omegaWet    0;
            omegaDry    0;
            collisionResolutionSteps 50;
        }
    }
    \endverbatim

    Keywords: see contactLawCoeffs.H (all mandatory except
    collisionResolutionSteps, default 50).

SourceFiles
    GranularWall.C

\*---------------------------------------------------------------------------*/

#ifndef GranularWall_H
#define GranularWall_H

#include "WallModel.H"
#include "subCycleChoice.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class GranularWall Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class GranularWall
:
    public WallModel<CloudType>
{
    // Private data

        //- The checked coefficients and their sub-cycle choice
        contactLawCoeffs coeffs_;
        subCycleChoice steps_;


    // Private Member Functions

        //- The contact with one wall site
        void evaluateSite
        (
            typename CloudType::parcelType& p,
            const point& site,
            const WallSiteData<vector>& data,
            const bool cohesion
        ) const;


public:

    //- Runtime type information
    TypeName("granularWall");


    // Constructors

        //- Construct from dictionary
        GranularWall(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~GranularWall() = default;


    // Member Functions

        //- The particle's radius, d/2
        virtual scalar pREff(const typename CloudType::parcelType& p) const;

        //- The contact law limits the collision step
        virtual bool controlsTimestep() const;

        //- Sub-cycles from the Hertz contact time against the wall
        virtual label nSubCycles() const;

        //- Forces and torques of the wall contacts of p
        virtual void evaluateWall
        (
            typename CloudType::parcelType& p,
            const List<point>& flatSitePoints,
            const List<WallSiteData<vector>>& flatSiteData,
            const List<point>& sharpSitePoints,
            const List<WallSiteData<vector>>& sharpSiteData
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "GranularWall.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
