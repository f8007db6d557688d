/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "massWeightedSpread.H"
#include "fvMesh.H"
#include "extrapolatedCalculatedFvPatchFields.H"

template<class Type>
Foam::tmp<Foam::Field<Type>> Foam::sprayGranule::neighbourhoodSum
(
    const GeometricField<Type, fvPatchField, volMesh>& vf
)
{
    const fvMesh& mesh = vf.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const Field<Type>& v = vf.primitiveField();

    tmp<Field<Type>> tsum(new Field<Type>(v));
    Field<Type>& sum = tsum.ref();

    forAll(own, facei)
    {
        sum[own[facei]] += v[nei[facei]];
        sum[nei[facei]] += v[own[facei]];
    }

    forAll(vf.boundaryField(), patchi)
    {
        const fvPatchField<Type>& pf = vf.boundaryField()[patchi];
        if (pf.coupled())
        {
            const Field<Type> pnf(pf.patchNeighbourField());
            const labelUList& fc = pf.patch().faceCells();
            forAll(fc, i)
            {
                sum[fc[i]] += pnf[i];
            }
        }
    }

    return tsum;
}


Foam::tmp<Foam::volScalarField> Foam::sprayGranule::cellMass
(
    const volScalarField& rho,
    const word& name
)
{
    const fvMesh& mesh = rho.mesh();
    tmp<volScalarField> tm
    (
        new volScalarField
        (
            IOobject(name, mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(dimMass, Zero),
            extrapolatedCalculatedFvPatchScalarField::typeName
        )
    );
    tm.ref().primitiveFieldRef() = rho.primitiveField()*mesh.V().field();
    tm.ref().correctBoundaryConditions();
    return tm;
}


Foam::tmp<Foam::volVectorField> Foam::sprayGranule::massWeightedSpread
(
    const volVectorField& f,
    const volScalarField& rho
)
{
    const fvMesh& mesh = f.mesh();
    const scalarField& V = mesh.V().field();

    // Cell masses, with coupled neighbours' values on processor patches
    const tmp<volScalarField> tm(cellMass(rho, "spreadMass"));
    const volScalarField& m = tm();

    // Force per unit of neighbourhood mass, G_i = F_i/S_i
    volVectorField G
    (
        IOobject("spreadG", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimForce/dimMass, Zero),
        extrapolatedCalculatedFvPatchVectorField::typeName
    );
    const scalarField S(neighbourhoodSum(m));
    G.primitiveFieldRef() = f.primitiveField()*V/max(S, VSMALL);
    G.correctBoundaryConditions();

    tmp<volVectorField> tfNew
    (
        new volVectorField
        (
            IOobject(f.name() + "Spread", mesh.time().timeName(), mesh),
            f
        )
    );
    tfNew.ref().primitiveFieldRef() =
        rho.primitiveField()*neighbourhoodSum(G);
    tfNew.ref().correctBoundaryConditions();

    return tfNew;
}


// Instantiations for the field types the library uses
template Foam::tmp<Foam::scalarField>
Foam::sprayGranule::neighbourhoodSum(const volScalarField&);
template Foam::tmp<Foam::vectorField>
Foam::sprayGranule::neighbourhoodSum(const volVectorField&);
