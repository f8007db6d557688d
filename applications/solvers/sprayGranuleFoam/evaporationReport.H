// Liquid volume, evaporated volume this step and in total, balance error;
// stop (and write) once the drop is dry: controlDict 'stopAtLiquidFraction'
evaporation->report();
{
    const scalar stopFraction
    (
        runTime.controlDict().getOrDefault<scalar>("stopAtLiquidFraction", 0)
    );
    if
    (
        stopFraction > 0
     && evaporation->liquidVolume()
      < stopFraction*evaporation->initialLiquidVolume()
    )
    {
        Info<< "Liquid volume below " << stopFraction << " of the initial"
            << " volume: the granule is dry, writing and stopping" << endl;
        runTime.writeAndEnd();
    }
}
