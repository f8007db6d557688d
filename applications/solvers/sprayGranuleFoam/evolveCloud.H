// The cloud: DEM sub-cycles with the contact law and the coupling forces,
// then the cell-averaged reaction of the coupling forces (eq. 11)
if (cloudPtr.valid())
{
    sprayGranuleCloud& cloud = cloudPtr();

    // Wall-clock time of the cloud and its coupling since the start (with
    // the engine's own DEM time printed at the end, the run's split into
    // fluid, DEM and coupling)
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

    // The particles' impulse on the carrier, UTrans/(V dt), as the force
    // density cloudForce (it also enters the face fluxes of pEqn.H, like
    // gravity); the semi-implicit drag's two parts, -Sp(UCoeff/(V dt), U)
    // and UCoeff/(V dt) U^n, stay together in the momentum matrix cloudSU,
    // cell-centred like the ddt term they resemble: split between matrix
    // and face fluxes they do not cancel where UCoeff varies, and the
    // carrier lost ~18 % of the momentum the particles handed over
    // (validation/momentum)
    cloudSU = cloud.SU(U);
    const scalar dtCloud = runTime.deltaTValue();
    cloudForce.primitiveFieldRef() =
        cloud.UTrans().field()/(mesh.V().field()*dtCloud);
    cloudForce.correctBoundaryConditions();
    cloudSU.ref().source() += cloud.UTrans().field()/dtCloud;

    // The moment the reactions have about their cells' centres (the
    // engine's <cloud>:UTransMoment), which the cell average and the
    // spreading below would lose: a couple over each cell's neighbourhood
    // restores it (couplingTorque.H)
    tmp<volVectorField> tCouple;
    if (cloudCouplingTorque)
    {
        const auto* momentPtr =
            mesh.findObject<volVectorField::Internal>
            (
                cloud.name() + ":UTransMoment"
            );
        if (momentPtr)
        {
            tCouple = sprayGranule::couplingCouple
            (
                cloudForce, momentPtr->field()/dtCloud, rho,
                cloudCouplingSpread
            );
        }
        else if (cloud.solution().coupled())
        {
            // Only the engine records the moments
            FatalIOErrorInFunction(runTime.controlDict())
                << "Entry 'cloudCouplingTorque cells' in "
                << runTime.controlDict().name() << " needs the moments of the"
                << " coupled impulses, which only the collision model"
                << " granularCollision records: use it, or"
                << " 'cloudCouplingTorque none'" << exit(FatalIOError);
        }
    }

    // Eq. 11 puts the reaction in the particle's own cell; 'massWeighted'
    // spreads it by mass over the cell and its face neighbours (total kept),
    // so the reaction of a capillary force lands on the liquid, not on a
    // gas-filled cell (massWeightedSpread.H)
    if (cloudCouplingSpread)
    {
        cloudForce = sprayGranule::massWeightedSpread(cloudForce, rho);
    }
    if (tCouple.valid())
    {
        cloudForce += tCouple();
    }

    // 'cloudForceIn faces' (default): the reaction in the body-force flux
    // phig like gravity (pEqn.H, rAUf (F_f & S_f)), so that the pressure
    // can balance its irrotational part: the capillary reaction pushes the
    // liquid out where the surface pulls the particles in, and only the
    // unresolved menisci's pressure holds it in reality; as a matrix source
    // ('cells', exact momentum exchange at an interface) it drove currents
    // that loosened the granule (validation/momentum, README)
    if (!cloudForceInFaces)
    {
        cloudSU.ref().source() -= cloudForce.primitiveField()*mesh.V();
        cloudForce.primitiveFieldRef() = Zero;
        cloudForce.correctBoundaryConditions();
    }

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
