// The DEM cloud is optional: a case without constant/kinematicCloudProperties
// runs as plain VoF and pays nothing for the lagrangian machinery.

// Persistent dynamic viscosity for the cloud (the mixture keeps none)
volScalarField mu
(
    IOobject
    (
        "mu",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mixture.mu()
);

const word cloudName
(
    runTime.controlDict().getOrDefault<word>("cloudName", "kinematicCloud")
);

autoPtr<sprayGranuleCloud> cloudPtr;

IOobject cloudPropertiesIO
(
    cloudName + "Properties",
    runTime.constant(),
    mesh,
    IOobject::MUST_READ,
    IOobject::NO_WRITE,
    false
);

if (cloudPropertiesIO.typeHeaderOk<IOdictionary>(true))
{
    const IOdictionary cloudProperties(cloudPropertiesIO);

    // Malformed positions files of manualInjection fail here, naming the
    // file: v1912's own error for a centre outside the mesh names neither
    // file nor particle, and an empty file would give a granule of nothing
    sprayGranule::checkInjectionPositions(cloudProperties, alpha1);

    // An inactive cloud is left out: v1912 would still build its injection
    // models, and manualInjection would demand its positions file
    if (sprayGranule::cloudActive(cloudProperties))
    {
        Info<< "Constructing DEM cloud " << cloudName << endl;
        cloudPtr.reset(new sprayGranuleCloud(cloudName, rho, U, mu, g));
    }
    else
    {
        Info<< "DEM cloud " << cloudName << " inactive (solution.active in "
            << cloudProperties.name() << "): running without it" << endl;
    }
}
else if (runTime.controlDict().found("cloudName"))
{
    // Asked for by name: a typo must not run the case without particles
    FatalIOErrorInFunction(runTime.controlDict())
        << "Entry 'cloudName' = " << cloudName << " in dictionary "
        << runTime.controlDict().name() << ": there is no "
        << cloudPropertiesIO.objectPath() << nl
        << "    Remove 'cloudName' to run without a DEM cloud."
        << exit(FatalIOError);
}
else
{
    Info<< "No constant/" << cloudName << "Properties: running without a"
        << " DEM cloud" << endl;
}

// The particles' reaction on the carrier (eq. 11): the momentum matrix
// source and the force density in the face fluxes (coupling/cloudCoupling.H)
cloudCoupling coupling(U, rho, cloudPtr.get());

// Print the momentum of carrier and particles every step (momentumReport.H)
const bool momentumReport
(
    sprayGranule::readBoolOrDefault
    (
        runTime.controlDict(), "momentumReport", false
    )
);

// Print the granule's drift, spin and particle speeds every step
// (granuleMotion.H)
const bool motionReport
(
    sprayGranule::readBoolOrDefault
    (
        runTime.controlDict(), "motionReport", false
    )
);

// Stop a run before it turns into garbage (stability/stabilityChecks.H)
const stabilityChecks stability(runTime, cloudPtr.get());
