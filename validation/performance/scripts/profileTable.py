#!/usr/bin/env python3
"""The fluid step's profile from OpenFOAM's profiling file.

A case whose system/controlDict has
    profiling { active true; cpuInfo false; memInfo false; sysInfo false; }
writes <time>/uniform/profiling: for every scope (addProfiling in the solver and
the library, OpenFOAM's own around the linear solvers) its calls, total time and
time in nested scopes, summed since the start of the run. This script prints
the time per fluid step of each part of sprayGranuleFoam's step, and its share:

    profileTable.py CASE/0.001/uniform/profiling
    profileTable.py CASE/0.005/uniform/profiling --since CASE/0.004/uniform/profiling
    (--markdown for a README table, --csv for one row per part)

With --since the window between the two writes of one run (the sums are
cumulative). A step is one call of sprayGranuleFoam::write (once per step).
OpenFOAM's profiling clock is the wall clock (clockValue): on a shared
machine a part's time includes the time the process waited for a core, so
read the shares; the absolute figures scale with the load.
"""
import argparse
import re
import sys


def read(path):
    """{path of descriptions: (calls, totalTime, childTime)}, path joined by ' > '."""
    text = open(path).read()
    blocks = re.findall(r"trigger\d+\s*\{([^{}]*)\}", text)
    byId = {}
    for b in blocks:
        entry = {}
        for key in ("id", "parentId", "calls", "totalTime", "childTime"):
            m = re.search(r"\b" + key + r"\s+([-+0-9.eE]+);", b)
            if m:
                entry[key] = float(m.group(1))
        m = re.search(r'description\s+"([^"]*)";', b)
        entry["description"] = m.group(1) if m else "?"
        byId[int(entry["id"])] = entry
    if not byId:
        raise SystemExit("profileTable.py: no profiling triggers in " + path)

    def key(i, depth=0):
        e = byId[i]
        if "parentId" not in e or int(e["parentId"]) == i or depth > 50:
            return e["description"]
        return key(int(e["parentId"]), depth + 1) + " > " + e["description"]

    # the run's own name is in 'time.run() <case>': drop the case name
    out = {}
    for i, e in byId.items():
        k = re.sub(r"time\.run\(\) \S+", "time.run()", key(i))
        out[k] = (e.get("calls", 0), e.get("totalTime", 0), e.get("childTime", 0))
    return out


def find(prof, suffix):
    """Total time and calls of the scope whose path ends with suffix (0 if absent)."""
    hits = [(k, v) for k, v in prof.items() if k.endswith(suffix)]
    if not hits:
        return 0.0, 0.0
    return sum(v[1] for k, v in hits), sum(v[0] for k, v in hits)


def parts(prof):
    """[(name, seconds)] of the step's parts, and the number of steps."""
    t = lambda s: find(prof, s)[0]
    steps = find(prof, "sprayGranuleFoam::write")[1]
    run = t("time.run()")
    cloud = t("sprayGranuleFoam::cloud")
    dem = t("sprayGranule::granularCollision::collide")
    start = t("sprayGranule::granularCollision::startStates")
    capillary = t("sprayGranule::capillaryForce::cacheFields")
    coupling = t("sprayGranule::cloudCoupling::correct")
    uEqn = t("sprayGranuleFoam::UEqn")
    pEqn = t("sprayGranuleFoam::UEqn > sprayGranuleFoam::pEqn")
    uSolve = t("sprayGranuleFoam::UEqn > fvMatrix::solve.U")
    pSolve = t("sprayGranuleFoam::pEqn > fvMatrix::solve.p_rgh")
    rows = [
        ("alpha (MULES), mixture update", t("sprayGranuleFoam::alpha")),
        ("evaporation source (its smoothed curvature)", t("sprayGranuleFoam::evaporation")),
        ("curvature and surface tension (CSF)", t("sprayGranuleFoam::surfaceTension")),
        ("momentum: assembly", uEqn - pEqn - uSolve),
        ("momentum: U solve (predictor)", uSolve),
        ("pressure: assembly, fluxes, reconstruct", pEqn - pSolve),
        ("pressure: p_rgh solve", pSolve),
        ("cloud: capillary distance reconstruction", capillary),
        ("cloud: tracking, forces, injection", cloud - dem - start - capillary - coupling),
        ("cloud: DEM start states", start),
        ("cloud: DEM (granularCollision::collide)", dem),
        ("cloud: coupling (cloudCoupling::correct)", coupling),
        ("reports and checks", t("sprayGranuleFoam::reportsAndChecks")),
        ("I/O (write)", t("sprayGranuleFoam::write")),
    ]
    named = sum(v for _, v in rows)
    rows.append(("time-step control, rest", run - named))
    return rows, steps, run


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("profiling")
    ap.add_argument("--since", help="an earlier profiling file of the same run")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--csv", action="store_true")
    a = ap.parse_args()
    rows, steps, run = parts(read(a.profiling))
    if a.since:
        rows0, steps0, run0 = parts(read(a.since))
        rows = [(n, v - v0) for (n, v), (_, v0) in zip(rows, rows0)]
        steps, run = steps - steps0, run - run0
    if steps <= 0:
        raise SystemExit("profileTable.py: no fluid steps in the window")
    fluid = sum(v for n, v in rows if not n.startswith("cloud"))
    if a.csv:
        print("part,ms_per_step,percent")
        for n, v in rows:
            print('"%s",%.4g,%.3g' % (n, 1e3 * v / steps, 100 * v / run))
        return
    if a.markdown:
        print("| part | ms per fluid step | % |")
        print("|---|---|---|")
        for n, v in rows:
            print("| %s | %.1f | %.1f |" % (n, 1e3 * v / steps, 100 * v / run))
        print("| **step** (%d steps) | **%.1f** | 100 |" % (steps, 1e3 * run / steps))
        print("| of which the cloud / the rest | %.1f / %.1f | %.1f / %.1f |"
              % (1e3 * (run - fluid) / steps, 1e3 * fluid / steps,
                 100 * (run - fluid) / run, 100 * fluid / run))
        return
    w = max(len(n) for n, _ in rows)
    print("%-*s  %10s  %6s" % (w, "part", "ms/step", "%"))
    for n, v in rows:
        print("%-*s  %10.2f  %6.1f" % (w, n, 1e3 * v / steps, 100 * v / run))
    print("%-*s  %10.2f  %6.1f   (%d steps)" % (w, "step", 1e3 * run / steps, 100.0, steps))
    print("%-*s  %10.2f  %6.1f" % (w, "  the cloud", 1e3 * (run - fluid) / steps, 100 * (run - fluid) / run))
    print("%-*s  %10.2f  %6.1f" % (w, "  the rest (fluid, reports, I/O)", 1e3 * fluid / steps, 100 * fluid / run))


if __name__ == "__main__":
    sys.exit(main())
