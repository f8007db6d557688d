// Liquid volume, evaporated volume this step and in total, balance error
evaporation->report();
