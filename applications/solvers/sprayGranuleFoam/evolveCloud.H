// The cloud: DEM sub-cycles with the contact law and the coupling forces,
// then the cell-averaged reaction of the coupling forces (eq. 11)
if (cloudPtr.valid())
{
    sprayGranuleCloud& cloud = cloudPtr();

    #include "setParcelAlphaIfAvailable.H"

    cloud.evolve();

    Info<< "Cloud " << cloud.name() << ": " << returnReduce(cloud.size(), sumOp<label>())
        << " parcels" << endl;

    // Explicit reaction force density; the implicit part (drag) stays in
    // cloudSU and enters the momentum matrix
    cloudSU = cloud.SU(U);
    cloudForce.primitiveFieldRef() = -cloudSU().source()/mesh.V();
    cloudForce.correctBoundaryConditions();
    cloudSU.ref().source() = Zero;
}
