#!/usr/bin/env python3
"""validation/surfaceTension: results.csv, plots and PASS/FAIL lines from the
runs of Allrun.

    python3 analyse.py RUNDIR SIGMA0 SIGMA10 "OPTION ..."

Windows after the start-up transient: the viscous-capillary time mu_l R/sigma
is 3.5 ms at sigma0 and 0.35 ms at 10 sigma0; from 10 ms (sigma0) and 1 ms
(10 sigma0) on the largest |U| changes by less than its value per ms, and the
start-up is reported separately (from the first step to the window).
"""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "bin"))
import d2law  # noqa: E402
sys.path.insert(0, HERE)
from spurious import umax_series  # noqa: E402

work, s0, s10, names = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4].split()
SIG = {"s0": s0, "s10": s10}
WINDOW = {"s0": (0.010, 0.040), "s10": (0.001, 0.004)}
START = {"s0": (0.0, 0.010), "s10": (0.0, 0.001)}
rows = []
status = 0


def run(script, *args):
    out = subprocess.run([sys.executable, os.path.join(HERE, script)] + [str(a) for a in args],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
    res = {}
    for line in out.splitlines():
        w = line.split()
        if len(w) == 2:
            try:
                res[w[0]] = float(w[1])
            except ValueError:
                res[w[0]] = w[1]
    if not res:
        print("analyse.py: %s %s gave: %s" % (script, " ".join(map(str, args)), out[-300:]))
    return res


def runtime(c):
    try:
        return float(open(os.path.join(c, "runtime")).read())
    except (OSError, ValueError):
        return float("nan")


def row(q, v, target, unit, rt, op="<"):
    """A results.csv row; a target gives a PASS/FAIL line (op: < or >)"""
    global status
    rows.append((q, v, target, unit, rt))
    if target == "":
        return
    ok = (not math.isnan(v)) and (v < target if op == "<" else v > target)
    print("%s %s: %.4g (target %s %.4g)" % ("PASS" if ok else "FAIL", q, v, op, target))
    status |= (not ok)


# 1. Static drops: spurious currents, Laplace jump, cost
static = {}
for o in names:
    for s in ("s0", "s10"):
        c = os.path.join(work, "static_%s_%s" % (o, s))
        rt = runtime(c)
        w = run("spurious.py", c, SIG[s], *WINDOW[s])
        st = run("spurious.py", c, SIG[s], *START[s])
        nf = run("netForce.py", os.path.join(c, "log.sprayGranuleFoam"))
        static[(o, s)] = (w, st, nf)
        tgt = o == "default"
        row("peakU_%s_%s" % (o, s), w.get("peakUSteps", float("nan")), 5e-3 if tgt else "", "m/s", rt)
        row("peakULiquid_%s_%s" % (o, s), w.get("peakULiquid", float("nan")), 1e-3 if tgt else "", "m/s", rt)
        row("startupPeakU_%s_%s" % (o, s), st.get("peakUSteps", float("nan")), "", "m/s", rt)
        row("startupPeakULiquid_%s_%s" % (o, s), st.get("peakULiquid", float("nan")), "", "m/s", rt)
        row("laplaceRelError_%s_%s" % (o, s), abs(w.get("relErr", float("nan"))),
            0.04 if tgt else "", "-", rt)
        row("netForce_%s_%s" % (o, s), nf.get("maxForce", float("nan")), "", "N", rt)
        row("cpuPerStep_%s_%s" % (o, s), nf.get("cpuPerStep", float("nan")), "", "s", rt)
        row("stepTime_%s_%s" % (o, s), nf.get("stepTime", float("nan")), "", "s", rt)

# The default against today's CSF (same windows)
for s in ("s0", "s10"):
    d, t = static[("default", s)][0], static[("today", s)][0]
    row("peakU_default_below_today_%s" % s, d.get("peakUSteps", float("nan")),
        t.get("peakUSteps", float("nan")), "m/s", runtime(os.path.join(work, "static_default_" + s)))
nfd = static[("default", "s10")][2]
row("netForceRelAfter_static_default_s10", nfd.get("maxRelAfter", float("nan")), 1e-12, "-",
    runtime(os.path.join(work, "static_default_s10")))

# 2. Evaporating drop: d^2-law error, net force
res = {}
for o in ("today", "default"):
    c = os.path.join(work, "evaporating_" + o)
    r = d2law.analyse(os.path.join(c, "log.sprayGranuleFoam"), 2.07e-5, 50, 1000.0)
    nf = run("netForce.py", os.path.join(c, "log.sprayGranuleFoam"), "--csv",
             os.path.join(c, "netForce.csv"))
    res[o] = (r, nf)
    rt = runtime(c)
    row("d2LawRelError_evaporating_%s" % o, abs(r["errRel"]), 0.05, "-", rt)
    row("netForce_evaporating_%s" % o, nf.get("maxForce", float("nan")), "", "N", rt)
    row("netTorque_evaporating_%s" % o, nf.get("maxTorque", float("nan")), "", "N m", rt)
    row("netForceScale_evaporating_%s" % o, nf.get("maxScale", float("nan")), "", "N", rt)
    row("cpuPerStep_evaporating_%s" % o, nf.get("cpuPerStep", float("nan")), "", "s", rt)
rt = runtime(os.path.join(work, "evaporating_default"))
nf = res["default"][1]
row("netForceAfter_evaporating_default", nf.get("maxForceAfter", float("nan")), "", "N", rt)
row("netTorqueAfter_evaporating_default", nf.get("maxTorqueAfter", float("nan")), "", "N m", rt)
row("netForceRelAfter_evaporating_default", nf.get("maxRelAfter", float("nan")), 1e-12, "-", rt)
# No worse than today's CSF (5 % of the error: the runs' own spread is ~0.1 %)
row("d2LawRelError_default_vs_today", abs(res["default"][0]["errRel"]),
    1.05 * abs(res["today"][0]["errRel"]), "-", rt)

# Granules: net force before/after, drift and spin of the particles at the end
for s in ("s0", "s10"):
    for o in ("today", "default"):
        c = os.path.join(work, "granule_%s_%s" % (o, s))
        log = os.path.join(c, "log.sprayGranuleFoam")
        if not os.path.isfile(log):
            continue
        nf = run("netForce.py", log, "--csv", os.path.join(c, "netForce.csv"))
        text = open(log).read()
        ended = "End\n" in text
        q = "granule_%s_%s" % (o, s)
        rt = runtime(c)
        row("netForce_" + q, nf.get("maxForce", float("nan")), "", "N", rt)
        row("netTorque_" + q, nf.get("maxTorque", float("nan")), "", "N m", rt)
        row("netForceScale_" + q, nf.get("maxScale", float("nan")), "", "N", rt)
        if o == "default":
            row("netForceAfter_" + q, nf.get("maxForceAfter", float("nan")), "", "N", rt)
            row("netTorqueAfter_" + q, nf.get("maxTorqueAfter", float("nan")), "", "N m", rt)
            row("netForceRelAfter_" + q, nf.get("maxRelAfter", float("nan")), 1e-12, "-", rt)
        row("cpuPerStep_" + q, nf.get("cpuPerStep", float("nan")), "", "s", rt)
        row("endedNormally_" + q, 1.0 if ended else 0.0, "", "-", rt)
        gm = subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "bin", "granuleMotion"), c],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
        open(os.path.join(c, "granuleMotion.txt"), "w").write(gm)
        # the last written time: "time N rmsRadius |V|[mm/s] |omega|[rad/s] ..."
        last = [l.split() for l in gm.splitlines() if l.strip() and not l.startswith("#")]
        V, om = (float(last[-1][3]) * 1e-3, float(last[-1][4])) if last else (float("nan"),) * 2
        row("driftSpeed_" + q, V, "", "m/s", rt)
        row("spin_" + q, om, "", "rad/s", rt)
        row("endTime_" + q, float(last[-1][0]) if last else float("nan"), "", "s", rt)

# 3. Serial against 2 ranks (today's CSF for reference: the difference is
#    the linear solvers'; the tolerance is Alltest's, from fvSolution's:
#    p_rgh to 1e-7, U to 1e-8)
from spurious import compare  # noqa: E402
for o in ("today", "default"):
    ser, par = os.path.join(work, "serial_static_" + o), os.path.join(work, "parallel_static_" + o)
    row("parallelPeakURelDiff_static_" + o, compare(ser, par), 1e-4 if o == "default" else "", "-",
        runtime(par))
nfp = run("netForce.py", os.path.join(work, "parallel_static_default", "log.sprayGranuleFoam"))
row("parallelNetForceRelAfter_static", nfp.get("maxRelAfter", float("nan")), 1e-12, "-",
    runtime(os.path.join(work, "parallel_static_default")))
pg = os.path.join(work, "parallel_granule")
nfg = run("netForce.py", os.path.join(pg, "log.sprayGranuleFoam"))
row("parallelNetForce_granule", nfg.get("maxForce", float("nan")), "", "N", runtime(pg))
row("parallelNetForceRelAfter_granule", nfg.get("maxRelAfter", float("nan")), 1e-12, "-", runtime(pg))

with open(os.path.join(HERE, "results.csv"), "w") as f:
    f.write("quantity,value,target,unit,runtime_s\n")
    for q, v, t, u, rt in rows:
        f.write("%s,%.6g,%s,%s,%.1f\n" % (q, v, t if t == "" else "%.6g" % t, u, rt))

# Plots
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
fig, axs = plt.subplots(1, 2, figsize=(11, 4))
for ax, s in zip(axs, ("s0", "s10")):
    for o in names:
        t, u = umax_series(os.path.join(work, "static_%s_%s" % (o, s)))
        ax.semilogy([1e3 * x for x in t], [1e3 * x for x in u], label=o, lw=1.5 if o == "default" else 0.8)
    ax.axvspan(1e3 * WINDOW[s][0], 1e3 * WINDOW[s][1], color="0.92")
    ax.axhline(5, color="r", ls="--", lw=0.8)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("largest |U| [mm/s]")
    ax.set_title("static drop, 30 cells/mm, sigma = %g N/m" % SIG[s])
    ax.grid(alpha=0.3, which="both")
axs[0].legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(HERE, "spurious.png"), dpi=120)

fig, ax = plt.subplots(figsize=(6.5, 4.2))
for c, lab in (("evaporating_today", "evaporating drop, today's CSF"),
               ("evaporating_default", "evaporating drop, default"),
               ("granule_today_s0", "granule sigma0, today's CSF"),
               ("granule_default_s0", "granule sigma0, default"),
               ("granule_today_s10", "granule 10 sigma0, today's CSF"),
               ("granule_default_s10", "granule 10 sigma0, default")):
    f = os.path.join(work, c, "netForce.csv")
    if not os.path.isfile(f):
        continue
    d = [l.split(",") for l in open(f).read().split("\n")[1:] if l]
    t = [1e3 * float(x[0]) for x in d]
    line, = ax.semilogy(t, [float(x[1]) for x in d], lw=0.8, label=lab + ": net force")
    if "default" in c:
        ax.semilogy(t, [float(x[4]) for x in d], ":", color=line.get_color(), lw=0.8,
                    label=lab + ": after removal")
ax.set_xlabel("t [ms]")
ax.set_ylabel("|net CSF force| [N]")
ax.grid(alpha=0.3, which="both")
ax.legend(fontsize=6)
fig.tight_layout()
fig.savefig(os.path.join(HERE, "netForce.png"), dpi=120)
sys.exit(status)
