/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "torqueCouple.H"
#include "massWeightedSpread.H"
#include "fvMesh.H"
#include "extrapolatedCalculatedFvPatchFields.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField> Foam::sprayGranule::torqueCouple
(
    const volVectorField& f,
    const vectorField& T,
    const volScalarField& rho,
    const bool spread
)
{
    const fvMesh& mesh = f.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& C = mesh.C().primitiveField();
    const scalarField& V = mesh.V().field();

    // visit(cell, neighbour's mass, centre-to-neighbour-centre vector) for
    // every face of a coupled patch
    const auto forCoupledFaces = []
    (
        const volScalarField& mf,
        const std::function<void(label, scalar, const vector&)>& visit
    )
    {
        forAll(mf.boundaryField(), patchi)
        {
            const fvPatchScalarField& mp = mf.boundaryField()[patchi];
            if (!mp.coupled())
            {
                continue;
            }
            const scalarField mN(mp.patchNeighbourField());
            const vectorField delta(mp.patch().delta());
            const labelUList& fc = mp.patch().faceCells();
            forAll(fc, i)
            {
                visit(fc[i], mN[i], delta[i]);
            }
        }
    };

    // Cell masses, with the neighbours' across coupled patches
    const tmp<volScalarField> tm(cellMass(rho, "coupleMass"));
    const volScalarField& m = tm();
    const scalarField& mi = m.primitiveField();

    // The neighbourhood's mass S_i and the offset of its mass centroid
    // from the cell centre, Rbar_i = Xbar_i - x_i (relative vectors, so
    // that translational cyclics need no transform)
    const scalarField S(neighbourhoodSum(m));
    vectorField mR(mesh.nCells(), Zero);
    forAll(own, facei)
    {
        const vector d(C[nei[facei]] - C[own[facei]]);
        mR[own[facei]] += mi[nei[facei]]*d;
        mR[nei[facei]] -= mi[own[facei]]*d;
    }
    forCoupledFaces
    (
        m,
        [&](const label c, const scalar mN, const vector& delta)
        {
            mR[c] += mN*delta;
        }
    );

    volVectorField Rbar
    (
        IOobject("coupleRbar", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimLength, Zero),
        extrapolatedCalculatedFvPatchVectorField::typeName
    );
    Rbar.primitiveFieldRef() = mR/max(S, VSMALL);
    Rbar.correctBoundaryConditions();
    const vectorField& Ri = Rbar.primitiveField();

    // The couple each cell needs
    vectorField Cc(T);
    if (spread)
    {
        Cc -= Ri ^ (f.primitiveField()*V);
    }

    // J_i = sum_j m_j (|d|^2 I - d d), d = (x_j - x_i) - Rbar_i; the cell
    // itself has x_j - x_i = 0
    symmTensorField J(mesh.nCells(), Zero);
    const auto inertia = [](const scalar mj, const vector& d)
    {
        return mj*(magSqr(d)*symmTensor::I - sqr(d));
    };
    forAll(J, i)
    {
        J[i] += inertia(mi[i], -Ri[i]);
    }
    forAll(own, facei)
    {
        const label o = own[facei];
        const label n = nei[facei];
        const vector d(C[n] - C[o]);
        J[o] += inertia(mi[n], d - Ri[o]);
        J[n] += inertia(mi[o], -d - Ri[n]);
    }
    forCoupledFaces
    (
        m,
        [&](const label c, const scalar mN, const vector& delta)
        {
            J[c] += inertia(mN, delta - Ri[c]);
        }
    );

    // The couple each cell needs, and lambda_i = J_i^-1 C_i. A
    // neighbourhood of gas only (or a lone cell) has a J of ~1e-3 of a
    // liquid one: still invertible, and its couple is as small as its
    // reactions are
    volVectorField lambda
    (
        IOobject("coupleLambda", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimless/dimTime/dimTime, Zero),
        extrapolatedCalculatedFvPatchVectorField::typeName
    );
    vectorField& lam = lambda.primitiveFieldRef();
    forAll(lam, i)
    {
        const vector& Ci = Cc[i];
        const scalar trJ = tr(J[i]);
        if (trJ <= VSMALL || magSqr(Ci) == 0)
        {
            lam[i] = Zero;
            continue;
        }
        // A tiny isotropic part keeps a flat (coplanar) stencil invertible
        lam[i] = inv(J[i] + (1e-9*trJ)*symmTensor::I) & Ci;
    }
    lambda.correctBoundaryConditions();

    // g_j = m_j lambda_i x d_j for every i with j in N(i)
    vectorField g(mesh.nCells(), Zero);
    forAll(g, i)
    {
        g[i] += mi[i]*(lam[i] ^ (-Ri[i]));
    }
    forAll(own, facei)
    {
        const label o = own[facei];
        const label n = nei[facei];
        const vector d(C[n] - C[o]);
        // n receives o's couple, o receives n's
        g[n] += mi[n]*(lam[o] ^ (d - Ri[o]));
        g[o] += mi[o]*(lam[n] ^ (-d - Ri[n]));
    }
    forAll(m.boundaryField(), patchi)
    {
        const fvPatchVectorField& lp = lambda.boundaryField()[patchi];
        if (!lp.coupled())
        {
            continue;
        }
        const vectorField lamN(lp.patchNeighbourField());
        const vectorField RN(Rbar.boundaryField()[patchi].patchNeighbourField());
        const vectorField delta(lp.patch().delta());
        const labelUList& fc = lp.patch().faceCells();
        forAll(fc, i)
        {
            // From the neighbour's centre to this one: -delta
            g[fc[i]] += mi[fc[i]]*(lamN[i] ^ (-delta[i] - RN[i]));
        }
    }

    tmp<volVectorField> tgf
    (
        new volVectorField
        (
            IOobject("cloudForceCouple", mesh.time().timeName(), mesh),
            mesh,
            dimensionedVector(f.dimensions(), Zero),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    tgf.ref().primitiveFieldRef() = g/V;
    tgf.ref().correctBoundaryConditions();
    return tgf;
}


// ************************************************************************* //
