// The cloud: DEM sub-cycles with the contact law and the coupling forces,
// then their reaction on the carrier (eq. 11: coupling/cloudCoupling.H)
if (cloudPtr.valid())
{
    sprayGranuleCloud& cloud = cloudPtr();

    // Wall-clock and CPU time of the cloud and its coupling since the start
    // (with the engine's own DEM time, the run's split into fluid, DEM and
    // coupling)
    static scalar cloudWallTime = 0;
    static scalar cloudCpuTime = 0;
    const auto cloudStart = std::chrono::steady_clock::now();
    const std::clock_t cloudCpuStart = std::clock();

    // Parcels carry the liquid fraction at their position: every contact
    // (effective cohesion, eqs. 15-16), also across processors, reads it
    setParcelAlpha(cloud, alpha1);

    cloud.evolve();

    // Count and mass over all processors: none may be lost or duplicated
    scalar cloudMass = 0;
    for (const sprayGranuleCloud::parcelType& p : cloud)
    {
        cloudMass += p.nParticle()*p.mass();
    }
    Info<< "Cloud " << cloud.name() << ": " << returnReduce(cloud.size(), sumOp<label>())
        << " parcels, mass " << setprecision(15)
        << returnReduce(cloudMass, sumOp<scalar>())
        << setprecision(IOstream::defaultPrecision()) << " kg" << endl;

    coupling.correct(cloud, U);

    cloudWallTime +=
        std::chrono::duration<scalar>
        (
            std::chrono::steady_clock::now() - cloudStart
        ).count();
    cloudCpuTime += scalar(std::clock() - cloudCpuStart)/CLOCKS_PER_SEC;
    Info<< "Cloud wall time " << cloudWallTime << " s, CPU time "
        << cloudCpuTime << " s (evolve and coupling, since the start)"
        << endl;
}
