// Mark the time directory complete, after everything else is written:
// checkStartTime.H refuses to start from a directory without the mark
if (runTime.writeTime())
{
    mkDir(runTime.timePath()/"uniform");
    OFstream os(runTime.timePath()/"uniform"/"writeComplete");
    os  << "// " << runTime.timeName() << " written completely by "
        << runTime.caseName() << nl;
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot write " << os.name() << exit(FatalError);
    }
}
