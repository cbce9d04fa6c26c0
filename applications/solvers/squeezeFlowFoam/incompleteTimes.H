// A run restarted from latestTime must not start from a time directory a
// killed run left half written.  squeezeFlowFoam writes
// uniform/squeezeFlowState (with writeComplete) after every other object of
// a write time (writeSolverState.H), the functionObjects their state
// (uniform/functionObjects/functionObjectProperties, the monitor sums) at
// the start of the next step; with startFrom latestTime, a latest time
// directory other than the oldest (the initial conditions) that lacks p,
// or the monitors' state while another time holds one, or lacks
// squeezeFlowState while an earlier time holds one (a case written without
// it, by an older squeezeFlowFoam, is not judged by it), is moved aside to
// <time>.incomplete (not deleted; a second one of the same time to
// <time>.incomplete.1 and so on), with a warning, until a complete one is
// the latest.  Serial runs only: the processor directories of a
// decomposed case are left alone.
if (!Pstream::parRun())
{
    const fileName casePath(args.path());
    const fileName controlDictPath(casePath/"system"/"controlDict");

    word startFrom("startTime");
    if (isFile(controlDictPath))
    {
        IFstream is(controlDictPath);
        const dictionary controlDict(is);
        controlDict.readIfPresent("startFrom", startFrom);
    }

    if (startFrom == "latestTime")
    {
        instantList times(TimePaths::findTimes(casePath));

        // Does the case hold the solver state, the monitors' state at all?
        const fileName foState
        (
            fileName("uniform")/"functionObjects"/"functionObjectProperties"
        );
        bool stateWritten = false;
        bool foStateWritten = false;
        for (const instant& t : times)
        {
            stateWritten = stateWritten
             || isFile(casePath/t.name()/"uniform"/"squeezeFlowState");
            foStateWritten =
                foStateWritten || isFile(casePath/t.name()/foState);
        }

        const auto complete = [&](const fileName& dir)
        {
            const fileName stateFile(dir/"uniform"/"squeezeFlowState");
            // The monitors' sums are written when the functionObjects
            // execute, at the start of the step after the write
            if (!isFile(dir/"p") || (foStateWritten && !isFile(dir/foState)))
            {
                return false;
            }
            if (!stateWritten)
            {
                return true;
            }
            if (!isFile(stateFile))
            {
                return false;
            }
            IFstream is(stateFile);
            string line;
            while (is.good() && is.getLine(line))
            {
                if (line.find("writeComplete") != string::npos)
                {
                    return true;
                }
            }
            return false;
        };

        for (label i = times.size() - 1; i >= 1; --i)
        {
            const fileName dir(casePath/times[i].name());
            if (complete(dir))
            {
                break;
            }

            // An earlier <time>.incomplete is kept: .incomplete.1, ...
            const fileName aside
            (
                formFlow::keptNames::moveAside(dir, ".incomplete")
            );

            WarningInFunction
                << "Time directory " << times[i].name() << " is incomplete"
                << " (no uniform/squeezeFlowState with writeComplete, no"
                << " monitor state or no p: the run stopped while writing"
                << " it); moved to "
                << aside.name() << ", restarting from an earlier time"
                << endl;
        }
    }
}
