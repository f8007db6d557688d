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

// Explicit part of the cloud's momentum source, a force density [N/m^3]:
// eq. 11, the sum of the coupling forces' reactions in a cell over its volume
volVectorField cloudForce
(
    IOobject
    (
        "cloudForce",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        cloudPtr.valid() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedVector(dimForce/dimVolume, Zero),
    extrapolatedCalculatedFvPatchVectorField::typeName
);

// How the explicit reaction enters: 'cell' (eq. 11 as printed) or
// 'massWeighted' (spread by mass over the cell and its face neighbours)
const word cloudCoupling
(
    sprayGranule::readChoiceOrDefault
    (
        runTime.controlDict(), "cloudCoupling", {"cell", "massWeighted"},
        "massWeighted"
    )
);
const bool cloudCouplingSpread(cloudCoupling == "massWeighted");

// Where the particles' reaction enters the momentum balance (evolveCloud.H)
const word cloudForceIn
(
    sprayGranule::readChoiceOrDefault
    (
        runTime.controlDict(), "cloudForceIn", {"cells", "faces"}, "faces"
    )
);
const bool cloudForceInFaces(cloudForceIn == "faces");

// The torque the reactions have about their cells' centres, which the cell
// average loses (engine only: couplingTorque.H): 'cells' puts it back as a
// couple on each cell's neighbourhood (angular momentum kept: validation/
// momentum); 'none' (default) loses it, and the drying granule with its drop
// spins at 140-1000 rad/s, rigidly. Not the default because its cell-scale
// couples, 3x stronger at 3 sigma0, pushed every 3 and 10 sigma0 granule of
// validation/paperStudies past the overlap limit (none: all 3 sigma0 finish)
const bool cloudCouplingTorque
(
    sprayGranule::readChoiceOrDefault
    (
        runTime.controlDict(), "cloudCouplingTorque", {"none", "cells"},
        "none"
    ) == "cells"
);

// Print the momentum of carrier and particles every step (momentumReport.H)
const bool momentumReport
(
    sprayGranule::readBoolOrDefault
    (
        runTime.controlDict(), "momentumReport", false
    )
);

// Implicit part of the cloud's momentum source (zero without a cloud)
tmp<fvVectorMatrix> cloudSU(new fvVectorMatrix(U, dimForce));
