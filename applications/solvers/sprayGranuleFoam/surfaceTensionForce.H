// CSF face force sigma*kappa_f*snGrad(alpha) for this PIMPLE iteration
// (options: createSurfaceTension.H), and its net force and torque on the
// fluid in the sense the face fluxes deliver it (rigidLiquidCorrection.H),
// removed if asked for
{
    const std::clock_t t0 = std::clock();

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

    sprayGranule::forceMoments netAfter;
    vector accA(Zero);
    vector accB(Zero);
    const sprayGranule::forceMoments net
    (
        removeNetSurfaceForce
      ? sprayGranule::removeNetForce
        (
            surfaceTensionForce, alpha1, rho1, netAfter, accA, accB
        )
      : sprayGranule::receivedMoments
        (
            surfaceTensionForce, sprayGranule::liquidCentroid(alpha1)
        )
    );

    const scalar cpu = scalar(std::clock() - t0)/CLOCKS_PER_SEC;
    surfaceTensionCpu += cpu;

    Info<< "Surface tension: net force " << net.force << " N, torque "
        << net.torque << " N m, scale " << net.scale << " N";
    if (removeNetSurfaceForce)
    {
        Info<< "; removed: A " << accA << " m/s^2, B " << accB
            << " 1/s^2, after " << mag(netAfter.force) << " N, "
            << mag(netAfter.torque) << " N m";
    }
    Info<< "; CPU time " << cpu << " s (total " << surfaceTensionCpu << " s)"
        << endl;
}
