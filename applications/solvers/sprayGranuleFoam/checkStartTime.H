// Refuse to start from a time directory whose write was interrupted.
// OpenFOAM writes a time directory file by file (the cloud's
// uniform/lagrangian/.../OutputProperties already at the start of the write
// step, uniform/time first in runTime.write()), so a run killed while it
// writes leaves a directory that startFrom latestTime picks but that lacks
// fields or holds truncated ones. The solver marks a directory complete with
// uniform/writeComplete once everything is written (writeCompleteMark.H);
// a directory with uniform/ but without that file is an interrupted write.
// Directories made by hand or by setFields (no uniform/) are not checked.
{
    const fileName uniformDir(runTime.timePath()/"uniform");
    const bool incomplete =
        isDir(uniformDir) && !isFile(uniformDir/"writeComplete");

    if (returnReduce(incomplete, orOp<bool>()))
    {
        FatalErrorInFunction
            << "Time directory " << runTime.timeName() << " of case "
            << runTime.path() << " is incomplete: it has a uniform/ folder"
            << " but no uniform/writeComplete (on at least one processor),"
            << " so the run that wrote it was stopped while writing." << nl
            << "    Restart from the latest complete time: move the"
            << " incomplete directories aside with" << nl
            << "        $SPRAYGRANULE_DIR/bin/sgCleanIncompleteTimes "
            << runTime.globalPath() << nl
            << "    (it lists the times with foamListTimes), or set"
            << " startFrom startTime with an earlier startTime." << nl
            << "    If you know the directory is complete (written before"
            << " this check existed), create uniform/writeComplete in it."
            << exit(FatalError);
    }
}

// Continue with the exact time value of the run that wrote the start time:
// OpenFOAM takes the start time from the directory's name (timePrecision
// digits, e.g. 0.00030493056) and only checks uniform/time's 'value' (18
// digits) against it, so a restart at a time that is not a round number
// would shift the whole continuation by up to 5e-12 relative in time (and
// with it the age of the parcels, the sub-cycle memory, ...)
{
    IOobject timeIO
    (
        "time",
        runTime.timeName(),
        "uniform",
        runTime,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );

    if (timeIO.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary timeDict(timeIO);
        scalar value = 0;
        if
        (
            timeDict.readIfPresent("value", value)
         && runTime.timeName(runTime.userTimeToTime(value))
         == runTime.timeName()
         && runTime.userTimeToTime(value) != runTime.value()
        )
        {
            Info<< "Restart: time " << runTime.timeName() << " continued at"
                << " its written value "
                << setprecision(18) << value
                << setprecision(IOstream::defaultPrecision()) << nl << endl;
            runTime.setTime(runTime.userTimeToTime(value), runTime.timeIndex());
        }
    }
}
