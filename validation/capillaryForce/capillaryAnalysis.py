#!/usr/bin/env python3
"""Capillary force (eq. 14) validation: metrics, results.csv, plots, PASS/FAIL.

Reads the manifest written by Allrun/Alltest, one run per line:
    kind dir profile dxOverR thetaDeg frac gradient deltaT runtime_s
(kind = probe | settle) and each run's out.csv from capillaryForceDriver
(gradient = the depth method) or, for gradient = sprayGranuleFoam, from the
project's solver (capSolverRun in caseFunctions.sh).

Probe (a force on a particle held at depth d, the real ParticleForce through
OpenFOAM's interpolation, against eq. 14 at the true depth); per run, over
the 5 lateral positions in the cell:
  depthErr      max |d_est - d|/r over |d| <= r (d_est: what the force sees)
  FmaxErr       |max_d F - pi r sigma (1 + cos Theta)| / that maximum
  FmaxDepthErr  |argmax_d F + r sin(Theta/2)| / r
  eqErr         |zero of F - r cos Theta| / r (static equilibrium; 1 if
                F has no stable zero in -1.2 r ... 1.2 r)
Settle (one particle released at -0.8 r, Stokes drag, frozen surface):
  eqDepthErr    |final depth - r cos Theta| / r
  tSettle       time to stay within 0.01 r of the final depth, in units of the
                relaxation time tau = 6 pi mu r/(2 pi sigma) = 3 mu r/sigma
  trajectoryErr max |d(t) - d_ode(t)|/r against the overdamped motion
                6 pi mu r dd/dt = F(d + offset) (RK4), offset the settled
                bias: the dynamics of eq. 14 with the Stokes drag of eq. 12
  tSettleRatio  tSettle over that of the same ODE

Usage: capillaryAnalysis.py MANIFEST [--csv results.csv] [--plots DIR]
Prints one PASS/FAIL line per target; exits 1 when one is missed.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import sgResults  # noqa: E402  (the validation kit: rows and verdict lines)

R = 1e-5            # particle radius [m]
SIGMA = 7.07e-3     # [N/m], constant/transportProperties
MU = 0.1            # nu*rhoInf [Pa s]
TAU = 3*MU*R/SIGMA  # overdamped relaxation time [s]
PAPER_DX = 1e-3/30/R  # Table 1: 30 cells per mm, in units of r

# Targets (see targeted(): smooth, MULES-like interface band; cells from the
# paper's size down to r; the error is an offset ~0.026 dx, so coarser cells
# are reported only)
TARGETS = {
    "depthErr": 0.15,
    "FmaxErr": 0.02,
    "FmaxDepthErr": 0.15,
    "eqErr": 0.10,
    "eqDepthErr": 0.10,
    "trajectoryErr": 0.05,
}
UNITS = {
    "depthErr": "r", "FmaxErr": "-", "FmaxDepthErr": "r", "eqErr": "r",
    "eqDepthErr": "r", "tSettle": "tau", "lateralDrift": "r",
    "tSettleRatio": "-", "trajectoryErr": "r",
}


def targeted(profile, dxr, gradient="distance"):
    """Targets hold for the default depth method on the smooth band, from
    cells as large as the paper's (30 per mm, 3.33 r) down to cells of r"""
    return (profile == "smooth" and 1 - 1e-9 <= dxr <= PAPER_DX + 1e-9
            and gradient in ("distance", "sprayGranuleFoam", "sprayGranuleFoamNp2"))


def read(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def probe_metrics(rows, theta):
    fmax = math.pi*R*SIGMA*(1 + math.cos(theta))
    out = {"depthErr": 0.0, "FmaxErr": 0.0, "FmaxDepthErr": 0.0, "eqErr": 0.0}
    for k in sorted({r["lateral"] for r in rows}):
        rr = [r for r in rows if r["lateral"] == k]
        inside = [r for r in rr if abs(r["d_over_r"]) <= 1 + 1e-9]
        out["depthErr"] = max(out["depthErr"], max(
            abs(r["dEst_over_r"] - r["d_over_r"]) for r in inside))
        best = max(rr, key=lambda r: r["F_num"])
        out["FmaxErr"] = max(out["FmaxErr"], abs(best["F_num"] - fmax)/fmax)
        out["FmaxDepthErr"] = max(out["FmaxDepthErr"],
                                  abs(best["d_over_r"] + math.sin(theta/2)))
        # the stable zero: F goes from + (pulled in) to - (pushed out)
        zero = None
        for a, b in zip(rr, rr[1:]):
            if a["F_num"] > 0 and b["F_num"] <= 0:
                s = a["F_num"]/(a["F_num"] - b["F_num"])
                zero = a["d_over_r"] + s*(b["d_over_r"] - a["d_over_r"])
                break
        err = 1.0 if zero is None else abs(zero - math.cos(theta))
        out["eqErr"] = max(out["eqErr"], err)
    return out


def settle_time(ts, ds):
    """First time after which the depth stays within 0.01 r of its end"""
    t_settle = ts[-1]
    for t, d in zip(reversed(ts), reversed(ds)):
        if abs(d - ds[-1]) > 0.01:
            break
        t_settle = t
    return t_settle


def overdamped(theta, d0, offset, t_end, n=20000):
    """Depth/r against time of c dd/dt = F(d + offset) (inertia m/c ~ 1e-3
    tau neglected), RK4; offset = the constant depth bias the force sees"""
    c = 6*math.pi*MU*R

    def rate(d):
        x = d + offset
        if abs(x) >= 1:
            return 0.0
        w = math.acos(-x)
        return 2*math.pi*R*SIGMA*math.sin(w)*math.sin(w + theta)/c/R

    h = t_end/n
    ts, ds = [0.0], [d0]
    d = d0
    for i in range(n):
        k1 = rate(d); k2 = rate(d + 0.5*h*k1); k3 = rate(d + 0.5*h*k2); k4 = rate(d + h*k3)
        d += h*(k1 + 2*k2 + 2*k3 + k4)/6
        ts.append((i + 1)*h); ds.append(d)
    return ts, ds


def settle_metrics(rows, theta):
    ts = [r["t"] for r in rows]
    ds = [r["depth_over_r"] for r in rows]
    final = ds[-1]
    # The same law with the simulated bias: checks the dynamics (force
    # magnitude and Stokes drag 6 pi mu r) apart from the static offset
    offset = math.cos(theta) - final
    to, do = overdamped(theta, ds[0], offset, ts[-1])
    dev = 0.0
    j = 0
    for t, d in zip(ts, ds):
        while j + 1 < len(to) and to[j + 1] <= t:
            j += 1
        dev = max(dev, abs(d - do[j]))
    return {
        "eqDepthErr": abs(final - math.cos(theta)),
        "tSettle": settle_time(ts, ds)/TAU,
        # nan when the biased law never acts from the start (ODE at rest)
        "tSettleRatio": settle_time(ts, ds)/(settle_time(to, do) or math.nan),
        "trajectoryErr": dev,
        "lateralDrift": rows[-1]["lateral_over_r"],
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("manifest")
    ap.add_argument("--csv", default=None)
    ap.add_argument("--plots", default=None)
    args = ap.parse_args()

    runs = []
    with open(args.manifest) as f:
        for line in f:
            w = line.split()
            if len(w) != 9:
                continue
            kind, d, prof, dxr, th, frac, grad, dt, rt = w
            runs.append(dict(kind=kind, dir=d, profile=prof, dxr=float(dxr),
                             theta=float(th), frac=float(frac), gradient=grad,
                             dt=float(dt), runtime=float(rt)))

    # Metrics per run; missing output is a failed run
    failed_runs = []
    for run in runs:
        path = os.path.join(run["dir"], "out.csv")
        try:
            rows = read(path)
            th = math.radians(run["theta"])
            run["rows"] = rows
            run["m"] = (probe_metrics if run["kind"] == "probe"
                        else settle_metrics)(rows, th)
        except (OSError, ValueError, IndexError, KeyError) as e:
            failed_runs.append("%s (%s)" % (run["dir"], e))

    # Aggregate: worst over interface position (frac) and, for the probe,
    # over contact angle; one row per (kind, gradient, profile, dx[, theta])
    results = []   # (quantity, value, target, unit, runtime)
    groups = {}
    for run in runs:
        if "m" not in run:
            continue
        key = (run["kind"], run["gradient"], run["profile"], run["dxr"],
               run["theta"] if run["kind"] == "settle" else None, run["dt"])
        g = groups.setdefault(key, {"runtime": 0.0, "m": {}})
        g["runtime"] += run["runtime"]
        for q, v in run["m"].items():
            g["m"][q] = max(g["m"].get(q, 0.0), v)

    for key in sorted(groups, key=lambda k: (k[0], k[1], k[2], k[3], k[4] or 0, k[5])):
        kind, grad, prof, dxr, th, dt = key
        g = groups[key]
        name = "%s_%s_dx%.3gr" % (kind, prof, dxr)
        if grad != "distance":
            name += "_" + grad
        if th is not None:
            name += "_theta%g" % th
        if kind == "settle" and abs(dt - 1e-5) > 1e-12:
            name += "_dt%.3gtau" % (dt/TAU)
        for q, v in sorted(g["m"].items()):
            tgt = TARGETS.get(q) if targeted(prof, dxr, grad) else None
            if kind == "settle" and abs(dt - 1e-5) > 1e-12:
                tgt = None
            # In the solver mu is the mixture's at the particle, not the
            # liquid's: only the rest position is compared there
            if grad.startswith("sprayGranuleFoam") and q != "eqDepthErr":
                tgt = None
            results.append((name + "_" + q, v, tgt, UNITS.get(q, "-"), g["runtime"]))

    # Serial against parallel solver runs of the same case: the rest depth
    for run in runs:
        if "rows" not in run or not run["gradient"].startswith("sprayGranuleFoamNp"):
            continue
        for ser in runs:
            if ("rows" in ser and ser["gradient"] == "sprayGranuleFoam"
                    and ser["theta"] == run["theta"] and ser["frac"] == run["frac"]):
                diff = abs(run["rows"][-1]["depth_over_r"] - ser["rows"][-1]["depth_over_r"])
                results.append(("settle_%s_theta%g_serialParallelDiff" % (run["gradient"], run["theta"]),
                                diff, 1e-3, "r", run["runtime"]))

    # One line per target, every figure a row (the validation kit)
    res = sgResults.Results(args.csv, value="%.6g", runtime="%.3g")
    for q, v, t, u, rt in results:
        if t is None:
            res.row(q, v, "", u, rt)
        else:
            res.check(q, v, "<=", t, unit=u, runtime=rt, target="<=%g" % t,
                      text="%.4g %s (tolerance <= %g %s)" % (v, u, t, u))
    for fr in failed_runs:
        res.verdict("run", False, fr)
    status = res.status()

    if args.plots:
        plots(runs, groups, args.plots)
    return status


def plots(runs, groups, outdir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("capillaryAnalysis: matplotlib missing, no plots")
        return
    F0 = 2*math.pi*R*SIGMA
    thetas = sorted({r["theta"] for r in runs})
    colours = dict(zip(thetas, ["C0", "C1", "C2", "C3", "C4"]))

    def near(a, b):
        return abs(a - b) < 1e-6

    # 1. Force against depth at the paper's resolution
    profiles = [p for p in ("smooth", "sharp") if any(r["profile"] == p for r in runs)]
    fig, axes = plt.subplots(1, len(profiles), figsize=(6*len(profiles), 4.5), squeeze=False)
    for ax, prof in zip(axes[0], profiles):
        for th in thetas:
            sel = [r for r in runs if r["kind"] == "probe" and "rows" in r
                   and r["profile"] == prof and near(r["dxr"], PAPER_DX)
                   and r["gradient"] == "distance" and r["theta"] == th]
            if not sel:
                continue
            d = [x / 100 for x in range(-120, 121)]
            t = math.radians(th)
            exact = [(2*math.pi*R*SIGMA*math.sin(math.acos(-x))*math.sin(math.acos(-x) + t)
                      if abs(x) < 1 else 0)/F0 for x in d]
            ax.plot(d, exact, "-", color=colours[th], label="eq. 14, $\\Theta$ = %g°" % th)
            for r in sel:
                ax.plot([x["d_over_r"] for x in r["rows"]],
                        [x["F_num"]/F0 for x in r["rows"]], ".", ms=1.5,
                        color=colours[th], alpha=0.4)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("depth of the centre below the surface d/r")
        ax.set_ylabel("F / (2 $\\pi$ r $\\sigma$) (into the liquid)")
        ax.set_title("%s interface, $\\Delta x$ = %.3g r (dots: ParticleForce)" % (prof, PAPER_DX))
        ax.legend(fontsize=7); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(os.path.join(outdir, "forceVsDepth.png"), dpi=120)
    plt.close(fig)

    # 2. Probe errors against resolution
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for ax, q in zip(axes, ("depthErr", "FmaxErr", "eqErr")):
        for method, style in (("distance", ""), ("linear", "x"), ("interpolated", "+")):
            for prof, mk in (("smooth", "o-"), ("sharp", "s--")):
                pts = sorted((k[3], min(g["m"][q], 2.0)) for k, g in groups.items()
                             if k[0] == "probe" and k[1] == method and k[2] == prof)
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts],
                            (style + ":") if style else mk, ms=7,
                            color="C0" if prof == "smooth" else "C1",
                            label="%s, %s" % (prof, method))
        if q in TARGETS:
            ax.axhline(TARGETS[q], color="r", lw=0.8, ls=":", label="target (smooth, r <= dx <= 3.33 r)")
        ax.set_yscale("log")
        ax.axvline(PAPER_DX, color="grey", lw=0.8, ls="--", label="paper (30 cells/mm)")
        ax.set_xlabel("cell size / particle radius"); ax.set_ylabel("%s [%s]" % (q, UNITS[q]))
        ax.set_xscale("log"); ax.grid(alpha=0.3, which="both"); ax.legend(fontsize=7)
    axes[0].set_title("depth seen by the force"); axes[1].set_title("largest pull")
    axes[2].set_title("zero of the force (equilibrium)")
    fig.tight_layout(); fig.savefig(os.path.join(outdir, "probeErrorVsResolution.png"), dpi=120)
    plt.close(fig)

    # 3. Settling trajectories at the paper's resolution
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for r in runs:
        if (r["kind"] == "settle" and "rows" in r and r["profile"] == "smooth"
                and near(r["dxr"], PAPER_DX) and abs(r["dt"] - 1e-5) < 1e-12):
            solver = r["gradient"].startswith("sprayGranuleFoam")
            ax.plot([x["t"]/TAU for x in r["rows"]], [x["depth_over_r"] for x in r["rows"]],
                    "o" if solver else "-", ms=4, mfc="none", color=colours[r["theta"]], lw=1,
                    label="$\\Theta$ = %g°, surface at %.2f of a cell%s"
                    % (r["theta"], r["frac"], ", %s" % r["gradient"] if solver else ""))
    for th in thetas:
        ax.axhline(math.cos(math.radians(th)), color=colours[th], ls=":", lw=0.8)
    ax.set_xlabel("t / $\\tau$   ($\\tau$ = 3 $\\mu$ r / $\\sigma$ = %.3g ms)" % (TAU*1e3))
    ax.set_ylabel("depth d/r (dotted: r cos $\\Theta$)")
    ax.set_title("release at -0.8 r, smooth interface, $\\Delta x$ = %.3g r" % PAPER_DX)
    ax.grid(alpha=0.3); ax.legend(fontsize=6)
    fig.tight_layout(); fig.savefig(os.path.join(outdir, "settleTrajectories.png"), dpi=120)
    plt.close(fig)

    # 4. Settled depth error against resolution, and against run time
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for prof, ls in (("smooth", "-"), ("sharp", "--")):
        for th in thetas:
            pts = sorted((k[3], g["m"]["eqDepthErr"]) for k, g in groups.items()
                         if k[0] == "settle" and k[1] == "distance" and k[2] == prof and k[4] == th
                         and abs(k[5] - 1e-5) < 1e-12)
            if pts:
                axes[0].plot([p[0] for p in pts], [p[1] for p in pts], "o" + ls,
                             color=colours[th], label="%s, $\\Theta$ = %g°" % (prof, th))
    axes[0].axhline(TARGETS["eqDepthErr"], color="r", lw=0.8, ls=":", label="target (smooth, r <= dx <= 3.33 r)")
    axes[0].axvline(PAPER_DX, color="grey", lw=0.8, ls="--")
    axes[0].set_xscale("log"); axes[0].set_xlabel("cell size / particle radius")
    axes[0].set_ylabel("|settled depth - r cos $\\Theta$| / r"); axes[0].grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=6)
    pts = sorted((g["runtime"], g["m"]["eqDepthErr"], k[5]) for k, g in groups.items()
                 if k[0] == "settle" and k[1] == "distance" and k[2] == "smooth"
                 and near(k[3], PAPER_DX) and k[4] == 60)
    if pts:
        axes[1].plot([p[0] for p in pts], [p[1] for p in pts], "o-")
        for p in pts:
            axes[1].annotate("dt = %.2g $\\tau$" % (p[2]/TAU), (p[0], p[1]), fontsize=7)
    axes[1].set_xscale("log"); axes[1].set_xlabel("wall-clock run time [s] (20 $\\tau$ simulated)")
    axes[1].set_ylabel("|settled depth - r cos $\\Theta$| / r, $\\Theta$ = 60°")
    axes[1].grid(alpha=0.3, which="both")
    fig.tight_layout(); fig.savefig(os.path.join(outdir, "settleErrorVsResolutionAndRuntime.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
