// CSF face force sigma*kappa_f*snGrad(alpha) for this PIMPLE iteration
// (options: createSurfaceTension.H)
{
    if (ownCsf)
    {
        const tmp<volScalarField> tAlphaF
        (
            csfSharpening > 0
          ? sprayGranule::sharpenedAlpha(alpha1, csfSharpening)
          : tmp<volScalarField>(alpha1)
        );
        surfaceTensionForce =
            sigmaConst
           *sprayGranule::faceCurvature
            (
                alpha1, curvatureSmoothing, csfCurvature
            )
           *fvc::snGrad(tAlphaF());
    }
    else
    {
        surfaceTensionForce = mixture.surfaceTensionForce();
    }
}
