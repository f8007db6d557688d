// Liquid volume, evaporated volume this step and in total, balance error;
// stop (and write) once the drop is dry: controlDict 'stopAtLiquidFraction',
// or no cell left in which eq. 5 removes liquid (a haze below the band)
evaporation->report();
{
    const scalar stopFraction(readStopAtLiquidFraction());
    const scalar liquidFraction =
        evaporation->liquidVolume()
       /max(evaporation->initialLiquidVolume(), VSMALL);

    if (stopFraction > 0 && liquidFraction < stopFraction)
    {
        Info<< "Liquid volume below " << stopFraction << " of the initial"
            << " volume: the granule is dry, writing and stopping" << endl;
        runTime.writeAndEnd();
    }
    else if (stopFraction > 0 && evaporation->active() && !evaporation->interfaceLeft())
    {
        Info<< "No cell left where eq. 5 removes liquid (" << liquidFraction
            << " of the liquid remains, below the interface band or without"
            << " an interface): the granule is dry, writing and stopping"
            << endl;
        runTime.writeAndEnd();
    }
}
