#!/usr/bin/env python3
"""The rolling resistance (a model extension, doc/granularCollision.md) at
the paper's key points, beside the paper's law (validation/paperStudies).

    python3 rollingResistance.py WORK [--quick]

WORK holds granules run by ../paperStudies/runGranule with the variant
'rolling' (rollingResistance cohesion, rollingFriction 0.1) and, --quick,
the same without it and from a second seed. Writes results.csv
(quantity,value,target,unit,runtime_s) and rolling.png here; prints one
PASS/FAIL line per target (the paper's findings at the key points) and INFO
lines comparing with the paper's law; exits 1 on a miss.

The paper's findings checked (section 3, figs. 5-8):
- fig. 5: the granule without wet cohesion (ratio 0) denser than the one with
  omega_i = omega_o (ratio 1), by more than twice the seed scatter
  (at omega_o = 150 and 350 kN/m^2);
- fig. 6: no porous core at (50, 0) and (150, 0); a porous core (radius
  >= 0.3 of the outer one) at (50, 1), (150, 1), (350, 0) and (350, 1);
- fig. 7: at ratio 0.5 the density rises with sigma (10 sigma0 denser than
  sigma0/10);
- every granule whole (>= 0.95 of the particles in its largest cluster).
--quick (Alltest, reduced granules at (150, 0) and (150, 1), seeds 1 and 2):
fig. 5's order against the scatter measured in the same run, and that the
rolling resistance changes the granule (ratio 0 with against without it by
more than the scatter).
"""
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "../../bin"))
sys.path.insert(0, os.path.join(HERE, "../paperStudies"))
import sgResults  # noqa: E402
from paperStudies import granule, CORE_MIN, WHOLE_MIN  # noqa: E402


def paper_law(name):
    """The paper's law at the same point from the committed full-size study"""
    f = os.path.join(HERE, "../paperStudies/granules.csv")
    if not os.path.isfile(f):
        return None
    rows = open(f).read().split("\n")
    keys = rows[0].split(",")
    for r in rows[1:]:
        v = r.split(",")
        if v and v[0] == name:
            return dict(zip(keys, v))
    return None


def main():
    work = sys.argv[1]
    quick = "--quick" in sys.argv
    gs = [granule(os.path.dirname(f)) for f in sorted(glob.glob(os.path.join(work, "*", "done")))]
    for g in gs:
        g["variant"] = str(g.get("variant", ""))
        g["whole"] = g["nCluster"] / max(g["nInjected"], 1)
    roll = {(g["omegaO"] / 1e3, g["ratio"], round(g["sigmaFactor"], 3), int(g["seed"])): g
            for g in gs if g["variant"] == "rolling"}
    plain = {(g["omegaO"] / 1e3, g["ratio"], round(g["sigmaFactor"], 3), int(g["seed"])): g
             for g in gs if g["variant"] == ""}
    res = sgResults.Results("results.csv", value="%.6g", target="%.6g", runtime="%.1f")
    if not roll:
        res.verdict("rollingResistance", False, "no granule with the variant rolling in %s" % work)
        return 1

    for k, g in sorted(roll.items()):
        for q, key, u in (("packing", "packing", "-"), ("coreOverOuter", "coreOverOuter", "-"),
                          ("largestClusterFraction", "whole", "-")):
            res.row("%s_%s" % (q, g["name"]), g[key], "", u, g["runtime"])
        base = paper_law(g["name"].rsplit("_rolling", 1)[0])
        if base and not quick:
            res.info("paperLaw_%s" % g["name"], g["packing"],
                     "packing %.4g (core/outer %.2f, cluster %.3f) with the rolling resistance; %.4g (core/outer"
                     " %.2f) with the paper's law (../paperStudies, full size)"
                     % (g["packing"], g["coreOverOuter"], g["whole"], float(base["packing"]),
                        float(base["coreRadius"]) / float(base["outerRadius"])),
                     "a model extension reported beside the paper's law", "-", g["runtime"])

    def get(d, wo, r, sf=1.0, seed=1):
        return d.get((wo, r, round(sf, 3), seed))

    if quick:
        a0, a1 = get(roll, 150, 0), get(roll, 150, 1)
        b0, b1 = get(roll, 150, 0, seed=2), get(roll, 150, 1, seed=2)
        p0 = get(plain, 150, 0)
        if None in (a0, a1, b0, b1, p0):
            res.verdict("rollingResistanceQuick", False, "a quick granule is missing in %s" % work)
            return 1
        scatter = max(abs(a0["packing"] - b0["packing"]), abs(a1["packing"] - b1["packing"]))
        diff = 0.5 * (a0["packing"] + b0["packing"]) - 0.5 * (a1["packing"] + b1["packing"])
        rt = sum(g["runtime"] for g in (a0, a1, b0, b1))
        res.check("reduced_fig5_ratio0MinusRatio1", diff, ">", 2 * scatter,
                  "packing of ratio 0 - ratio 1 at (150, sigma0), mean of seeds 1 and 2, against twice their"
                  " scatter %.3g" % scatter, runtime=rt)
        res.check("reduced_rollingChangesRatio0", a0["packing"] - p0["packing"], ">", 2 * scatter,
                  "packing of ratio 0 with the rolling resistance - without it (seed 1)",
                  runtime=a0["runtime"] + p0["runtime"])
        for g in (a0, a1, b0, b1):
            res.check("reduced_whole_%s" % g["name"], g["whole"], ">=", WHOLE_MIN,
                      "of the particles in the largest cluster", runtime=g["runtime"])
        return res.status()

    # --- full size: the paper's findings at the key points
    f = os.path.join(HERE, "../paperStudies/granules.csv")
    # the scatter as paperStudies takes it: another seed against seed 1
    packing = {}
    for r in open(f).read().split("\n")[1:]:
        v = r.split(",")
        if len(v) > 8:
            packing[v[0]] = float(v[8])
    scatter = max((abs(p - packing[n.split("_seed")[0]]) for n, p in packing.items()
                   if "_seed" in n and n.split("_seed")[0] in packing), default=0.0)
    for wo in (150, 350):
        a, b = get(roll, wo, 0), get(roll, wo, 1)
        if a and b:
            res.check("fig5_ratio0MinusRatio1_wo%d" % wo, a["packing"] - b["packing"], ">", 2 * scatter,
                      "packing of ratio 0 - ratio 1 at sigma0 (target: twice the paper's-law study's seed"
                      " scatter %.3g)" % scatter, runtime=a["runtime"] + b["runtime"])
    # fig. 5's series at omega_o = 150: the slope over the four ratios, as
    # paperStudies' slopePackingVsRatio_wo150 (and the same target)
    series = [get(roll, 150, r) for r in (0, 0.1, 0.5, 1)]
    if all(series):
        xs, ys = [g["ratio"] for g in series], [g["packing"] for g in series]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        slope = (sum((x - mx) * (y - my) for x, y in zip(xs, ys))
                 / sum((x - mx) ** 2 for x in xs))
        res.check("fig5_slopePackingVsRatio_wo150", slope, "<", -2 * scatter,
                  "per unit ratio over 0 / 0.1 / 0.5 / 1 (%s; target: 2 seed scatters %.3g over the ratios, as"
                  " paperStudies' slopePackingVsRatio_wo150)" % (" / ".join("%.3f" % y for y in ys), 2 * scatter),
                  runtime=sum(g["runtime"] for g in series))
    for wo, r, core in ((50, 0, False), (150, 0, False), (50, 1, True), (150, 1, True),
                        (350, 0, True), (350, 1, True)):
        g = get(roll, wo, r)
        if g:
            if core:
                res.check("fig6_core_wo%d_r%g" % (wo, r), g["coreOverOuter"], ">=", CORE_MIN,
                          "core radius / outer radius (the paper: a porous core)", runtime=g["runtime"])
            else:
                res.check("fig6_noCore_wo%d_r%g" % (wo, r), g["coreOverOuter"], "<", CORE_MIN,
                          "core radius / outer radius (the paper: dense)", runtime=g["runtime"])
    lo, hi = get(roll, 150, 0.5, 0.1), get(roll, 150, 0.5, 10)
    if lo and hi:
        res.check("fig7_packing10sigma0MinusSigma0over10_r0.5", hi["packing"] - lo["packing"], ">", 0,
                  "packing at 10 sigma0 - at sigma0/10, ratio 0.5 (the paper: rising with sigma)",
                  runtime=lo["runtime"] + hi["runtime"])
    for k, g in sorted(roll.items()):
        res.check("whole_%s" % g["name"], g["whole"], ">=", WHOLE_MIN,
                  "of the particles in the largest cluster", runtime=g["runtime"])

    # figure: packing and core of each key point, with and without
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        pts = sorted(roll.values(), key=lambda g: (g["sigmaFactor"], g["omegaO"], g["ratio"]))
        labels = ["(%g, %g, %gσ0)" % (g["omegaO"] / 1e3, g["ratio"], g["sigmaFactor"]) for g in pts]
        base = [paper_law(g["name"].rsplit("_rolling", 1)[0]) for g in pts]
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4))
        x = range(len(pts))
        ax.bar([i - 0.2 for i in x], [float(b["packing"]) if b else 0 for b in base], 0.4,
               label="the paper's law")
        ax.bar([i + 0.2 for i in x], [g["packing"] for g in pts], 0.4, label="with rolling resistance")
        ax.set_ylabel("hull packing density")
        bx.bar([i - 0.2 for i in x], [float(b["coreRadius"]) / float(b["outerRadius"]) if b else 0
                                      for b in base], 0.4, label="the paper's law")
        bx.bar([i + 0.2 for i in x], [g["coreOverOuter"] for g in pts], 0.4, label="with rolling resistance")
        bx.axhline(CORE_MIN, color="k", lw=0.8, ls="--", label="a porous core")
        bx.set_ylabel("core radius / outer radius")
        for a in (ax, bx):
            a.set_xticks(list(x))
            a.set_xticklabels(labels, rotation=40, ha="right", fontsize=8)
            a.legend(fontsize=8)
            a.grid(alpha=0.3, axis="y")
        ax.set_title("(ω_o [kN/m²], ω_i/ω_o, σ), full size", fontsize=9)
        fig.tight_layout()
        fig.savefig("rolling.png", dpi=110)
        print("wrote rolling.png")
    except ImportError as e:
        res.verdict("rollingFigure", False, "matplotlib missing: %s" % e)
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
