// Constant surface tension of the mixture (zero if transportProperties
// gives a sigma model instead of a value): the capillary time-step limit
// and the smoothed-curvature CSF (createSurfaceTension.H) both use it
const dimensionedScalar sigmaConst
(
    mixture.isDict("sigma")
  ? dimensionedScalar("sigma", dimensionSet(1, 0, -2, 0, 0), Zero)
  : dimensionedScalar("sigma", dimensionSet(1, 0, -2, 0, 0), mixture)
);
// interfaceProperties takes any number; a negative sigma would silently
// drop the capillary limit, and one in mN/m (70.7 for water) would make
// the step absurdly small. Zero is valid: no surface tension.
if (!(sigmaConst.value() >= 0 && sigmaConst.value() <= 10))
{
    FatalIOErrorInFunction(mixture)
        << "Entry 'sigma' = " << sigmaConst.value() << " in dictionary "
        << mixture.name() << " is out of range." << nl
        << "    Required: 0 <= sigma <= 10 [N/m] (water: 0.0707)"
        << exit(FatalIOError);
}

// controlDict's stop and time-step keys. Read through these at every use
// (controlDict is runTimeModifiable), checked: a zero maxEvaporationCo
// would stall the run, a negative stopAtLiquidFraction would silently
// never stop. Called once here to fail before the first step.
const auto readMaxEvaporationCo = [&runTime]()
{
    return sprayGranule::readScalarInRangeOrDefault
    (
        runTime.controlDict(), "maxEvaporationCo", 0.1, 0, false, 1, true,
        "0 < maxEvaporationCo <= 1 (cells the interface moves in a step)"
    );
};
const auto readStopAtLiquidFraction = [&runTime]()
{
    return sprayGranule::readScalarInRangeOrDefault
    (
        runTime.controlDict(), "stopAtLiquidFraction", 0, 0, true, 1, false,
        "0 <= stopAtLiquidFraction < 1 (0: run to endTime)"
    );
};
readMaxEvaporationCo();
readStopAtLiquidFraction();
// maxCapillaryCo scales Brackbill's capillary-wave limit (below). 1 is
// Brackbill's bound for an inviscid interface; a viscous one is stable at
// larger steps (Galusinski & Vigneaux, J. Comput. Phys. 227 (2008) 6140:
// dt < max(C2 mu dx/sigma, ...), C2 ~ 10, i.e. ~100x Brackbill's for
// Table 1's liquid). Measured stable and as accurate as at 1 up to 8 (the
// static and the evaporating drop at 20 and 30 cells/mm, the granule:
// validation/performance/README.md); above 8 it is not measured, refused.
const scalar maxCapillaryCo
(
    sprayGranule::readScalarInRangeOrDefault
    (
        runTime.controlDict(), "maxCapillaryCo", 1, 0, false, 8, true,
        "0 < maxCapillaryCo <= 8 (1: Brackbill's capillary-wave limit; a"
        " viscous liquid is stable at larger steps, measured up to 8:"
        " validation/performance/README.md)"
    )
);

// Capillary-wave time-step limit (Brackbill et al. 1992), fixed for the run:
//     dt < maxCapillaryCo*sqrt((rho1 + rho2) dx^3/(4 pi sigma))
scalar capillaryDeltaT = GREAT;
if (sigmaConst.value() > 0)
{
    const scalar dx = gMin(cbrt(mesh.V().field()));
    capillaryDeltaT = maxCapillaryCo*Foam::sqrt
    (
        (rho1 + rho2).value()*pow3(dx)
       /(4*constant::mathematical::pi*sigmaConst.value())
    );
    Info<< "Capillary time-step limit = " << capillaryDeltaT
        << " s (maxCapillaryCo " << maxCapillaryCo << ")" << endl;
}
