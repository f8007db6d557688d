/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "distanceBand.H"
#include "workField.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::sprayGranule::distanceBand
(
    const volScalarField& alpha,
    const label nLayers,
    const crossingRule rule,
    volScalarField& D,
    volVectorField& N,
    labelField& layer
)
{
    const fvMesh& mesh = alpha.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& C = mesh.C().primitiveField();
    const scalar alphaB = 0.5;
    const bool nearest = (rule == crossingRule::nearest);

    scalarField& Di = D.primitiveFieldRef();
    vectorField& Ni = N.primitiveFieldRef();
    Di = (nearest ? GREAT : 0);
    Ni = Zero;
    layer.setSize(mesh.nCells());
    layer = -1;

    const auto unitNormal = [](const vector& g)
    {
        const scalar m = mag(g);
        return (m > VSMALL ? g/m : vector(Zero));
    };

    // Layer 0: the crossings of the 0.5 level
    {
        const volVectorField gradAlpha(fvc::grad(alpha));
        const vectorField& gA = gradAlpha.primitiveField();
        labelField count(mesh.nCells(), Zero);

        // Crossing of C (alpha aC) towards its neighbour at x_C + delta
        const auto cross = [&]
        (
            const label c,
            const scalar aC,
            const scalar aN,
            const vector& delta,
            const vector& gSum
        )
        {
            if (nearest)
            {
                const vector n(unitNormal(gSum));
                const scalar dC = -(aC - alphaB)/(aC - aN)*(delta & n);
                if (mag(dC) < mag(Di[c]))
                {
                    Di[c] = dC;
                    Ni[c] = n;
                }
            }
            else
            {
                // n points into the liquid; along delta if gradients cancel
                const scalar mg = mag(gSum);
                const vector nf
                (
                    mg > VSMALL
                  ? gSum/mg
                  : (aN > aC ? delta/mag(delta) : -delta/mag(delta))
                );
                Di[c] -= (alphaB - aC)/(aN - aC)*(delta & nf);
                Ni[c] += nf;
            }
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
            // Cell centre to neighbour cell centre across the coupled patch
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
                if (!nearest)
                {
                    Di[c] /= count[c];
                    Ni[c] = unitNormal(Ni[c]);
                }
                layer[c] = 0;
            }
        }
    }

    // Layers 1..nLayers: extrapolation along the neighbours' normals
    tmp<volScalarField> tSet(workField<scalar>(mesh, "distanceBandSet", dimless));
    volScalarField& isSet = tSet.ref();
    scalarField& seti = isSet.primitiveFieldRef();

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
            const scalarField DN(D.boundaryField()[patchi].patchNeighbourField());
            const vectorField NN(N.boundaryField()[patchi].patchNeighbourField());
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
                Ni[c] = unitNormal(nSum[c]);
                layer[c] = l;
            }
        }
    }
}


// ************************************************************************* //
