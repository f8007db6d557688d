/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Class
    Foam::sprayGranule::faceReconstruction

Description
    fvc::reconstruct of a face scalar field, with the mesh's part kept:
        reconstruct(s)_c = (sum_f S^_f S_f)^-1 . sum_f S^_f s_f,
    S^ = S/|S|. The unit normals S^ and the inverse of each cell's tensor
    are geometry: fvc::reconstruct builds both again at every call, as
    tensor fields. Here they are built once per mesh (with the same fvc
    operations, so the inverse is fvc's) and each call only sums S^ s over
    the faces in fvc::surfaceSum's order (internal faces, then the patches'
    faces): the values are fvc::reconstruct's to the last bit. The inverse
    is also the rigid liquid's moments' weight (rigidLiquidCorrection.C).

    A MeshObject on the fvMesh: deleted when the mesh moves or changes.

SourceFiles
    faceReconstruction.C

\*---------------------------------------------------------------------------*/

#ifndef sprayGranuleFaceReconstruction_H
#define sprayGranuleFaceReconstruction_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{

/*---------------------------------------------------------------------------*\
                     Class faceReconstruction Declaration
\*---------------------------------------------------------------------------*/

class faceReconstruction
:
    public MeshObject<fvMesh, MoveableMeshObject, faceReconstruction>
{
    // Private data

        //- The unit face normals S/|S|, internal faces
        vectorField SfHat_;

        //- ... and the patches' faces
        List<vectorField> patchSfHat_;

        //- (sum_f S^_f S_f)^-1 per cell
        tensorField invT_;


public:

    //- Runtime type information
    TypeName("faceReconstruction");


    // Constructors

        //- Build the geometry of mesh
        explicit faceReconstruction(const fvMesh& mesh);


    //- Destructor
    virtual ~faceReconstruction() = default;


    // Member Functions

        //- The cell values of fvc::reconstruct(s)
        tmp<vectorField> reconstruct(const surfaceScalarField& s) const;

        //- (sum_f S^_f S_f)^-1 per cell
        const tensorField& invT() const
        {
            return invT_;
        }

        //- The mesh moved: build again
        virtual bool movePoints()
        {
            return false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sprayGranule
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
