// Total momentum of the carrier (sum of rho U V) and of the particles, so that
// the exchange of eq. 11 can be checked in any run: with no walls touched, no
// gravity and no evaporation (validation/momentum) the sum stays constant.
// The angular momentum about the centre of the mesh's bounding box too
// (particles: orbital and spin): coupling forces that are not deposited
// where they act exert a spurious torque on the whole drop (README, Status)
if (cloudPtr.valid() && momentumReport)
{
    const vector Pfluid(gSum((rho*U)().primitiveField()*mesh.V()));
    vector Pcloud(Zero);
    for (const auto& p : cloudPtr())
    {
        Pcloud += p.nParticle()*p.mass()*p.U();
    }
    reduce(Pcloud, sumOp<vector>());

    Info<< "Momentum: fluid " << Pfluid << " particles " << Pcloud
        << " total " << Pfluid + Pcloud << endl;

    // 'scale': the sum of the magnitudes of every cell's and particle's
    // angular momentum, what the total would be if none cancelled
    const point c0(mesh.bounds().centre());
    const vectorField lCells
    (
        (rho.primitiveField()*mesh.V())
       *((mesh.C().primitiveField() - c0) ^ U.primitiveField())
    );
    const vector Lfluid(gSum(lCells));
    scalar Lscale = gSum(mag(lCells));
    vector Lcloud(Zero);
    scalar LscaleCloud = 0;
    for (const auto& p : cloudPtr())
    {
        const vector orbital
        (
            p.nParticle()*p.mass()*((p.position() - c0) ^ p.U())
        );
        const vector spin(p.nParticle()*p.angularMomentum());
        Lcloud += orbital + spin;
        LscaleCloud += mag(orbital) + mag(spin);
    }
    reduce(Lcloud, sumOp<vector>());
    Lscale += returnReduce(LscaleCloud, sumOp<scalar>());

    Info<< "Angular momentum: fluid " << Lfluid << " particles " << Lcloud
        << " total " << Lfluid + Lcloud << " scale " << Lscale << endl;
}

// The granule's drift, spin and particle speeds (validation/couplingArtefacts)
if (cloudPtr.valid() && motionReport)
{
    granuleMotion(cloudPtr()).write(Info);
}
