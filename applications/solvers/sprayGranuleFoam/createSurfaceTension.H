// Surface tension (CSF). transportProperties' optional 'curvatureSmoothing N'
// takes the curvature from alpha smoothed N times (interfaceCurvature.H):
// interFoam's own curvature (N = 0) is ~20 % low on a sharp interface at
// every resolution, and so is its Laplace jump. Needs a constant sigma
// (sigmaConst, createTimeStepLimits.H).
const label curvatureSmoothing
(
    sprayGranule::readLabelInRangeOrDefault
    (
        mixture, "curvatureSmoothing", 0, 0, 20,
        "whole number 0 <= curvatureSmoothing <= 20"
    )
);
if (curvatureSmoothing > 0 && mixture.isDict("sigma"))
{
    FatalIOErrorInFunction(mixture)
        << "Entry 'curvatureSmoothing' needs a constant 'sigma' in "
        << mixture.name() << exit(FatalIOError);
}
Info<< "Surface tension curvature: "
    << (curvatureSmoothing > 0 ? "alpha smoothed " : "interfaceProperties (")
    << (curvatureSmoothing > 0 ? Foam::name(curvatureSmoothing) + " times" : "interFoam's)")
    << endl;

surfaceScalarField surfaceTensionForce
(
    IOobject("surfaceTensionForce", runTime.timeName(), mesh),
    mixture.surfaceTensionForce()
);
