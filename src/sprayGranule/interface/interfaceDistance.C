/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "interfaceDistance.H"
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
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& C = mesh.C().primitiveField();
    const scalar alphaB = 0.5;

    tmp<volScalarField> tD
    (
        workField<scalar>(mesh, "interfaceDistance", dimLength)
    );
    volScalarField& D = tD.ref();
    scalarField& Di = D.primitiveFieldRef();

    tmp<volVectorField> tN(workField<vector>(mesh, "interfaceNormal", dimless));
    volVectorField& N = tN.ref();
    vectorField& Ni = N.primitiveFieldRef();

    // 1 where set, for the exchange across coupled patches
    tmp<volScalarField> tSet(workField<scalar>(mesh, "interfaceSet", dimless));
    volScalarField& isSet = tSet.ref();
    scalarField& seti = isSet.primitiveFieldRef();

    layer.setSize(mesh.nCells());
    layer = -1;

    // Layer 0: the crossings of the 0.5 level, the mean over a cell's
    // crossings (the nearest one would depend on the face order where two
    // are equally near, and break a symmetric drop's symmetry)
    {
        const volVectorField gradAlpha(fvc::grad(alpha));
        const vectorField& gA = gradAlpha.primitiveField();
        labelField count(mesh.nCells(), Zero);

        const auto cross = [&]
        (
            const label c,
            const scalar aC,
            const scalar aN,
            const vector& delta,
            const vector& gSum
        )
        {
            const scalar mg = mag(gSum);
            // n points into the liquid; along delta if gradients cancel
            const vector nf
            (
                mg > VSMALL
              ? gSum/mg
              : (aN > aC ? delta/mag(delta) : -delta/mag(delta))
            );
            Di[c] -= (alphaB - aC)/(aN - aC)*(delta & nf);
            Ni[c] += nf;
            ++count[c];
        };

        forAll(nei, facei)
        {
            const label o = own[facei];
            const label n = nei[facei];
            if ((alpha[o] >= alphaB) != (alpha[n] >= alphaB))
            {
                const vector delta(C[n] - C[o]);
                const vector gSum(gA[o] + gA[n]);
                cross(o, alpha[o], alpha[n], delta, gSum);
                cross(n, alpha[n], alpha[o], -delta, gSum);
            }
        }

        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& fvp = mesh.boundary()[patchi];
            if (!fvp.coupled())
            {
                continue;
            }
            const scalarField aN
            (
                alpha.boundaryField()[patchi].patchNeighbourField()
            );
            const vectorField gN
            (
                gradAlpha.boundaryField()[patchi].patchNeighbourField()
            );
            const vectorField delta(fvp.delta());
            const labelUList& fc = fvp.faceCells();
            forAll(fc, i)
            {
                const label c = fc[i];
                if ((alpha[c] >= alphaB) != (aN[i] >= alphaB))
                {
                    cross(c, alpha[c], aN[i], delta[i], gA[c] + gN[i]);
                }
            }
        }

        forAll(count, c)
        {
            if (count[c])
            {
                Di[c] /= count[c];
                const scalar m = mag(Ni[c]);
                Ni[c] = (m > VSMALL ? Ni[c]/m : vector(Zero));
                layer[c] = 0;
            }
        }
    }

    // Layers 1..nLayers: extrapolation along the neighbours' normals
    for (label l = 1; l <= nLayers; ++l)
    {
        forAll(seti, c)
        {
            seti[c] = (layer[c] >= 0);
        }
        isSet.correctBoundaryConditions();
        D.correctBoundaryConditions();
        N.correctBoundaryConditions();

        scalarField sum(mesh.nCells(), Zero);
        vectorField nSum(mesh.nCells(), Zero);
        labelField count(mesh.nCells(), Zero);

        // From a set neighbour at x_C - delta to the unset cell C
        const auto extend = [&]
        (
            const label c,
            const scalar DN,
            const vector& delta,
            const vector& nN
        )
        {
            sum[c] += DN + (delta & nN);
            nSum[c] += nN;
            ++count[c];
        };

        forAll(nei, facei)
        {
            const label o = own[facei];
            const label n = nei[facei];
            if (seti[o] > 0.5 && seti[n] < 0.5)
            {
                extend(n, Di[o], C[n] - C[o], Ni[o]);
            }
            else if (seti[n] > 0.5 && seti[o] < 0.5)
            {
                extend(o, Di[n], C[o] - C[n], Ni[n]);
            }
        }
        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& fvp = mesh.boundary()[patchi];
            if (!fvp.coupled())
            {
                continue;
            }
            const scalarField sN
            (
                isSet.boundaryField()[patchi].patchNeighbourField()
            );
            const scalarField DN
            (
                D.boundaryField()[patchi].patchNeighbourField()
            );
            const vectorField NN
            (
                N.boundaryField()[patchi].patchNeighbourField()
            );
            const vectorField delta(fvp.delta());
            const labelUList& fc = fvp.faceCells();
            forAll(fc, i)
            {
                if (seti[fc[i]] < 0.5 && sN[i] > 0.5)
                {
                    extend(fc[i], DN[i], -delta[i], NN[i]);
                }
            }
        }

        forAll(Di, c)
        {
            if (count[c])
            {
                Di[c] = sum[c]/count[c];
                const scalar m = mag(nSum[c]);
                Ni[c] = (m > VSMALL ? nSum[c]/m : vector(Zero));
                layer[c] = l;
            }
        }
    }

    // Beyond the band: a bounded value by phase
    forAll(Di, c)
    {
        if (layer[c] < 0)
        {
            const scalar h = Foam::cbrt(mesh.V()[c]);
            Di[c] = (alpha[c] >= alphaB ? 1 : -1)*(nLayers + 1)*h;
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
