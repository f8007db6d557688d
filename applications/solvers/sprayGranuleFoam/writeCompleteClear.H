// A time that is about to be written again (a restart from an earlier time)
// loses its old completeness mark first: the cloud writes into the
// directory already during this step (KinematicCloud::postEvolve)
if (runTime.writeTime())
{
    rm(runTime.timePath()/"uniform"/"writeComplete");
}
