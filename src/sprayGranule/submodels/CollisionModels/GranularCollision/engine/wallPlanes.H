/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::wallPlanes

Description
    The DEM engine's walls: none, or infinite planes, one per distinct
    (normal, offset) of the mesh's wall faces (walls planes: exact for a
    convex domain of flat walls, such as a box; a curved wall would give a
    plane per face and is refused above 64 planes). Wall faces of all
    processors are collected, so every processor has every plane.

    Holds the particle-wall coefficients (wallCoeffs, default the pairs'),
    their sub-cycle choice, the (particle, wall) pairs within the skin at
    the last list build (no other can touch before the next build) and the
    tangential history of each (particle, wall); between fluid steps the
    histories live in the parcels' wall records, keyed like granularWall's
    (the site relative to the particle).

SourceFiles
    wallPlanes.C

\*---------------------------------------------------------------------------*/

#ifndef wallPlanes_H
#define wallPlanes_H

#include "demParticles.H"
#include "subCycleChoice.H"
#include "polyMesh.H"
#include <unordered_map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class wallPlanes Declaration
\*---------------------------------------------------------------------------*/

class wallPlanes
{
    // Private data

        //- The particle-wall coefficients (walls planes only)
        autoPtr<contactLawCoeffs> coeffsPtr_;

        //- Their sub-cycle choice
        autoPtr<subCycleChoice> stepsPtr_;

        //- A point of each plane and its unit normal into the domain
        DynamicList<point> point_;
        DynamicList<vector> normal_;

        //- (particle, wall) pairs within the skin, as i*nWalls + wall
        DynamicList<label> candidates_;

        //- Tangential history of each candidate
        DynamicList<vector> xi_;

        //- Histories waiting for the next selection (from the records, or
        //  of the candidates of the last one), by i*nWalls + wall
        std::unordered_map<label, vector> pending_;


    // Private Member Functions

        //- Collect the planes of the mesh's wall patches
        void findPlanes(const polyMesh& mesh, const dictionary& dict);


public:

    // Constructors

        //- Read 'walls none | planes' (and wallCoeffs) from the engine's
        //  coefficients; find the planes (collective)
        wallPlanes(const polyMesh& mesh, const dictionary& dict);

        //- Copy
        wallPlanes(const wallPlanes& w);


    // Member Functions

        // Access

            //- Number of planes
            label size() const
            {
                return normal_.size();
            }

            //- Signed distance of x from plane wi (positive inside)
            scalar distance(const label wi, const vector& x) const
            {
                return (x - point_[wi]) & normal_[wi];
            }

            const vector& normal(const label wi) const
            {
                return normal_[wi];
            }

            //- Set the history of particle i against plane wi for the next
            //  candidate selection (a collision record)
            void setPending(const label i, const label wi, const vector& xi)
            {
                pending_[i*size() + wi] = xi;
            }

            //- Call visit(i, wi, xi) for every candidate
            template<class Visit>
            void forCandidates(Visit visit) const
            {
                const label nW = size();
                forAll(candidates_, k)
                {
                    const label i = candidates_[k]/nW;
                    visit(i, candidates_[k] - i*nW, xi_[k]);
                }
            }

            //- The wall coefficients' sub-cycle choice (walls planes only)
            const subCycleChoice& steps() const
            {
                return stepsPtr_();
            }


        // Evaluation

            //- Bytes held
            std::size_t memoryBytes() const
            {
                return
                    demMemory::bytes(candidates_) + demMemory::bytes(xi_)
                  + demMemory::bytes(pending_)
                  + demMemory::bytes(point_) + demMemory::bytes(normal_);
            }

            //- Forget every history (a new fluid step)
            void clearHistories();

            //- The (particle, wall) pairs within r + skin, carrying the
            //  histories over
            void selectCandidates(const demParticles& p, const scalar skin);

            //- Add the wall contact forces and torques to p.F, p.T (the
            //  history advances by dt) and note the largest normal speed
            //  squared in vn2Max; with note, every contact's stored energy
            //  goes to the sub-cycle choice; a non-empty dampingTensor gets
            //  each contact's c n n, c the damping coefficient of eq. 8
            //  [kg/s]
            void addForces
            (
                demParticles& p,
                const scalar dt,
                const bool note,
                scalar& vn2Max,
                UList<symmTensor>& dampingTensor
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
