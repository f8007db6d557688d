// Evaporation rate from the current interface, once per time step
if (evaporation->active())
{
    evaporation->correct();
}
