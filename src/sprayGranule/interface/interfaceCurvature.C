/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)
\*---------------------------------------------------------------------------*/

#include "interfaceCurvature.H"
#include "fvc.H"
#include "surfaceInterpolate.H"

Foam::tmp<Foam::volScalarField> Foam::sprayGranule::smoothedCurvature
(
    const volScalarField& alpha,
    const label nSmooth
)
{
    const fvMesh& mesh = alpha.mesh();

    volScalarField alphaS("alphaSmoothed", alpha);
    for (label i = 0; i < nSmooth; ++i)
    {
        alphaS = fvc::average(fvc::interpolate(alphaS));
        alphaS.correctBoundaryConditions();
    }

    const surfaceVectorField gradAlphaf(fvc::interpolate(fvc::grad(alphaS)));

    // The stabilisation interfaceProperties uses
    const dimensionedScalar deltaN
    (
        "deltaN",
        dimless/dimLength,
        1e-8/cbrt(average(mesh.V()).value())
    );

    const surfaceScalarField nHatf
    (
        (gradAlphaf/(mag(gradAlphaf) + deltaN)) & mesh.Sf()
    );

    return tmp<volScalarField>::New("kappa", -fvc::div(nHatf));
}
