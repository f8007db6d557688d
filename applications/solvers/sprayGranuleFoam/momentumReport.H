// Total momentum of the carrier (sum of rho U V) and of the particles, so that
// the exchange of eq. 11 can be checked in any run: with no walls touched, no
// gravity and no evaporation (validation/momentum) the sum stays constant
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
}
