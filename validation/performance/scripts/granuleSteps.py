#!/usr/bin/env python3
"""How many fluid steps the granule takes under each capillary time-step
bound, and what binds then: tutorials/singleGranule (its files as they are,
with the particles) from the start to --end, for each maxCapillaryCo (maxDeltaT
= 2e-5 s x maxCapillaryCo, so the capillary limit is not hidden behind it).

Per run: fluid steps, the CPU time (ExecutionTime) and the cloud's part of it,
the packing density and the largest cluster's at each write (the
packingDensity cloud function, written every --write s), the particles' largest
kinetic energy, and which limit set the time step (dropStudy.limits: capillary,
maxDeltaT, Courant, interface Courant, evaporation, the x1.2 growth), counted
over the steps.

    granuleSteps.py --out DIR --capCo 1,2,4,8 [--end 0.002] [--write 0.001]
                    [--set KEY=VALUE ...]   (more controlDict entries)
"""
import argparse
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import dropStudy  # noqa: E402
import fluidStep  # noqa: E402

CD = fluidStep.CD


def setUp(case, co, end, write, sets):
    shutil.rmtree(case, ignore_errors=True)
    ignore = shutil.ignore_patterns("processor*", "log.*", "[1-9]*", "0.[0-9]*", "postProcessing",
                                    "*.png", "polyMesh", "0")
    shutil.copytree(fluidStep.TUTORIAL, case, ignore=ignore)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    fs = fluidStep.foamSet
    fs(case, CD, "maxCapillaryCo", co)
    fs(case, CD, "maxDeltaT", "%g" % (2e-5 * float(co)))
    fs(case, CD, "endTime", "%g" % end)
    fs(case, CD, "writeInterval", "%g" % write)
    for kv in sets:
        k, v = kv.split("=", 1)
        fs(case, CD, k, v)
    for cmd in (["blockMesh"], ["setAlphaField"],
                ["granulePack", "-radius", "250e-6", "-centre", "(5e-4 5e-4 5e-4)",
                 "-diameter", "20e-6", "-fraction", "0.3", "-seed", "1"]):
        if fluidStep.run(cmd, case, "log." + cmd[0]):
            raise SystemExit("granuleSteps.py: %s failed in %s" % (cmd[0], case))


def analyse(case):
    log = os.path.join(case, "log.sprayGranuleFoam")
    exe, cloud, ke, dens = None, None, 0.0, []
    t = None
    for line in open(log):
        if line.startswith("Time = "):
            t = float(line.split()[2])
        m = re.match(r"^ExecutionTime = (\S+) s", line)
        if m:
            exe = float(m.group(1))
        m = re.match(r"^Cloud wall time \S+ s, CPU time (\S+) s", line)
        if m:
            cloud = float(m.group(1))
        m = re.match(r"^\s+Linear kinetic energy\s+= (\S+)", line)
        if m:
            ke = max(ke, float(m.group(1)))
        m = re.search(r"packing density (\S+), largest cluster (\d+) packing density (\S+)", line)
        if m:
            dens.append((t, float(m.group(1)), int(m.group(2)), float(m.group(3))))
    controls = {k: float(fluidStep.foamGet(case, CD, k)) for k in ("maxDeltaT", "maxCo", "maxAlphaCo")}
    counts, cap, dt = dropStudy.limits(log, controls)
    return {"cpu": exe, "cloud": cloud, "ke": ke, "dens": dens, "counts": counts, "cap": cap, "dt": dt,
            "steps": sum(counts.values()) + 1, "end": t, "fatal": "FOAM FATAL" in open(log).read()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(fluidStep.ROOT, "validation", "performance", "run",
                                                  "granuleSteps"))
    ap.add_argument("--capCo", default="1,2,4,8")
    ap.add_argument("--end", type=float, default=0.002)
    ap.add_argument("--write", type=float, default=0.001)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--tag", default="")
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    for co in a.capCo.split(","):
        c = os.path.join(out, "co%s%s" % (co, a.tag))
        if not os.path.isfile(os.path.join(c, "done")):
            setUp(c, co, a.end, a.write, a.set)
            rc = fluidStep.run(["nice", "-n", "5", "sprayGranuleFoam"], c, "log.sprayGranuleFoam")
            open(os.path.join(c, "done"), "w").write("%d\n" % rc)
        r = analyse(c)
        rc = int(open(os.path.join(c, "done")).read())
        dens = "; ".join("%.4g ms: %.4f (cluster %d, %.4f)" % (1e3 * t, d, n, dc) for t, d, n, dc in r["dens"])
        binds = ", ".join("%s %d" % kv for kv in sorted(r["counts"].items(), key=lambda x: -x[1]))
        print("maxCapillaryCo %-3s%s rc %d to %.4g ms: %d steps, median dt %.3g s (capillary limit %.3g), "
              "CPU %.1f s (cloud %.1f, rest %.1f), max particle KE %.3g J; packing %s [%s]%s"
              % (co, a.tag, rc, 1e3 * (r["end"] or 0), r["steps"], r["dt"], r["cap"] or 0, r["cpu"] or 0,
                 r["cloud"] or 0, (r["cpu"] or 0) - (r["cloud"] or 0), r["ke"], dens, binds,
                 " FATAL" if r["fatal"] else ""), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
