// Surface tension (CSF), transportProperties (all optional):
//  - curvatureSmoothing N: the curvature from alpha smoothed N times
//    (interfaceCurvature.H): interFoam's own curvature (N = 0) is ~20 % low
//    on a sharp interface at every resolution, and so is its Laplace jump;
//  - csfCurvature smoothed|weighted|extended|distance: how the curvature
//    reaches the faces (interfaceCurvature.H, validation/surfaceTension);
//  - csfSharpening c: the force acts on alpha sharpened to
//    (alpha - c/2)/(1 - c), 0 <= c < 1 (Raeini et al. 2012's SSF);
//  - surfaceTensionNetForce removed|kept: removed (the default) takes the
//    net force and torque the discrete CSF exerts on the fluid out as a
//    rigid acceleration of the liquid (rigidLiquidCorrection.H): on a
//    ragged surface they drifted the granules (validation/surfaceTension).
// All but interFoam's own need a constant sigma (sigmaConst,
// createTimeStepLimits.H).
const label curvatureSmoothing
(
    sprayGranule::readLabelInRangeOrDefault
    (
        mixture, "curvatureSmoothing", 0, 0, 20,
        "whole number 0 <= curvatureSmoothing <= 20"
    )
);
const sprayGranule::csfCurvature csfCurvature
(
    sprayGranule::readEnumOrDefault
    (
        sprayGranule::csfCurvatureNames, mixture, "csfCurvature",
        sprayGranule::csfCurvature::smoothed
    )
);
const scalar csfSharpening
(
    sprayGranule::readScalarInRangeOrDefault
    (
        mixture, "csfSharpening", 0, 0, true, 1, false,
        "0 <= csfSharpening < 1 (0: alpha itself)"
    )
);
const bool removeNetSurfaceForce
(
    sprayGranule::readChoiceOrDefault
    (
        mixture, "surfaceTensionNetForce", {"removed", "kept"}, "removed"
    ) == "removed"
);
// interFoam's own CSF unless one of ours is asked for
const bool ownCsf
(
    curvatureSmoothing > 0
 || csfCurvature != sprayGranule::csfCurvature::smoothed
 || csfSharpening > 0
);
if (ownCsf && mixture.isDict("sigma"))
{
    FatalIOErrorInFunction(mixture)
        << "Entries 'curvatureSmoothing', 'csfCurvature' and 'csfSharpening'"
        << " need a constant 'sigma' in " << mixture.name()
        << exit(FatalIOError);
}
Info<< "Surface tension curvature: ";
if (ownCsf)
{
    Info<< "alpha smoothed " << curvatureSmoothing << " times, "
        << sprayGranule::csfCurvatureNames[csfCurvature] << " on the faces";
    if (csfSharpening > 0)
    {
        Info<< ", force on alpha sharpened by " << csfSharpening;
    }
}
else
{
    Info<< "interfaceProperties (interFoam's)";
}
Info<< "; net force and torque "
    << (removeNetSurfaceForce ? "removed (rigid liquid)" : "kept") << endl;

surfaceScalarField surfaceTensionForce
(
    IOobject("surfaceTensionForce", runTime.timeName(), mesh),
    mixture.surfaceTensionForce()
);

// CPU time [s] of the surface-tension force over the run (its cost)
scalar surfaceTensionCpu = 0;
