// The cloud: DEM sub-cycles with the contact law and the coupling forces,
// then the cell-averaged reaction of the coupling forces (eq. 11)
if (cloudPtr.valid())
{
    sprayGranuleCloud& cloud = cloudPtr();

    // Parcels carry the liquid fraction at their position: every contact
    // (effective cohesion, eqs. 15-16), also across processors, reads it
    setParcelAlpha(cloud, alpha1);

    cloud.evolve();

    Info<< "Cloud " << cloud.name() << ": " << returnReduce(cloud.size(), sumOp<label>())
        << " parcels" << endl;

    // Explicit reaction force density; the implicit part (drag) stays in
    // cloudSU and enters the momentum matrix
    cloudSU = cloud.SU(U);
    cloudForce.primitiveFieldRef() = -cloudSU().source()/mesh.V();
    cloudForce.correctBoundaryConditions();
    cloudSU.ref().source() = Zero;

    // Eq. 11 puts the reaction in the particle's own cell; 'massWeighted'
    // spreads it by mass over the cell and its face neighbours (total kept),
    // so the reaction of a capillary force lands on the liquid, not on a
    // gas-filled cell (massWeightedSpread.H)
    if (cloudCouplingSpread)
    {
        cloudForce = sprayGranule::massWeightedSpread(cloudForce, rho);
    }
}
