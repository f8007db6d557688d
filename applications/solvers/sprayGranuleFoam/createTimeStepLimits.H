// Constant surface tension of the mixture (zero if transportProperties
// gives a sigma model instead of a value): the capillary time-step limit
// and the smoothed-curvature CSF (createSurfaceTension.H) both use it
const dimensionedScalar sigmaConst
(
    mixture.isDict("sigma")
  ? dimensionedScalar("sigma", dimensionSet(1, 0, -2, 0, 0), Zero)
  : dimensionedScalar("sigma", dimensionSet(1, 0, -2, 0, 0), mixture)
);

// Capillary-wave time-step limit (Brackbill et al. 1992), fixed for the run:
//     dt < maxCapillaryCo*sqrt((rho1 + rho2) dx^3/(4 pi sigma))
scalar capillaryDeltaT = GREAT;
if (sigmaConst.value() > 0)
{
    const scalar maxCapillaryCo
    (
        runTime.controlDict().getOrDefault<scalar>("maxCapillaryCo", 1)
    );
    const scalar dx = gMin(cbrt(mesh.V().field()));
    capillaryDeltaT = maxCapillaryCo*Foam::sqrt
    (
        (rho1 + rho2).value()*pow3(dx)
       /(4*constant::mathematical::pi*sigmaConst.value())
    );
    Info<< "Capillary time-step limit = " << capillaryDeltaT
        << " s (maxCapillaryCo " << maxCapillaryCo << ")" << endl;
}
