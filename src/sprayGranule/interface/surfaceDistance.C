/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "surfaceDistance.H"
#include "fvc.H"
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
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& C = mesh.C();
    const volVectorField gradAlpha(fvc::grad(alpha));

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

    // The normal carried along with the distance: grad(alpha) vanishes a
    // few cells from a sharp surface, so the layers take their normal from
    // the layer they grow from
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
    vectorField& Ni = N.primitiveFieldRef();

    const auto unitNormal = [](const vector& g)
    {
        const scalar m = mag(g);
        return (m > VSMALL ? g/m : vector(Zero));
    };
    const auto isSet = [](const scalar d)
    {
        return mag(d) < 0.5*GREAT;
    };

    // 1. The cells on either side of a face that the 0.5 level crosses:
    //    alpha linear between the centres puts the surface at the fraction
    //    s of delta = x_N - x_C; the depth of C is (x_C - x_s).n
    const auto cross = [&]
    (
        const label c,
        const scalar aC,
        const scalar aN,
        const vector& delta,
        const vector& n
    )
    {
        const scalar dC = -(aC - alphaB)/(aC - aN)*(delta & n);
        if (mag(dC) < mag(Di[c]))
        {
            Di[c] = dC;
            Ni[c] = n;
        }
    };

    forAll(nei, facei)
    {
        const label o = own[facei];
        const label n = nei[facei];
        if ((alpha[o] >= alphaB) != (alpha[n] >= alphaB))
        {
            const vector nf(unitNormal(gradAlpha[o] + gradAlpha[n]));
            const vector delta(C[n] - C[o]);
            cross(o, alpha[o], alpha[n], delta, nf);
            cross(n, alpha[n], alpha[o], -delta, nf);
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
                cross
                (
                    c, alpha[c], aN[i], delta[i],
                    unitNormal(gradAlpha[c] + gN[i])
                );
            }
        }
    }

    // 2. Further layers by extrapolation along the neighbour's normal,
    //    D_C = D_N + (x_C - x_N).n_N, averaged over the set neighbours,
    //    with n_C the normalised sum of theirs.

    for (label layer = 0; layer < nLayers; ++layer)
    {
        D.correctBoundaryConditions();
        N.correctBoundaryConditions();
        const scalarField D0(Di);
        scalarField sum(D0.size(), Zero);
        vectorField nSum(D0.size(), Zero);
        labelField count(D0.size(), Zero);

        const auto extend = [&]
        (
            const label c,
            const scalar DN,
            const vector& deltaCN,
            const vector& nN
        )
        {
            sum[c] += DN - (deltaCN & nN);
            nSum[c] += nN;
            ++count[c];
        };

        forAll(nei, facei)
        {
            const label o = own[facei];
            const label n = nei[facei];
            if (isSet(D0[o]) && !isSet(D0[n]))
            {
                extend(n, D0[o], C[o] - C[n], Ni[o]);
            }
            else if (isSet(D0[n]) && !isSet(D0[o]))
            {
                extend(o, D0[n], C[n] - C[o], Ni[n]);
            }
        }
        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& fvp = mesh.boundary()[patchi];
            if (!fvp.coupled())
            {
                continue;
            }
            const scalarField DN(D.boundaryField()[patchi].patchNeighbourField());
            const vectorField NN(N.boundaryField()[patchi].patchNeighbourField());
            const vectorField delta(fvp.delta());
            const labelUList& fc = fvp.faceCells();
            forAll(fc, i)
            {
                if (!isSet(D0[fc[i]]) && isSet(DN[i]))
                {
                    extend(fc[i], DN[i], delta[i], NN[i]);
                }
            }
        }

        forAll(Di, c)
        {
            if (count[c])
            {
                Di[c] = sum[c]/count[c];
                Ni[c] = unitNormal(nSum[c]);
            }
        }
    }

    // Far from the surface: +-GREAT by phase, i.e. no contact
    forAll(Di, c)
    {
        if (!isSet(Di[c]))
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
