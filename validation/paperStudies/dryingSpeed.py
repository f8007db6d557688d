#!/usr/bin/env python3
"""Convergence in the time scaling (issue 14, item 2): the granule at
(omega_o = 150 kN/m^2, sigma0), ratio 0 and 1, dried at three speeds
(film concentration c_f = 150, 75, 37.5 kg/m^3: the tutorial's and two
slower, read from each case's evaporationProperties), three seeds each,
through runGranule (variant cf<c_f>; no variant is the tutorial's 150).

    python3 dryingSpeed.py WORK [WORK ...]

Appends its rows (dryingSpeed_*, replacing earlier ones) to results.csv
(quantity,value,target,unit,runtime_s), writes dryingSpeed.png in the
current folder and prints one PASS/FAIL line per target: for each ratio, the dry packing density (hull) and the core radius
over the outer radius of the two slowest speeds agree within twice the seed
scatter (the pooled standard deviation of the two speeds' seeds). Exits 1 on
a miss.

What the speed changes (tutorials/singleGranule/README.md, regime): U_s and
Pi_v in proportion to c_f (Pi_v = 0.046 at 150), t_dry/t_snap inversely;
nothing else of the table.

Also, without a target: the study's sigma0/10 granules at (150, ratio 0.5
and 1), where runGranule dries at c_f = 15 kg/m^3 (c_f in proportion to
sigma below sigma0 keeps Pi_v at 0.046), against the same granules at 150
and 37.5 (variants cf150, cf37.5: Pi_v 0.46 and 0.11), one seed each: rows
dryingSpeed_s0.1_*, the right panel of dryingSpeed.png.
"""
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../bin"))
import paperStudies  # noqa: E402  (granule(): one granule's figures)
import sgResults  # noqa: E402

PI_V_150 = 0.046     # Pi_v at c_f = 150 kg/m^3, sigma0 (regime table)


def pi_v(cf, sigma_factor=1.0):
    """Pi_v at film concentration cf [kg/m^3] and sigma/sigma0: U_s/sigma"""
    return PI_V_150 * cf / 150 / sigma_factor
SPEEDS = (150.0, 75.0, 37.5)


def film_concentration(g):
    """c_f [kg/m^3] as the granule's case has it (evaporationProperties)"""
    text = open(os.path.join(g["dir"], "constant", "evaporationProperties")).read()
    return float(re.search(r"^\s*cSurface\s+([0-9.eE+-]+)\s*;", text, re.M).group(1))


def mean_std(xs):
    m = sum(xs) / len(xs)
    s = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else float("nan")
    return m, s


def main():
    gs = []
    low = []
    for work in sys.argv[1:]:
        for f in sorted(glob.glob(os.path.join(work, "*", "done"))):
            g = paperStudies.granule(os.path.dirname(f))
            if (g["omegaO"] == 150e3 and abs(g["sigmaFactor"] - 0.1) < 1e-9 and g["ratio"] in (0.5, 1)
                    and g["seed"] == 1 and str(g.get("variant", "") or "") in ("", "cf150", "cf37.5")):
                g["cf"] = film_concentration(g)
                low.append(g)
            if (g["omegaO"] == 150e3 and abs(g["sigmaFactor"] - 1) < 1e-9 and g["ratio"] in (0, 1)
                    and str(g.get("variant", "") or "") in ("", "cf75", "cf37.5")):
                g["cf"] = film_concentration(g)
                gs.append(g)
    if os.path.isfile("results.csv"):
        keep = [l for l in open("results.csv") if not l.startswith("dryingSpeed_")]
        open("results.csv", "w").writelines(keep)
    res = sgResults.Results("results.csv", append=True, value="%.6g", target="%.6g")
    if not gs:
        res.verdict("dryingSpeed_granules", False, "no granule of the study in %s" % " ".join(sys.argv[1:]))
        return 1

    table = {}
    for g in gs:
        table.setdefault((g["ratio"], g["cf"]), []).append(g)
    for (ratio, cf), group in sorted(table.items()):
        pk = [g["packing"] for g in group]
        core = [g["coreOverOuter"] for g in group]
        cl = [g["packingCluster"] for g in group]
        rt = sum(g["runtime"] for g in group)
        m, s = mean_std(pk)
        mc, sc = mean_std(core)
        ml, sl = mean_std(cl)
        tag = "r%g_cf%g" % (ratio, cf)
        res.info("dryingSpeed_packing_" + tag, m, "mean %.4f, seed scatter %.4f over %d seeds (%s), largest cluster %.4f +- %.4f, "
                 "core/outer %.3f +- %.3f, Pi_v %.3f, exits %s" % (
                     m, s, len(pk), " ".join("%.4f" % x for x in pk), ml, sl, mc, sc,
                     pi_v(cf), " ".join(str(g["exit"]) for g in group)),
                 "", "-", rt)

    # the targets: the two slowest speeds agree within twice the seed scatter
    slow = sorted({cf for (_, cf) in table})[:2]
    for ratio in (0, 1):
        groups = [table.get((ratio, cf), []) for cf in slow]
        if len(slow) < 2 or any(len(g) < 2 for g in groups):
            res.verdict("dryingSpeed_converged_r%g" % ratio, False, "fewer than 2 speeds with 2 seeds or more")
            continue
        rt = sum(g["runtime"] for grp in groups for g in grp)
        for q, f in (("packing", lambda g: g["packing"]),
                     ("coreOverOuter", lambda g: g["coreOverOuter"])):
            (m1, s1), (m2, s2) = (mean_std([f(g) for g in grp]) for grp in groups)
            scatter = math.sqrt(0.5 * (s1 ** 2 + s2 ** 2))
            d = abs(m1 - m2)
            ok = d <= 2 * scatter
            res.verdict("dryingSpeed_converged_%s_r%g" % (q, ratio), ok,
                        "%.4g difference of the means at c_f %g and %g kg/m^3 (%.4f, %.4f) (target <= 2 x seed "
                        "scatter %.4g)" % (d, slow[0], slow[1], m1, m2, 2 * scatter), d, "<= %.4g" % (2 * scatter),
                        "-", rt)
    for g in sorted(low, key=lambda g: (g["ratio"], -g["cf"])):
        piv = pi_v(g["cf"], g["sigmaFactor"])
        res.info("dryingSpeed_s0.1_packing_r%g_cf%g" % (g["ratio"], g["cf"]), g["packing"],
                 "sigma0/10, one seed: hull %.4f, largest cluster %.4f, core/outer %.3f, Pi_v %.3f, exit %s" % (
                     g["packing"], g["packingCluster"], g["coreOverOuter"], piv, g["exit"]),
                 "no target: the study's speed at sigma0/10 (c_f 15) against 150 and 37.5", "-", g["runtime"])
    plot(table, low)
    return res.status()


def decorate(ax, xlabel, ylabel, title):
    ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def plot(table, low):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4))
    for ratio, colour in ((0, "C0"), (1, "C3")):
        cfs = sorted(cf for (r, cf) in table if r == ratio)
        for key, style, label in (("packing", "-o", "hull"), ("packingCluster", "--s", "largest cluster")):
            ms = [mean_std([g[key] for g in table[(ratio, cf)]]) for cf in cfs]
            ax.errorbar([pi_v(cf) for cf in cfs], [m for m, _ in ms], yerr=[s for _, s in ms],
                        fmt=style, color=colour, capsize=3, label="ratio %g, %s" % (ratio, label))
    decorate(ax, "Pi_v (drying speed: c_f = 37.5, 75, 150 kg/m^3)",
             "dry packing density (mean and seed scatter)",
             "omega_o = 150 kN/m^2, sigma0, full granule")
    for ratio, colour in ((0.5, "C2"), (1, "C3")):
        gs = sorted((g for g in low if g["ratio"] == ratio), key=lambda g: g["cf"])
        piv = [pi_v(g["cf"], g["sigmaFactor"]) for g in gs]
        bx.plot(piv, [g["packing"] for g in gs], "-o", color=colour, label="ratio %g, hull" % ratio)
        bx.plot(piv, [g["coreOverOuter"] for g in gs], ":^", color=colour,
                label="ratio %g, core/outer" % ratio)
    decorate(bx, "Pi_v (c_f = 15, 37.5, 150 kg/m^3)", "dry packing density; core radius / outer radius",
             "omega_o = 150 kN/m^2, sigma0/10, full granule, seed 1")
    fig.tight_layout()
    fig.savefig("dryingSpeed.png", dpi=120)


if __name__ == "__main__":
    sys.exit(main())
