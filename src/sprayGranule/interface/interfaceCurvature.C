/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

\*---------------------------------------------------------------------------*/

#include "interfaceCurvature.H"
#include "interfaceDistance.H"
#include "workField.H"
#include "fvc.H"
#include "surfaceInterpolate.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::sprayGranule::csfCurvature>
Foam::sprayGranule::csfCurvatureNames
({
    { csfCurvature::smoothed, "smoothed" },
    { csfCurvature::weighted, "weighted" },
    { csfCurvature::extended, "extended" },
    { csfCurvature::distance, "distance" },
});


namespace
{

using namespace Foam;

// Layers the extended curvature reaches on either side of the cells next
// to the 0.5 crossing: alpha's tails on interFoam's sharp interface end
// within two cells (1e-2 one cell out, 1e-20 two cells out)
const label nExtend = 3;

// Passes of the mean over the surface cells (extendedFaceCurvature): the
// static drop's peak spurious speed at 70.7 mN/m falls from 3.2 mm/s
// (none) to 1.9 (1) and 1.1 (3), Laplace jump unchanged; each pass widens
// the filter by about a cell along the surface (validation/surfaceTension)
const label nAverage = 3;

// -div(n) of the level sets of f, n = grad(f)/|grad(f)| on the faces, with
// interfaceProperties' stabilisation of |grad(f)|
tmp<volScalarField> levelSetCurvature(const volScalarField& f)
{
    const fvMesh& mesh = f.mesh();
    const surfaceVectorField gradFf(fvc::interpolate(fvc::grad(f)));

    const dimensionedScalar deltaN
    (
        "deltaN",
        f.dimensions()/dimLength,
        1e-8/Foam::cbrt(average(mesh.V()).value())
    );

    const surfaceScalarField nHatf
    (
        (gradFf/(mag(gradFf) + deltaN)) & mesh.Sf()
    );

    return tmp<volScalarField>::New("kappa", -fvc::div(nHatf));
}


// alpha after nSmooth passes of the cell -> face -> cell filter
tmp<volScalarField> smoothedAlpha(const volScalarField& alpha, const label n)
{
    tmp<volScalarField> tS(new volScalarField("alphaSmoothed", alpha));
    for (label i = 0; i < n; ++i)
    {
        tS.ref() = fvc::average(fvc::interpolate(tS()));
        tS.ref().correctBoundaryConditions();
    }
    return tS;
}


// The interface's curvature from kappa (the curvature of nested level
// sets through the cell centres) constant along the normal: brought to
// the surface in the layer-0 cells (D the distance to it, tauPerH2 the
// filter's shift of that surface, below), averaged there, extended
// nExtend layers each way
tmp<surfaceScalarField> extendedFaceCurvature
(
    const volScalarField& kappa,
    const volScalarField& D,
    const labelField& layer,
    const scalar tauPerH2
)
{
    const fvMesh& mesh = kappa.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    tmp<volScalarField> tk0
    (
        sprayGranule::workField<scalar>
        (
            mesh, "kappaInterface", kappa.dimensions()
        )
    );
    volScalarField& k0 = tk0.ref();
    scalarField& k0i = k0.primitiveFieldRef();
    tmp<volScalarField> tShell
    (
        sprayGranule::workField<scalar>(mesh, "kappaShell", dimless)
    );
    volScalarField& shell = tShell.ref();
    scalarField& shelli = shell.primitiveFieldRef();

    forAll(k0i, c)
    {
        if (layer[c] == 0)
        {
            // A sphere's parallel surfaces: 1/kappa_0 = 1/kappa + D/2; the
            // factor is bounded for folded, ragged surfaces
            const scalar f = min(max(1 + 0.5*kappa[c]*D[c], 0.5), 2.0);
            k0i[c] = kappa[c]/f;
            // kappa's surface is the 0.5 level of the filtered alpha, and
            // the filter moved it by mean-curvature flow: each pass
            // a + (1/12) sum_nb (a_nb - a) is a heat-equation step of
            // h^2/12 on a uniform mesh, which moves a level set inwards by
            // tau kappa (tau = nSmooth h^2/12). Back to alpha's surface:
            // 1/kappa_0 = 1/kappa_s + tau kappa_s/2 (the Laplace jump of
            // the static drop goes from +0.8 % to -1.6 % at 30 cells/mm,
            // +4.4 % to -1.5 % at 20)
            if (tauPerH2 > 0)
            {
                const scalar tau = tauPerH2*sqr(Foam::cbrt(mesh.V()[c]));
                k0i[c] /= 1 + 0.5*tau*sqr(k0i[c]);
            }
            shelli[c] = 1;
        }
    }
    k0.correctBoundaryConditions();
    shell.correctBoundaryConditions();

    // The mean over the cell and its layer-0 face neighbours, nAverage
    // times: a filter along the surface of the curvature's cell-to-cell
    // noise, which would drive currents along it
    for (label pass = 0; pass < nAverage; ++pass)
    {
        k0.correctBoundaryConditions();
        scalarField sum(k0i);
        scalarField count(shelli);
        forAll(nei, facei)
        {
            const label o = own[facei];
            const label n = nei[facei];
            if (shelli[o] > 0.5 && shelli[n] > 0.5)
            {
                sum[o] += k0i[n];
                sum[n] += k0i[o];
                count[o] += 1;
                count[n] += 1;
            }
        }
        forAll(k0.boundaryField(), patchi)
        {
            const fvPatchScalarField& kp = k0.boundaryField()[patchi];
            if (!kp.coupled())
            {
                continue;
            }
            const scalarField kN(kp.patchNeighbourField());
            const scalarField sN
            (
                shell.boundaryField()[patchi].patchNeighbourField()
            );
            const labelUList& fc = kp.patch().faceCells();
            forAll(fc, i)
            {
                if (shelli[fc[i]] > 0.5 && sN[i] > 0.5)
                {
                    sum[fc[i]] += kN[i];
                    count[fc[i]] += 1;
                }
            }
        }
        forAll(k0i, c)
        {
            if (shelli[c] > 0.5)
            {
                k0i[c] = sum[c]/count[c];
            }
        }
    }

    labelField set(mesh.nCells(), -1);
    forAll(k0i, c)
    {
        if (shelli[c] > 0.5)
        {
            set[c] = 0;
        }
    }

    sprayGranule::extendField(k0, set, nExtend);

    return fvc::interpolate(k0);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::sprayGranule::smoothedCurvature
(
    const volScalarField& alpha,
    const label nSmooth
)
{
    return levelSetCurvature(smoothedAlpha(alpha, nSmooth)());
}


Foam::tmp<Foam::surfaceScalarField> Foam::sprayGranule::faceCurvature
(
    const volScalarField& alpha,
    const label nSmooth,
    const csfCurvature method
)
{
    switch (method)
    {
        case csfCurvature::smoothed:
        {
            return fvc::interpolate(smoothedCurvature(alpha, nSmooth));
        }
        case csfCurvature::weighted:
        {
            const fvMesh& mesh = alpha.mesh();
            const volScalarField kappa(smoothedCurvature(alpha, nSmooth));
            const volScalarField w(mag(fvc::grad(alpha)));
            // Faces between two cells without a gradient take the mean
            const dimensionedScalar wSmall
            (
                "wSmall",
                w.dimensions(),
                1e-8/cbrt(average(mesh.V()).value())
            );
            return
                fvc::interpolate((w + wSmall)*kappa)
               /fvc::interpolate(w + wSmall);
        }
        case csfCurvature::extended:
        {
            labelField layer;
            const volScalarField D(interfaceDistance(alpha, 0, layer));
            return extendedFaceCurvature
            (
                smoothedCurvature(alpha, nSmooth)(), D, layer, 0
            );
        }
        case csfCurvature::distance:
        {
            // The level sets of the smoothed alpha through its distance
            // field (a near-linear field, whose Gauss gradients and
            // normals are accurate), two layers beyond the crossing cells:
            // their gradients enter the normals of the layer-0 cells
            labelField layer;
            const volScalarField D
            (
                interfaceDistance(smoothedAlpha(alpha, nSmooth)(), 2, layer)
            );
            return extendedFaceCurvature
            (
                levelSetCurvature(D)(), D, layer, nSmooth/12.0
            );
        }
    }
    return fvc::interpolate(smoothedCurvature(alpha, nSmooth));
}


Foam::tmp<Foam::volScalarField> Foam::sprayGranule::sharpenedAlpha
(
    const volScalarField& alpha,
    const scalar c
)
{
    return tmp<volScalarField>::New
    (
        "alphaSharpened",
        min(max((alpha - 0.5*c)/(1 - c), scalar(0)), scalar(1))
    );
}


// ************************************************************************* //
