/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "rigidLiquidCorrection.H"
#include "workField.H"
#include "faceReconstruction.H"
#include "fvc.H"
#include "surfaceInterpolate.H"
#include "processorCyclicFvPatch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// The face force density rho_l alpha_f (a + b ^ (x_f - X)) . S^_f on the
// internal and coupled faces; zero on walls, where the pressure takes any
// normal force anyway
tmp<surfaceScalarField> rigidForce
(
    const surfaceScalarField& rhoAlphaf,
    const dimensionSet& dims,
    const vector& a,
    const vector& b,
    const point& X
)
{
    const fvMesh& mesh = rhoAlphaf.mesh();

    tmp<surfaceScalarField> tF
    (
        new surfaceScalarField
        (
            sprayGranule::workObject(mesh, "rigidLiquidForce"),
            mesh,
            dimensionedScalar(dims, Zero)
        )
    );
    surfaceScalarField& F = tF.ref();

    const auto value = [&]
    (
        const scalarField& w,
        const vectorField& Cf,
        const vectorField& Sf,
        const scalarField& magSf
    )
    {
        return scalarField(w*((a + (b ^ (Cf - X))) & Sf)/magSf);
    };

    F.primitiveFieldRef() = value
    (
        rhoAlphaf.primitiveField(),
        mesh.Cf().primitiveField(),
        mesh.Sf().primitiveField(),
        mesh.magSf().primitiveField()
    );

    surfaceScalarField::Boundary& Fb = F.boundaryFieldRef();
    forAll(Fb, patchi)
    {
        if (Fb[patchi].coupled())
        {
            Fb[patchi] = value
            (
                rhoAlphaf.boundaryField()[patchi],
                mesh.Cf().boundaryField()[patchi],
                mesh.Sf().boundaryField()[patchi],
                mesh.magSf().boundaryField()[patchi]
            );
        }
        else
        {
            Fb[patchi] = Zero;
        }
    }

    return tF;
}


// The received force and torque (about X) of rigidForce as a linear map of
// (a, b), the 6x6 matrix of columns a_0..a_2, b_0..b_2. reconstruct is
// linear: cell c receives V_c T_c^-1 . sum_f S_f F_f, T_c = sum_f S^_f S_f
// over all its faces, and F_f = w_f (S^_f . a + (r_f ^ S^_f) . b), r_f =
// x_f - X, so sum_f S_f F_f = P_c . a + Q_c . b with
// P_c = sum_f w_f S_f S^_f, Q_c = sum_f w_f S_f (r_f ^ S^_f). One pass
// instead of six reconstructs; T_c^-1 is faceReconstruction's.
scalarSquareMatrix rigidMoments
(
    const surfaceScalarField& rhoAlphaf,
    const point& X
)
{
    const fvMesh& mesh = rhoAlphaf.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& Sf = mesh.Sf().primitiveField();
    const scalarField& magSf = mesh.magSf().primitiveField();
    const vectorField& Cf = mesh.Cf().primitiveField();
    const scalarField& w = rhoAlphaf.primitiveField();

    tensorField P(mesh.nCells(), Zero);
    tensorField Q(mesh.nCells(), Zero);

    forAll(own, facei)
    {
        const vector Sh(Sf[facei]/magSf[facei]);
        const tensor p(w[facei]*(Sf[facei]*Sh));
        const tensor q(w[facei]*(Sf[facei]*((Cf[facei] - X) ^ Sh)));
        for (const label c : {own[facei], nei[facei]})
        {
            P[c] += p;
            Q[c] += q;
        }
    }
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& fvp = mesh.boundary()[patchi];
        if (!fvp.coupled())
        {
            // rigidForce is zero on the walls
            continue;
        }
        const vectorField& pSf = mesh.Sf().boundaryField()[patchi];
        const scalarField& pMagSf = mesh.magSf().boundaryField()[patchi];
        const vectorField& pCf = mesh.Cf().boundaryField()[patchi];
        const scalarField& pw = rhoAlphaf.boundaryField()[patchi];
        const labelUList& fc = fvp.faceCells();
        forAll(fc, i)
        {
            const vector Sh(pSf[i]/pMagSf[i]);
            P[fc[i]] += pw[i]*(pSf[i]*Sh);
            Q[fc[i]] += pw[i]*(pSf[i]*((pCf[i] - X) ^ Sh));
        }
    }

    tensor FA(Zero);
    tensor FB(Zero);
    tensor TA(Zero);
    tensor TB(Zero);
    const vectorField& C = mesh.C().primitiveField();
    // T_c^-1: geometry, kept on the mesh
    const scalarField& V = mesh.V().field();
    const tensorField& invT =
        sprayGranule::faceReconstruction::New(mesh).invT();
    forAll(invT, c)
    {
        const tensor VTinv(V[c]*invT[c]);
        const tensor fa(VTinv & P[c]);
        const tensor fb(VTinv & Q[c]);
        // (*r) & v = r ^ v
        const tensor R(*(C[c] - X));
        FA += fa;
        FB += fb;
        TA += R & fa;
        TB += R & fb;
    }
    reduce(FA, sumOp<tensor>());
    reduce(FB, sumOp<tensor>());
    reduce(TA, sumOp<tensor>());
    reduce(TB, sumOp<tensor>());

    scalarSquareMatrix M(6, Zero);
    for (direction i = 0; i < 3; ++i)
    {
        for (direction j = 0; j < 3; ++j)
        {
            M(i, j) = FA(i, j);
            M(i, j + 3) = FB(i, j);
            M(i + 3, j) = TA(i, j);
            M(i + 3, j + 3) = TB(i, j);
        }
    }
    return M;
}


// Gaussian elimination with partial pivoting of the n x n system M x = b
// (b becomes x); false, and b unchanged, if a pivot is below tol*max|M|
bool solveSmall(scalarSquareMatrix M, List<scalar>& b, const scalar tol)
{
    const label n = b.size();
    scalar Mmax = 0;
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            Mmax = max(Mmax, mag(M(i, j)));
        }
    }
    if (!(Mmax > 0))
    {
        return false;
    }
    List<scalar> x(b);
    for (label i = 0; i < n; ++i)
    {
        label p = i;
        for (label j = i + 1; j < n; ++j)
        {
            if (mag(M(j, i)) > mag(M(p, i)))
            {
                p = j;
            }
        }
        if (!(mag(M(p, i)) > tol*Mmax))
        {
            return false;
        }
        if (p != i)
        {
            for (label k = 0; k < n; ++k)
            {
                Swap(M(i, k), M(p, k));
            }
            Swap(x[i], x[p]);
        }
        for (label j = i + 1; j < n; ++j)
        {
            const scalar f = M(j, i)/M(i, i);
            for (label k = i; k < n; ++k)
            {
                M(j, k) -= f*M(i, k);
            }
            x[j] -= f*x[i];
        }
    }
    for (label i = n - 1; i >= 0; --i)
    {
        for (label k = i + 1; k < n; ++k)
        {
            x[i] -= M(i, k)*x[k];
        }
        x[i] /= M(i, i);
    }
    b = x;
    return true;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::sprayGranule::forceMoments Foam::sprayGranule::receivedMoments
(
    const surfaceScalarField& F,
    const point& about
)
{
    const fvMesh& mesh = F.mesh();

    // The solver's own operator (UEqn.H, pEqn.H)
    const vectorField r
    (
        faceReconstruction::New(mesh).reconstruct(F*mesh.magSf())
    );
    const vectorField f(r*mesh.V().field());

    forceMoments m;
    m.force = gSum(f);
    m.torque = gSum((mesh.C().primitiveField() - about) ^ f);
    m.scale = gSum(mag(f));
    return m;
}


Foam::point Foam::sprayGranule::liquidCentroid(const volScalarField& alpha)
{
    const fvMesh& mesh = alpha.mesh();
    const scalarField m(alpha.primitiveField()*mesh.V());
    const scalar mSum = gSum(m);
    if (!(mSum > 0))
    {
        return mesh.bounds().centre();
    }
    return gSum(m*mesh.C().primitiveField())/mSum;
}


Foam::sprayGranule::forceMoments Foam::sprayGranule::removeNetForce
(
    surfaceScalarField& F,
    const volScalarField& alpha,
    const dimensionedScalar& rhoLiquid,
    forceMoments& after,
    vector& A,
    vector& B
)
{
    const fvMesh& mesh = F.mesh();
    const point X(liquidCentroid(alpha));
    const forceMoments before(receivedMoments(F, X));
    A = Zero;
    B = Zero;
    after = before;

    // Less liquid than a thousandth of a cell: nothing to accelerate
    const scalar Vl = gSum(max(alpha.primitiveField(), scalar(0))*mesh.V());
    if (!(Vl > 1e-3*gMin(mesh.V())))
    {
        return before;
    }

    const surfaceScalarField rhoAlphaf
    (
        "rhoAlphaf",
        rhoLiquid.value()*fvc::interpolate(alpha)
    );

    // The torque rows divided by L and the unknown L*B make every entry
    // O(liquid mass): pivoting then compares like with like
    const scalar L = Foam::cbrt(Vl);
    scalarSquareMatrix M(rigidMoments(rhoAlphaf, X));
    for (label k = 0; k < 6; ++k)
    {
        for (label i = 0; i < 3; ++i)
        {
            M(i + 3, k) /= L;
            M(k, i + 3) /= L;
        }
    }
    List<scalar> x(6);
    for (direction i = 0; i < 3; ++i)
    {
        x[i] = -before.force[i];
        x[i + 3] = -before.torque[i]/L;
    }

    // A rotation about X is not periodic: with cyclic patches only the
    // uniform part A (the net force) is removed
    bool periodic = false;
    for (const fvPatch& fvp : mesh.boundary())
    {
        const bool processor =
            isA<processorFvPatch>(fvp) && !isA<processorCyclicFvPatch>(fvp);
        periodic = periodic || (fvp.coupled() && !processor);
    }
    reduce(periodic, orOp<bool>());

    const label n = (periodic ? 3 : 6);
    scalarSquareMatrix Mn(n);
    List<scalar> xn(n);
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            Mn(i, j) = M(i, j);
        }
        xn[i] = x[i];
    }

    if (!solveSmall(Mn, xn, 1e-12))
    {
        // A liquid of a few aligned cells has no moment of inertia about
        // its axis; leave F as it is (the report shows 'after' = 'before')
        return before;
    }

    A = vector(xn[0], xn[1], xn[2]);
    if (!periodic)
    {
        B = vector(xn[3], xn[4], xn[5])/L;
    }
    F += rigidForce(rhoAlphaf, F.dimensions(), A, B, X);
    after = receivedMoments(F, X);

    return before;
}


// ************************************************************************* //
