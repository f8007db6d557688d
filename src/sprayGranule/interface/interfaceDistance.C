/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "interfaceDistance.H"
#include "distanceBand.H"
#include "workField.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sprayGranule::interfaceDistance
(
    const volScalarField& alpha,
    const label nLayers,
    labelField& layer
)
{
    const fvMesh& mesh = alpha.mesh();
    tmp<volScalarField> tD
    (
        workField<scalar>(mesh, "interfaceDistance", dimLength)
    );
    volScalarField& D = tD.ref();
    tmp<volVectorField> tN(workField<vector>(mesh, "interfaceNormal", dimless));

    distanceBand(alpha, nLayers, crossingRule::mean, D, tN.ref(), layer);

    // Beyond the band: a bounded value by phase
    scalarField& Di = D.primitiveFieldRef();
    forAll(Di, c)
    {
        if (layer[c] < 0)
        {
            const scalar h = Foam::cbrt(mesh.V()[c]);
            Di[c] = (alpha[c] >= 0.5 ? 1 : -1)*(nLayers + 1)*h;
        }
    }
    D.correctBoundaryConditions();

    return tD;
}


void Foam::sprayGranule::extendField
(
    volScalarField& f,
    labelField& layer,
    const label nLayers
)
{
    const fvMesh& mesh = f.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    scalarField& fi = f.primitiveFieldRef();

    tmp<volScalarField> tSet(workField<scalar>(mesh, "extendSet", dimless));
    volScalarField& isSet = tSet.ref();
    scalarField& seti = isSet.primitiveFieldRef();

    const label base = max(gMax(layer), label(0));

    for (label l = 1; l <= nLayers; ++l)
    {
        forAll(seti, c)
        {
            seti[c] = (layer[c] >= 0);
        }
        isSet.correctBoundaryConditions();
        f.correctBoundaryConditions();

        scalarField sum(mesh.nCells(), Zero);
        labelField count(mesh.nCells(), Zero);

        forAll(nei, facei)
        {
            const label o = own[facei];
            const label n = nei[facei];
            if (seti[o] > 0.5 && seti[n] < 0.5)
            {
                sum[n] += fi[o];
                ++count[n];
            }
            else if (seti[n] > 0.5 && seti[o] < 0.5)
            {
                sum[o] += fi[n];
                ++count[o];
            }
        }
        forAll(f.boundaryField(), patchi)
        {
            const fvPatchScalarField& fp = f.boundaryField()[patchi];
            if (!fp.coupled())
            {
                continue;
            }
            const scalarField sN
            (
                isSet.boundaryField()[patchi].patchNeighbourField()
            );
            const scalarField fN(fp.patchNeighbourField());
            const labelUList& fc = fp.patch().faceCells();
            forAll(fc, i)
            {
                if (seti[fc[i]] < 0.5 && sN[i] > 0.5)
                {
                    sum[fc[i]] += fN[i];
                    ++count[fc[i]];
                }
            }
        }

        forAll(fi, c)
        {
            if (count[c])
            {
                fi[c] = sum[c]/count[c];
                layer[c] = base + l;
            }
        }
    }
    f.correctBoundaryConditions();
}


// ************************************************************************* //
