#!/usr/bin/env python3
"""Net force and torque of the CSF force, from a sprayGranuleFoam log.

    python3 netForce.py LOG [--from T0] [--csv OUT]

Reads the solver's "Surface tension:" lines (surfaceTensionForce.H): the net
force and torque the CSF gives the fluid (torque about the liquid's
centroid), the sum of the cells' |force| ('scale') and, with
'surfaceTensionNetForce removed', what is left after the removal. Prints
'key value' lines over the steps from T0 on:
    steps, maxForce, maxTorque, maxScale, maxForceAfter, maxTorqueAfter,
    maxRelAfter (largest |force after|/scale), cpuPerStep (the CSF's CPU
    time per fluid step [s]), stepTime (the whole step, ExecutionTime per
    step [s]); --csv writes t, |F|, |T|, scale, |F after|, |T after|.
"""
import argparse
import math
import re

NUM = r"[-+0-9.eE]+|nan|-?inf"
VEC = r"\((" + NUM + r") (" + NUM + r") (" + NUM + r")\)"
LINE = re.compile(r"Surface tension: net force " + VEC + r" N, torque " + VEC
                  + r" N m, scale (" + NUM + r") N(?:; removed: .* after (" + NUM
                  + r") N, (" + NUM + r") N m)?; CPU time (" + NUM + r") s")


def read(path):
    rows, t = [], None
    last = {}
    exe = []
    with open(path) as f:
        for line in f:
            if line.startswith("Time = "):
                if last:
                    rows.append(last)
                    last = {}
                t = float(line.split()[2])
            elif line.startswith("Surface tension: net force"):
                m = LINE.match(line)
                if not m:
                    continue
                g = m.groups()
                F = math.sqrt(sum(float(x) ** 2 for x in g[0:3]))
                T = math.sqrt(sum(float(x) ** 2 for x in g[3:6]))
                cpu = float(g[9]) + last.get("cpu", 0.0)
                # the last PIMPLE iteration's force is the one the step keeps
                last = {"t": t, "F": F, "T": T, "scale": float(g[6]),
                        "Fa": float(g[7]) if g[7] else float("nan"),
                        "Ta": float(g[8]) if g[8] else float("nan"), "cpu": cpu}
            elif line.startswith("ExecutionTime"):
                exe.append((t, float(line.split()[2])))
    if last:
        rows.append(last)
    return rows, exe


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("--from", dest="t0", type=float, default=0.0)
    ap.add_argument("--csv")
    a = ap.parse_args()
    rows, exe = read(a.log)
    rows = [r for r in rows if r["t"] is not None and r["t"] >= a.t0]
    if not rows:
        raise SystemExit("netForce.py: no 'Surface tension:' lines in " + a.log)
    nanmax = lambda v: max((x for x in v if not math.isnan(x)), default=float("nan"))
    print("steps %d" % len(rows))
    print("maxForce %.6g" % max(r["F"] for r in rows))
    print("maxTorque %.6g" % max(r["T"] for r in rows))
    print("maxScale %.6g" % max(r["scale"] for r in rows))
    print("maxForceAfter %.6g" % nanmax([r["Fa"] for r in rows]))
    print("maxTorqueAfter %.6g" % nanmax([r["Ta"] for r in rows]))
    print("maxRelAfter %.6g" % nanmax([r["Fa"] / r["scale"] for r in rows if r["scale"] > 0]))
    print("cpuPerStep %.6g" % (sum(r["cpu"] for r in rows) / len(rows)))
    if len(exe) > 1:
        print("stepTime %.6g" % ((exe[-1][1] - exe[0][1]) / (len(exe) - 1)))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("t,F,T,scale,Fafter,Tafter\n")
            for r in rows:
                f.write("%.8g,%.6g,%.6g,%.6g,%.6g,%.6g\n" % (r["t"], r["F"], r["T"], r["scale"], r["Fa"], r["Ta"]))


if __name__ == "__main__":
    main()
