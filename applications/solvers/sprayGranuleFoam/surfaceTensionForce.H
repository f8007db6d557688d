// CSF face force sigma*kappa*snGrad(alpha) for this PIMPLE iteration
if (curvatureSmoothing > 0)
{
    surfaceTensionForce =
        fvc::interpolate
        (
            sigmaConst*sprayGranule::smoothedCurvature(alpha1, curvatureSmoothing)
        )*fvc::snGrad(alpha1);
}
else
{
    surfaceTensionForce = mixture.surfaceTensionForce();
}
