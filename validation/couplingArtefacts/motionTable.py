#!/usr/bin/env python3
"""The particles' motion of drying granules against issue 13's targets.

    python3 motionTable.py [--results CSV] [--plot PNG] [--prefix P] CASE...
                           [--compare CASE...]

For each case (a granule run with controlDict motionReport yes) from its
log.sprayGranuleFoam (bin/sgLog.py) and log.granuleAnalysis:
  drift      largest centre-of-mass speed of the particles [m/s]   <= 1e-3
  spin       largest rigid angular velocity [rad/s]                <= 5
  p99OverUs  largest ratio of the 99th percentile of the particle speeds
             to the surface speed, after the first 0.5 ms, while liquid
             is left (> 2 % of the start volume)                   <= 5
  cluster    particles not in the largest cluster when dry          == 0
  stopped    1 if the solver stopped (the overlap check or another
             FatalError)                                            == 0
The surface speed is that of the d^2 law fitted to the liquid volume's
equivalent radius, R^2 = R0^2 - K t over the steps with 10-90 % of the
liquid left: U_s = K/(2R) (the step-to-step dR/dt of a VoF volume is
noise). One PASS/FAIL line per target and case, rows in CSV; the plot shows
drift, spin and rms speed against t/t_dry for every case.
"""
import argparse
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import sgLog  # noqa: E402
import sgResults  # noqa: E402

TARGETS = {"drift": 1e-3, "spin": 5.0, "p99OverUs": 5.0}


def d2_fit(rows, V0):
    """K of R^2 = R0^2 - K t (least squares) over 10-90 % of the liquid"""
    pts = []
    for r in rows:
        f = r["V"]/V0
        if 0.1 < f < 0.9:
            R = (3*r["V"]/(4*math.pi))**(1/3)
            pts.append((r["t"], R*R))
    if len(pts) < 3:
        return float("nan")
    n = len(pts)
    mt = sum(p[0] for p in pts)/n
    my = sum(p[1] for p in pts)/n
    sxx = sum((p[0] - mt)**2 for p in pts)
    sxy = sum((p[0] - mt)*(p[1] - my) for p in pts)
    return -sxy/sxx if sxx > 0 else float("nan")


def analyse(case):
    log = os.path.join(case, "log.sprayGranuleFoam")
    rows = sgLog.read(log, need=("V", "drift"))
    text = open(log, errors="replace").read() if os.path.isfile(log) else ""
    # the granule's size (runGranule's params) names it with its folder
    size = ""
    pf = os.path.join(case, "params")
    if os.path.isfile(pf):
        for line in open(pf):
            w = line.split()
            if len(w) == 2 and w[0] == "size":
                size = w[1] + "_"
    out = {"case": size + os.path.basename(case.rstrip("/")), "rows": rows,
           "stopped": int("FOAM FATAL" in text or "FOAM exiting" in text)}
    if not rows:
        out.update(drift=float("nan"), spin=float("nan"), p99OverUs=float("nan"),
                   cluster=float("nan"), tDry=float("nan"))
        return out
    V0 = max(r["V"] for r in rows)
    K = d2_fit(rows, V0)
    out["drift"] = max(r["drift"] for r in rows)
    out["spin"] = max(r["spin"] for r in rows)
    ratio = 0.0
    for r in rows:
        if r["t"] > 5e-4 and r["V"] > 0.02*V0:
            R = (3*r["V"]/(4*math.pi))**(1/3)
            Us = K/(2*R)
            ratio = max(ratio, r["p99Speed"]/Us)
    out["p99OverUs"] = ratio if K == K else float("nan")
    out["Us0"] = K/(2*(3*V0/(4*math.pi))**(1/3)) if K == K else float("nan")
    out["tDry"] = rows[-1]["t"]
    out["cluster"] = float("nan")
    out["packing"] = float("nan")
    ga = os.path.join(case, "log.granuleAnalysis")
    if os.path.isfile(ga):
        for line in open(ga):
            m = re.search(r": N \d+, packing density ([0-9.eE+-]+)", line)
            if m and out["packing"] != out["packing"]:
                out["packing"] = float(m.group(1))
            m = re.search(r"largest cluster of touching particles.*: (\d+) of (\d+)", line)
            if m:
                # and those that escaped through the box's walls
                out["cluster"] = (int(m.group(2)) - int(m.group(1))
                                  + rows[-1].get("escaped", 0))
    rt = os.path.join(case, "runtime")
    out["runtime"] = float(open(rt).read().split()[0]) if os.path.isfile(rt) else None
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results")
    ap.add_argument("--plot")
    ap.add_argument("--prefix", default="")
    ap.add_argument("--compare", nargs="*", default=[],
                    help="cases of another coupling: INFO lines, not targets")
    ap.add_argument("cases", nargs="+")
    a = ap.parse_args()
    res = sgResults.Results(a.results, append=True)
    table = [analyse(c) for c in a.cases] + [dict(analyse(c), compare=True) for c in a.compare]
    for o in table:
        n = a.prefix + o["case"]
        rt = o.get("runtime")
        if o.get("compare"):
            for k, u in (("drift", "m/s"), ("spin", "rad/s"), ("p99OverUs", "-"),
                         ("cluster", "particles"), ("stopped", "-")):
                res.info(n + "_" + ("particlesOffCluster" if k == "cluster" else k), o[k],
                         "%.4g %s" % (o[k], u), "another coupling or fluid step, for comparison", unit=u, runtime=rt)
            res.info(n + "_packing", o["packing"], "%.4g" % o["packing"],
                     "dry packing density of the hull of all particles", unit="-", runtime=rt)
            continue
        res.check(n + "_drift", o["drift"], "<=", TARGETS["drift"], unit="m/s", runtime=rt,
                  what="largest centre-of-mass speed of the particles")
        res.check(n + "_spin", o["spin"], "<=", TARGETS["spin"], unit="rad/s", runtime=rt,
                  what="largest rigid angular velocity")
        res.check(n + "_p99OverUs", o["p99OverUs"], "<=", TARGETS["p99OverUs"], runtime=rt,
                  what="largest p99 particle speed / surface speed after 0.5 ms "
                       "(U_s0 %.3g mm/s from the d^2 fit)" % (1e3*o.get("Us0", float("nan"))))
        res.check(n + "_particlesOffCluster", o["cluster"], "<=", 0, runtime=rt,
                  what="particles not in the largest cluster when dry")
        res.check(n + "_stopped", o["stopped"], "<=", 0, runtime=rt,
                  what="1 if the solver stopped (overlap check or another FatalError)")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
        for o in table:
            rows = o["rows"]
            if not rows:
                continue
            t = [r["t"]/o["tDry"] for r in rows]
            ls = "--" if o["case"].startswith("reduced") else "-"
            ax[0].semilogy(t, [max(r["drift"], 1e-9)*1e3 for r in rows], ls, label=o["case"])
            ax[1].semilogy(t, [max(r["spin"], 1e-9) for r in rows], ls, label=o["case"])
            ax[2].semilogy(t, [r["rmsSpeed"]*1e3 for r in rows], ls, label=o["case"])
        for x, lab, tgt in zip(ax, ("drift [mm/s]", "spin [rad/s]", "rms particle speed [mm/s]"),
                               (1, 5, None)):
            x.set_xlabel("t / t_end")
            x.set_ylabel(lab)
            if tgt:
                x.axhline(tgt, color="k", ls="--", lw=0.8)
        fig.legend(*ax[0].get_legend_handles_labels(), loc="center right", fontsize=6)
        fig.subplots_adjust(right=0.83)
        fig.savefig(a.plot, dpi=110)
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
