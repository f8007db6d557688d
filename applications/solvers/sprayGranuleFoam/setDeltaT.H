// Time-step control: interFoam's Courant and interface-Courant limits, plus
//  - capillary waves (Brackbill et al. 1992):
//      dt < maxCapillaryCo*sqrt((rho1 + rho2) dx^3/(4 pi sigma))
//  - the evaporating interface moves at most maxEvaporationCo cells a step.
// Reduction is immediate; growth is damped (at most x1.2 per step).
if (adjustTimeStep)
{
    scalar maxDeltaTFact =
        min(maxCo/(CoNum + SMALL), maxAlphaCo/(alphaCoNum + SMALL));

    scalar deltaTFact = min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    scalar deltaTNew = min(deltaTFact*runTime.deltaTValue(), maxDeltaT);

    if (capillaryDeltaT < deltaTNew)
    {
        deltaTNew = capillaryDeltaT;
    }

    if (evaporation->active())
    {
        deltaTNew = min
        (
            deltaTNew,
            evaporation->maxDeltaT(readMaxEvaporationCo())
        );
    }

    runTime.setDeltaT(deltaTNew);

    Info<< "deltaT = " <<  runTime.deltaTValue() << endl;
}
