// Capillary-wave time-step limit (Brackbill et al. 1992), fixed for the run:
//     dt < maxCapillaryCo*sqrt((rho1 + rho2) dx^3/(4 pi sigma))
scalar capillaryDeltaT = GREAT;
{
    const scalar maxCapillaryCo
    (
        runTime.controlDict().getOrDefault<scalar>("maxCapillaryCo", 1)
    );
    if (!mixture.isDict("sigma"))
    {
        const dimensionedScalar sigma
        (
            "sigma",
            dimensionSet(1, 0, -2, 0, 0),
            mixture
        );
        if (sigma.value() > 0)
        {
            const scalar dx = gMin(cbrt(mesh.V().field()));
            capillaryDeltaT = maxCapillaryCo*Foam::sqrt
            (
                (rho1 + rho2).value()*pow3(dx)
               /(4*constant::mathematical::pi*sigma.value())
            );
            Info<< "Capillary time-step limit = " << capillaryDeltaT
                << " s (maxCapillaryCo " << maxCapillaryCo << ")" << endl;
        }
    }
}
