#!/usr/bin/env python3
"""Accuracy and stability of the drop (tutorials/evaporatingDrop) under solver
settings and time-step limits: the figures of validation/d2Law for each.

For each settings variant (fluidStep.py's VARIANTS; 'oldDrop' is the
evaporatingDrop tutorial before issue 16, 'drop' its files as they are) and
each maxCapillaryCo (maxDeltaT raised out of the way, 1e-3 s):
  evaporating drop at --cells cells per mm to 11.5 ms: relative error in
    (R/R0)^2 at half volume (bin/d2law.py), liquid bookkeeping, alpha bounds;
  static drop (no evaporation) at --static cells per mm to 4 ms, written every
    0.2 ms: Laplace jump against 2 sigma/R (mean over 1-4 ms, laplace.py of
    validation/d2Law), peak spurious velocity over the written times;
and for each run its fluid steps, CPU time (ExecutionTime) and which limit
set the time step (capillary, maxDeltaT, Courant, interface Courant, or the
evaporation limit maxEvaporationCo or a write time, growth at most x1.2 a step),
counted over the steps.

    dropStudy.py --out DIR --settings oldDrop,drop --capCo 1,2,4,8 --cells 20,30 --static 30
    (--csv FILE for the table; a finished run is not run again)
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fluidStep  # noqa: E402

ROOT = fluidStep.ROOT
sys.path.insert(0, os.path.join(ROOT, "bin"))
import d2law  # noqa: E402
import foamField  # noqa: E402

TUTORIAL = os.path.join(ROOT, "tutorials", "evaporatingDrop")
LAPLACE = os.path.join(ROOT, "validation", "d2Law", "laplace.py")
CD = fluidStep.CD
D, DC, SIGMA = 2.07e-5, 50.0, 0.0707

# the evaporatingDrop tutorial's settings before issue 16: singleGranule's,
# without the momentum predictor
fluidStep.VARIANTS["oldDrop"] = ("sprayGranuleFoam", fluidStep.with_({"momentumPredictor": "no"}),
                                 "evaporatingDrop before issue 16 (no momentum predictor)")
fluidStep.VARIANTS["drop"] = ("sprayGranuleFoam", None, "the evaporatingDrop tutorial's files as they are")


def setUp(case, settings, co, cells, static):
    fs = fluidStep
    shutil.rmtree(case, ignore_errors=True)
    ignore = shutil.ignore_patterns("processor*", "log.*", "[1-9]*", "0.[0-9]*", "postProcessing",
                                    "*.png", "polyMesh", "0")
    shutil.copytree(TUTORIAL, case, ignore=ignore)
    s = fs.VARIANTS[settings][1]
    if s is not None:
        open(os.path.join(case, fs.FVS), "w").write(fs.fvSolution(s))
        for e, v in s[CD].items():
            if e not in ("maxCapillaryCo", "maxDeltaT"):
                fs.foamSet(case, CD, e, v)
    fs.foamSet(case, CD, "maxCapillaryCo", co)
    fs.foamSet(case, CD, "maxDeltaT", "1e-3")
    bm = os.path.join(case, "system/blockMeshDict")
    text = re.sub(r"^N .*", "N       %d;" % cells, open(bm).read(), flags=re.M)
    open(bm, "w").write(text)
    if static:
        fs.foamSet(case, "constant/evaporationProperties", "evaporationModel", "none")
        fs.foamSet(case, CD, "endTime", "0.004")
        fs.foamSet(case, CD, "writeInterval", "0.0002")
    else:
        fs.foamSet(case, CD, "endTime", "0.0115")
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    for cmd in ("blockMesh", "setAlphaField"):
        if fs.run([cmd], case, "log." + cmd):
            raise SystemExit("dropStudy.py: %s failed in %s" % (cmd, case))


def limits(log, controls):
    """Which limit set each step: counts by name, the capillary limit, median dt."""
    cap, rows, cur = None, [], {}
    for line in open(log):
        m = re.match(r"^Capillary time-step limit = (\S+) s", line)
        if m:
            cap = float(m.group(1))
        m = re.match(r"^Courant Number mean: \S+ max: (\S+)", line)
        if m:
            cur["Co"] = float(m.group(1))
        m = re.match(r"^Interface Courant Number mean: \S+ max: (\S+)", line)
        if m:
            cur["aCo"] = float(m.group(1))
        m = re.match(r"^deltaT = (\S+)", line)
        if m:
            cur["dt"] = float(m.group(1))
            rows.append(cur)
            cur = {}
    counts = {}
    prev = None
    for r in rows:
        if prev is None or "Co" not in r:
            prev = r
            continue
        dt0 = prev["dt"]
        # setDeltaT.H: f from the Courant numbers, growth min(f, 1 + 0.1 f, 1.2)
        fCo = controls["maxCo"] / (r["Co"] + 1e-300)
        fAlpha = controls["maxAlphaCo"] / (r.get("aCo", 0) + 1e-300)
        f = min(fCo, fAlpha)
        grow = min(f, 1 + 0.1 * f, 1.2)
        if grow == 1.2:
            label = "growth x1.2"
        else:
            label = "Courant" if fCo <= fAlpha else "interface Courant"
            if f >= 1:
                label += " (its damped growth)"
        cand = {"capillary": cap or 1e300, "maxDeltaT": controls["maxDeltaT"], label: grow * dt0}
        name = min(cand, key=cand.get)
        if r["dt"] < 0.99 * cand[name]:
            name = "evaporation or a write time"
        counts[name] = counts.get(name, 0) + 1
        prev = r
    dts = sorted(r["dt"] for r in rows)
    return counts, cap, dts[len(dts) // 2] if dts else float("nan")


def cpu(log):
    t = None
    for line in open(log):
        m = re.match(r"^ExecutionTime = (\S+) s", line)
        if m:
            t = float(m.group(1))
    return t


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "validation", "performance", "run", "dropStudy"))
    ap.add_argument("--settings", default="oldDrop,drop")
    ap.add_argument("--capCo", default="1,2,4,8")
    ap.add_argument("--cells", default="20,30")
    ap.add_argument("--static", default="30")
    ap.add_argument("--csv")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)
    os.makedirs(a.out, exist_ok=True)
    table = []
    for settings in a.settings.split(","):
        if settings not in fluidStep.VARIANTS:
            raise SystemExit("dropStudy.py: unknown settings %s (fluidStep.py --list)" % settings)
        for co in a.capCo.split(","):
            runs = [(int(n), False) for n in a.cells.split(",") if n] + \
                   [(int(n), True) for n in a.static.split(",") if n]
            for cells, static in runs:
                name = "%s_co%s_%s%d" % (settings, co, "static" if static else "evap", cells)
                c = os.path.join(a.out, name)
                log = os.path.join(c, "log.sprayGranuleFoam")
                if not os.path.isfile(os.path.join(c, "done")):
                    setUp(c, settings, co, cells, static)
                    rc = fluidStep.run(["nice", "-n", "5", "sprayGranuleFoam"], c, "log.sprayGranuleFoam")
                    open(os.path.join(c, "done"), "w").write("%d\n" % rc)
                rc = int(open(os.path.join(c, "done")).read())
                controls = {k: float(fluidStep.foamGet(c, CD, k)) for k in ("maxDeltaT", "maxCo", "maxAlphaCo")}
                counts, cap, dt = limits(log, controls)
                row = {"settings": settings, "capCo": co, "cells": cells,
                       "kind": "static" if static else "evaporating", "rc": rc, "cpu": cpu(log),
                       "steps": sum(counts.values()) + 1, "dt": dt,
                       "binds": ", ".join("%s %d" % kv for kv in sorted(counts.items(), key=lambda x: -x[1]))}
                if static:
                    r = subprocess.run([sys.executable, LAPLACE, c, "0.001", str(SIGMA)],
                                       capture_output=True, text=True)
                    lap = dict(l.split() for l in r.stdout.split("\n") if l.strip())
                    umax = 0.0
                    for t in os.listdir(c):
                        if re.match(r"^[0-9.e-]+$", t) and t != "0" and os.path.isfile(os.path.join(c, t, "U")):
                            U = foamField.read_internal(os.path.join(c, t, "U"))
                            if isinstance(U, list):
                                umax = max(umax, max(math.sqrt(u[0] ** 2 + u[1] ** 2 + u[2] ** 2) for u in U))
                    row.update({"laplaceErr": float(lap.get("relErr", "nan")), "umax": umax})
                else:
                    try:
                        r = d2law.analyse(log, D, DC, 1000.0)
                        row.update({"d2Err": r.get("errRel", float("nan")), "balance": r["balance"],
                                    "alphaMin": r["alphaMin"], "alphaMax": r["alphaMax"]})
                    except SystemExit as e:
                        row.update({"d2Err": float("nan"), "note": str(e)})
                table.append(row)
                print(fmt(row), flush=True)
    if a.csv:
        keys = ["settings", "capCo", "cells", "kind", "rc", "steps", "dt", "cpu", "d2Err", "balance",
                "alphaMin", "alphaMax", "laplaceErr", "umax", "binds"]
        with open(a.csv, "w") as f:
            f.write(",".join(keys) + "\n")
            for r in table:
                f.write(",".join('"%s"' % r[k] if k == "binds" else str(r.get(k, "")) for k in keys) + "\n")
    return 0


def fmt(r):
    s = "%-22s co %-3s %2d cells/mm %-11s rc %d steps %5d dt %.3g cpu %7.1f s" % (
        r["settings"], r["capCo"], r["cells"], r["kind"], r["rc"], r["steps"], r["dt"], r["cpu"] or -1)
    if r["kind"] == "static":
        s += "  Laplace %+.2f %%  peak |U| %.1f mm/s" % (100 * r["laplaceErr"], 1e3 * r["umax"])
    else:
        s += "  d2 error %.2f %%  balance %.1e  alpha [%.2g, 1%+.1e]" % (
            100 * abs(r.get("d2Err", float("nan"))), r.get("balance", float("nan")),
            r.get("alphaMin", float("nan")), r.get("alphaMax", float("nan")) - 1)
    return s + "  [" + r["binds"] + "]"


if __name__ == "__main__":
    sys.exit(main())
