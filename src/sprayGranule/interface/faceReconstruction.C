/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "faceReconstruction.H"
#include "fvcSurfaceIntegrate.H"
#include "volFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sprayGranule
{
    defineTypeNameAndDebug(faceReconstruction, 0);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sprayGranule::faceReconstruction::faceReconstruction(const fvMesh& mesh)
:
    MeshObject<fvMesh, MoveableMeshObject, faceReconstruction>(mesh),
    SfHat_(),
    patchSfHat_(mesh.boundary().size()),
    invT_()
{
    // As fvc::reconstruct builds them
    const surfaceVectorField SfHat(mesh.Sf()/mesh.magSf());
    const volTensorField T(fvc::surfaceSum(SfHat*mesh.Sf()));

    SfHat_ = SfHat.primitiveField();
    forAll(patchSfHat_, patchi)
    {
        patchSfHat_[patchi] = SfHat.boundaryField()[patchi];
    }
    invT_ = inv(T.primitiveField());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::sprayGranule::faceReconstruction::reconstruct
(
    const surfaceScalarField& s
) const
{
    const fvMesh& mesh = mesh_;
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& si = s.primitiveField();

    // fvc::surfaceSum(S^ s): the internal faces, then the patches' faces
    vectorField sum(mesh.nCells(), Zero);
    forAll(own, facei)
    {
        const vector v(SfHat_[facei]*si[facei]);
        sum[own[facei]] += v;
        sum[nei[facei]] += v;
    }
    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        const scalarField& ps = s.boundaryField()[patchi];
        const vectorField& pSfHat = patchSfHat_[patchi];
        forAll(fc, facei)
        {
            sum[fc[facei]] += pSfHat[facei]*ps[facei];
        }
    }

    tmp<vectorField> tr(new vectorField(mesh.nCells()));
    vectorField& r = tr.ref();
    forAll(r, c)
    {
        r[c] = invT_[c] & sum[c];
    }
    return tr;
}


// ************************************************************************* //
