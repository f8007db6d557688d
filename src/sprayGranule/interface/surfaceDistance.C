/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "surfaceDistance.H"
#include "distanceBand.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::volScalarField& Foam::sprayGranule::surfaceDistance
(
    const volScalarField& alpha,
    const label nLayers,
    const word& name
)
{
    const fvMesh& mesh = alpha.mesh();
    const scalar alphaB = 0.5;

    volScalarField* DPtr =
        mesh.getObjectPtr<volScalarField>(name);
    if (!DPtr)
    {
        DPtr = new volScalarField
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar("D", dimLength, GREAT),
            calculatedFvPatchScalarField::typeName
        );
        DPtr->store();
    }
    volScalarField& D = *DPtr;
    scalarField& Di = D.primitiveFieldRef();
    Di = GREAT;

    // The normal carried along with the distance (distanceBand.H)
    volVectorField N
    (
        IOobject
        (
            name + ":normal",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedVector(dimless, Zero),
        calculatedFvPatchVectorField::typeName
    );
    labelField layer;
    distanceBand(alpha, nLayers, crossingRule::nearest, D, N, layer);

    // Far from the surface: +-GREAT by phase, i.e. no contact
    forAll(Di, c)
    {
        if (layer[c] < 0)
        {
            Di[c] = (alpha[c] >= alphaB ? GREAT : -GREAT);
        }
    }

    // Walls and other plain patches take the cell value (zero gradient):
    // their point values then continue the distance instead of +-GREAT
    D.correctBoundaryConditions();
    volScalarField::Boundary& Db = D.boundaryFieldRef();
    forAll(Db, patchi)
    {
        if (!Db[patchi].coupled())
        {
            Db[patchi] = Db[patchi].patchInternalField();
        }
    }

    return D;
}


// ************************************************************************* //
