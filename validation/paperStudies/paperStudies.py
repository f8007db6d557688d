#!/usr/bin/env python3
"""Tables, figures and PASS/FAIL targets of the paper's studies (sections
3.1, 3.2 and fig. 10 of Breinlinger et al. 2015) from the granules that
runGranule has run.

    python3 paperStudies.py WORK [--quick]

WORK holds one folder per granule (params, runtime, log.sprayGranuleFoam,
postProcessing/granuleAnalysis/<t>/summary.csv, postProcessing/.../
packingDensity.dat). Writes granules.csv (one row per granule), results.csv
(quantity,value,target,unit,runtime_s), fig5_packingVsRatio.png,
fig6_shellCoreVsRatio.png, fig7_packingVsSigma.png, fig8_shellCoreVsSigma.png,
fig10_packingVsForceRatio.png, packingVsGamma.png, packingHistory.png,
runtime.png in the
current folder and prints one PASS/FAIL line per target; exits 1 on a miss.

--quick (Alltest): the machinery only -- every granule dried, sane values,
the table and the figures written; the sign of the trend with
omega_i/omega_o is an INFO line (not robust on tiny granules, README).
"""
import glob
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../bin"))
import sgLog  # noqa: E402
import sgResults  # noqa: E402  (the validation kit: rows and verdict lines)
import regimeGroups  # noqa: E402  (Gamma, the wet bond against the capillary pull)
from paperStudiesPlots import plots  # noqa: E402

SIGMA0 = 7.07e-3
# Targets (README, "Targets"): the paper's qualitative findings
R2_MIN = 0.7
CORE_MIN = 0.3   # a porous core: its radius at least this share of the outer one
WHOLE_MIN = 0.95  # a whole granule: this share of the injected particles in its largest cluster
WO2 = 150e3      # omega_o of section 3.2


def read_params(c):
    p = {}
    for line in open(os.path.join(c, "params")):
        w = line.split(None, 1)
        if not w:
            continue
        k, v = w[0], (w[1].strip() if len(w) > 1 else "")
        try:
            p[k] = float(v)
        except ValueError:
            p[k] = v
    return p


def latest_summary(c):
    files = glob.glob(os.path.join(c, "postProcessing", "granuleAnalysis", "*", "summary.csv"))
    if not files:
        return None
    f = max(files, key=lambda f: float(os.path.basename(os.path.dirname(f))))
    lines = open(f).read().split("\n")
    keys, vals = lines[0].split(","), lines[1].split(",")
    s = {}
    for k, v in zip(keys, vals):
        try:
            s[k] = float(v)
        except ValueError:
            s[k] = v
    return s


def packing_history(c):
    files = glob.glob(os.path.join(c, "postProcessing", "**", "packingDensity.dat"), recursive=True)
    rows = []
    if files:
        for line in open(files[0]):
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            rows.append((float(v[0]), float(v[2]), float(v[3])))
    return rows


def granule(c):
    p = read_params(c)
    g = dict(p)
    g["dir"] = c
    g["runtime"] = float(open(os.path.join(c, "runtime")).read())
    g["exit"] = int(open(os.path.join(c, "done")).read())
    rows = sgLog.read(os.path.join(c, "log.sprayGranuleFoam"))
    g["cpu"] = max((r["cpu"] for r in rows if "cpu" in r), default=float("nan"))
    g["tEnd"] = rows[-1]["t"] if rows else float("nan")
    g["liquidLeft"] = rows[-1]["V"] / sgLog.initial_volume(rows) if rows else float("nan")
    n = [r["nParcels"] for r in rows if "nParcels" in r]
    g["nParticles"] = n[-1] if n else 0
    # escaped: through the box's walls (patch interaction escape), off the
    # granule; lost: any other way, which no granule may do
    g["nEscaped"] = rows[-1].get("escaped", 0) if rows else 0
    g["nInjected"] = max(n) if n else 0
    g["nLost"] = (max(n) - min(n) - g["nEscaped"]) if n else 0
    s = latest_summary(c)
    nan = float("nan")
    g["packing"] = s["packingDensity"] if s else nan
    # the largest cluster of touching particles: the granule without the
    # particles that came off it (granuleAnalysis -clusterTolerance)
    g["packingCluster"] = s.get("packingDensityCluster", nan) if s else nan
    g["nCluster"] = s.get("nCluster", nan) if s else nan
    g["outerRadius"] = s["outerRadius"] if s else nan
    g["coreRadius"] = s["coreRadius"] if s else nan
    g["shellThickness"] = s["shellThickness"] if s else nan
    g["coreOverOuter"] = g["coreRadius"] / g["outerRadius"] if s else nan
    # l of eq. 19: the granule's diameter, here that of the sphere with the
    # hull's volume (the outer radius is set by the one outermost particle)
    g["l"] = (6 * s["hullVolume"] / math.pi) ** (1 / 3) if s else nan
    g["x"] = g["omegaI"] * g["l"] / g["sigma"]
    # the cluster's hull volume from its density (equal particles)
    g["lCluster"] = ((6 * s["particleVolume"] * g["nCluster"] / s["nParticles"] / g["packingCluster"] / math.pi)
                     ** (1 / 3)) if s and g["packingCluster"] > 0 else nan
    g["xCluster"] = g["omegaI"] * g["lCluster"] / g["sigma"]
    # the regime's wet bond group (tutorials/singleGranule/README.md, regime)
    g["Gamma"] = regimeGroups.wet_bond_ratio(g["youngsModulus"], g["omegaI"], g["sigma"],
                                             0.5 * g["particleDiameter"])
    h = packing_history(c)
    if h:
        tp, pp, vp = max(h, key=lambda r: r[1])
        g["packingPeak"], g["tPeak"] = pp, tp
        g["lPeak"] = (6 * vp / math.pi) ** (1 / 3)
    else:
        g["packingPeak"], g["tPeak"], g["lPeak"] = nan, nan, nan
    g["xPeak"] = g["omegaI"] * g["lPeak"] / g["sigma"]
    # the last write of the cloud function is before the stop: add the end
    if s and (not h or h[-1][0] < g["tEnd"]):
        h.append((g["tEnd"], g["packing"], s["hullVolume"]))
    g["history"] = h
    return g


def linfit(x, y):
    """Least squares y = a x + b; returns a, b, R^2."""
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((xi - mx) ** 2 for xi in x)
    sxy = sum((xi - mx) * (yi - my) for xi, yi in zip(x, y))
    a = sxy / sxx
    b = my - a * mx
    ssr = sum((yi - a * xi - b) ** 2 for xi, yi in zip(x, y))
    sst = sum((yi - my) ** 2 for yi in y)
    return a, b, (1 - ssr / sst) if sst > 0 else float("nan")


def main():
    work = sys.argv[1]
    quick = "--quick" in sys.argv
    gs = [granule(os.path.dirname(f)) for f in sorted(glob.glob(os.path.join(work, "*", "done")))]
    gs.sort(key=lambda g: (g["omegaO"], g["sigmaFactor"], g["ratio"], g["seed"]))
    for g in gs:
        g.setdefault("variant", "")
        if not isinstance(g["variant"], str):
            g["variant"] = "%g" % g["variant"]
    main_gs = [g for g in gs if g["seed"] == 1 and not g["variant"]]
    if not gs:
        sgResults.Results(None).verdict("paperStudies", False, "no granule in %s" % work)
        return 1

    # --- per-granule table
    cols = ["name", "size", "omegaO", "ratio", "omegaI", "sigma", "sigmaFactor", "seed",
            "packing", "packingCluster", "nCluster", "packingPeak", "tPeak", "outerRadius", "coreRadius", "shellThickness",
            "l", "x", "lPeak", "xPeak", "Gamma", "nParticles", "nEscaped", "nLost", "liquidLeft", "tEnd", "runtime", "cpu", "exit"]
    with open("granules.csv", "w") as f:
        f.write(",".join(cols) + "\n")
        for g in gs:
            f.write(",".join(("%.6g" % g[k]) if isinstance(g[k], float) else str(g[k]) for k in cols) + "\n")

    # every row and line through the validation kit
    res = sgResults.Results("results.csv", value="%.6g", target="%.10g", runtime="%.1f")

    def target(q, v, t, op, unit, rt, info="", invalid=""):
        """A PASS/FAIL line and a row with its target; info (its reason): an
        INFO line and a row without a target (a check that is not robust
        here); invalid: why the value cannot count (then FAIL whatever it is)"""
        text = "%.4g %s (target %s %g)%s" % (v, unit, op, t, ", not valid: " + invalid if invalid else "")
        if info:
            res.info(q, v, text, info, unit, rt)
        else:
            ok = sgResults.passes(v, op, t) and not invalid
            res.verdict(q, ok, text, v, t, unit, rt)

    for g in gs:
        for q, k, u in (("packing", "packing", "-"), ("packingCluster", "packingCluster", "-"),
                        ("packingPeak", "packingPeak", "-"),
                        ("shellThickness", "shellThickness", "m"), ("coreRadius", "coreRadius", "m"),
                        ("outerRadius", "outerRadius", "m")):
            res.row("%s_%s" % (q, g["name"]), g[k], "", u, g["runtime"])

    rt = lambda gg: sum(g["runtime"] for g in gg)

    # sanity (both modes): every granule dried and kept its particles; its
    # packing density is physical (not a granule spread over the box)
    worst = max(gs, key=lambda g: abs(g["exit"]))
    target("solverExitCodeMax", abs(worst["exit"]), 0.5, "<", "(%s)" % worst["name"], rt(gs))
    worst = max(gs, key=lambda g: g["liquidLeft"])
    target("liquidLeftMax", worst["liquidLeft"], 0.021, "<", "of V0 (%s)" % worst["name"], rt(gs))
    worst = max(gs, key=lambda g: g["nLost"])
    target("particlesLostMax", worst["nLost"], 0.5, "<", "parcels (%s)" % worst["name"], rt(gs))
    worst = max(gs, key=lambda g: g["packing"])
    target("packingMax", worst["packing"], 0.74, "<", "(%s)" % worst["name"], rt(gs))
    for g in gs:
        target("packingAbove0.1_" + g["name"], g["packing"], 0.1, ">", "-", g["runtime"])

    sel = lambda wo, sf: sorted((g for g in main_gs if abs(g["omegaO"] - wo) < 1
                                 and abs(g["sigmaFactor"] - sf) < 1e-3), key=lambda g: g["ratio"])
    omegaOs = sorted({g["omegaO"] for g in main_gs})
    ratios = sorted({g["ratio"] for g in main_gs})
    sfs = sorted({g["sigmaFactor"] for g in main_gs})

    # the run-to-run scatter: a granule packed from another seed against seed 1
    scatter = {"packing": 0.0, "packingPeak": 0.0, "packingCluster": 0.0}
    for g in gs:
        if g["seed"] == 1 or g["variant"]:
            continue
        for m in main_gs:
            if m["name"] == g["name"].rsplit("_seed", 1)[0]:
                for key in scatter:
                    scatter[key] = max(scatter[key], abs(g[key] - m[key]))

    def trends(key, info):
        """The paper's findings on the density 'key' ('packing': the dry
        granule, targets; 'packingPeak': the densest state while drying, and
        'packingCluster': the dry granule's largest cluster of touching
        particles, INFO lines and rows without a target)"""
        sfx = {"packing": "", "packingPeak": "_peak", "packingCluster": "_cluster"}[key]
        # --- section 3.1: packing falls with omega_i/omega_o for each omega_o
        for wo in omegaOs:
            gg = sel(wo, 1.0)
            if len(gg) >= 2:
                a, b, r2 = linfit([g["ratio"] for g in gg], [g[key] for g in gg])
                # falling by more than twice the seed scatter over the ratios
                margin = -2*scatter[key]/max(max(g["ratio"] for g in gg) - min(g["ratio"] for g in gg), 1e-12)
                target("slopePackingVsRatio_wo%g%s" % (wo / 1e3, sfx), a, margin, "<",
                       "per unit ratio (target: 2 seed scatters %.3g over the ratios)" % (2*scatter[key]), rt(gg),
                       info=info or ("not robust on granules this small (README, Quick test)"
                                     if quick else ""))
                res.row("slopePackingVsRatio_wo%g_R2%s" % (wo / 1e3, sfx), r2, "", "-", rt(gg))
        if quick:
            return None
        if len(omegaOs) >= 2:
            lo, hi = sel(omegaOs[0], 1.0), sel(omegaOs[-1], 1.0)
            if lo and hi:
                d = sum(g[key] for g in lo) / len(lo) - sum(g[key] for g in hi) / len(hi)
                target("packingMean_wo%g_minus_wo%g%s" % (omegaOs[0] / 1e3, omegaOs[-1] / 1e3, sfx), d, 0, ">",
                       "-", rt(lo + hi), info=info)

        # --- section 3.2: packing rises with sigma for each ratio; the spread
        spreads = {}
        for r in ratios:
            gg = sorted((g for g in main_gs if abs(g["omegaO"] - WO2) < 1 and abs(g["ratio"] - r) < 1e-9),
                        key=lambda g: g["sigmaFactor"])
            if len(gg) >= 2:
                a, b, r2 = linfit([math.log10(g["sigmaFactor"]) for g in gg], [g[key] for g in gg])
                target("slopePackingVsLog10Sigma_r%g%s" % (r, sfx), a, 0, ">", "per decade", rt(gg), info=info)
        for sf in sfs:
            gg = sel(WO2, sf)
            if len(gg) >= 2:
                ph = [g[key] for g in gg]
                spreads[sf] = (max(ph) - min(ph), (max(ph) - min(ph)) / (sum(ph) / len(ph)), rt(gg))
                res.row("spreadAcrossRatios_s%g%s" % (sf, sfx), spreads[sf][0], "", "packing density",
                             spreads[sf][2])
                res.row("spreadAcrossRatiosRelative_s%g%s" % (sf, sfx), spreads[sf][1], "", "-",
                             spreads[sf][2])
        if 1.0 in spreads and 10.0 in spreads:
            # a granule spread over the box has a tiny density whatever its
            # cohesion: a small spread among such granules is no finding
            broken = [g["name"] for g in sel(WO2, 1.0) + sel(WO2, 10.0) if g[key] < 0.1]
            target("spread10sigma0_over_spreadSigma0%s" % sfx, spreads[10.0][0] / max(spreads[1.0][0], 1e-12),
                   1, "<", "-", spreads[10.0][2] + spreads[1.0][2], info=info,
                   invalid=("%d of the granules have packing < 0.1 (%s)" % (len(broken), " ".join(broken)))
                   if broken else "")

        # --- fig. 10: packing against omega_i l / sigma, f = a log(x) + b;
        # omega_i = 0 (x = 0) has no logarithm: left out of the fit
        xk = {"packing": "x", "packingPeak": "xPeak", "packingCluster": "xCluster"}[key]
        pos = [g for g in main_gs if g[xk] > 0]
        if len(pos) < 3:
            return None
        a, b, r2 = linfit([math.log(g[xk]) for g in pos], [g[key] for g in pos])
        res.row("logFit_a%s" % sfx, a, "", "per e-fold", rt(main_gs))
        res.row("logFit_b%s" % sfx, b, "", "-", rt(main_gs))
        res.row("logFit_nPoints%s" % sfx, len(pos), "", "granules with omega_i > 0", rt(main_gs))
        target("logFitSlope_a%s" % sfx, a, 0, "<", "per e-fold", rt(main_gs), info=info)
        target("logFitR2%s" % sfx, r2, R2_MIN, ">", "(paper 0.91)", rt(main_gs), info=info)
        res.row("logFitR2_minus_paper0.91%s" % sfx, r2 - 0.91, "", "-", rt(main_gs))
        # sensitivity: l = the initial drop diameter instead of the granule's
        a2, b2, r22 = linfit([math.log(g["omegaI"] * g["dropDiameter"] / g["sigma"]) for g in pos],
                             [g[key] for g in pos])
        res.row("logFitR2_lDrop%s" % sfx, r22, "", "-", rt(main_gs))
        return (a, b, r2)

    # --- issue 14's morphology targets at omega_o = 150, sigma0 (the paper's
    # size; on the test granule reported only)
    small = "the paper's morphology is a target at its size, not on the test granule" if quick else ""
    g150 = {g["ratio"]: g for g in sel(WO2, 1.0)}
    if 0.0 in g150 and 1.0 in g150:
        g0, g1 = g150[0.0], g150[1.0]
        target("coreOverOuter_wo150_r0", g0["coreOverOuter"], CORE_MIN, "<",
               "core radius / outer radius (no porous core)", g0["runtime"], info=small)
        target("coreOverOuter_wo150_r1", g1["coreOverOuter"], CORE_MIN, ">=",
               "core radius / outer radius (a porous core)", g1["runtime"], info=small)
        target("packing_r0_minus_r1_wo150", g0["packing"] - g1["packing"], 0, ">",
               "packing density, ratio 0 - ratio 1 (the dense granule the denser)",
               g0["runtime"] + g1["runtime"], info=small)
    worst = min(main_gs, key=lambda g: g["nCluster"] / max(g["nInjected"], 1))
    target("largestClusterFractionMin", worst["nCluster"] / max(worst["nInjected"], 1), WHOLE_MIN, ">=",
           "of the injected particles in the largest cluster when dry (%s, %d escaped through the box)"
           % (worst["name"], worst["nEscaped"]), rt(main_gs), info=small)
    # omega_o matters less than omega_i: the spread over omega_o at omega_i
    # = 0 (ratio 0: the same wet network) against the spread over omega_i
    # at omega_o = 150
    r0 = [g for g in main_gs if g["ratio"] == 0 and abs(g["sigmaFactor"] - 1) < 1e-3]
    wi = sel(WO2, 1.0)
    if len(r0) >= 2 and len(wi) >= 2:
        sO = max(g["packing"] for g in r0) - min(g["packing"] for g in r0)
        sI = max(g["packing"] for g in wi) - min(g["packing"] for g in wi)
        target("spreadOverOmegaO_minus_spreadOverOmegaI", sO - sI, 0, "<",
               "packing spread over omega_o at omega_i = 0 (%.3g) - over omega_i at omega_o = 150 (%.3g)"
               % (sO, sI), rt(r0 + wi))
    # cohesionArea maximum (a documented model extension) at the key points
    for g in gs:
        if g["variant"] != "maximum":
            continue
        base = g["name"].rsplit("_maximum", 1)[0]
        for m in main_gs:
            if m["name"] == base:
                res.info("maximumArea_%s" % base, g["packing"],
                         "packing %.4g (cluster %d of %d, core/outer %.2f) with cohesionArea maximum, "
                         "%.4g (cluster %d, core/outer %.2f) with current"
                         % (g["packing"], g["nCluster"], g["nInjected"],
                            g["coreOverOuter"], m["packing"], m["nCluster"], m["coreOverOuter"]),
                         "a model extension reported beside the paper's law (issue 14, item 4)",
                         "-", g["runtime"])

    # --- packing and core against ln Gamma (issue 14, item 3): the regime
    # group of the wet network's strength, reported beside fig. 10's x
    if not quick:
        why = "the regime's wet bond group, reported (issue 14, item 3); the paper's law is fig. 10's"
        pos = [g for g in main_gs if g["Gamma"] > 0]
        if len(pos) >= 3:
            a, b, r2 = linfit([math.log(g["Gamma"]) for g in pos], [g["packing"] for g in pos])
            res.info("gammaFit_a", a, "%.4g per e-fold of Gamma (%d granules with omega_i > 0)" % (a, len(pos)),
                     why, "per e-fold", rt(pos))
            res.info("gammaFit_R2", r2, "%.4g" % r2, why, "-", rt(pos))
        # a core needs a shell: only granules that stayed whole (a broken
        # heap's profile can read as a core)
        whole = [g for g in main_gs if g["nCluster"] >= WHOLE_MIN * max(g["nInjected"], 1)]
        cored = [g for g in whole if g["coreOverOuter"] >= CORE_MIN]
        dense = [g for g in whole if g["coreOverOuter"] < CORE_MIN and g["Gamma"] > 0]
        if cored:
            lo = min(cored, key=lambda g: g["Gamma"])
            res.info("porousCoreGammaMin", lo["Gamma"], "%.3g: the weakest wet bond with a porous core (%s; %d of the "
                     "%d whole granules have one, %d granules not whole)"
                     % (lo["Gamma"], lo["name"], len(cored), len(whole), len(main_gs) - len(whole)), why, "-",
                     rt(cored))
        if dense:
            hi = max(dense, key=lambda g: g["Gamma"])
            res.info("noCoreGammaMax", hi["Gamma"], "%.3g: the strongest wet bond without a porous core (%s)"
                     % (hi["Gamma"], hi["name"]), why, "-", rt(dense))

    fit = trends("packing", "")
    fitPeak = trends("packingPeak", "the densest state while drying: reported, the paper's "
                     "targets are on the dry granule")
    trends("packingCluster", "the dry granule's largest cluster: reported, the paper's "
           "targets are on the hull of all particles")
    # run-to-run scatter: a granule packed from another seed against seed 1
    for g in gs:
        if g["seed"] == 1 or g["variant"]:
            continue
        for m in main_gs:
            if m["name"] == g["name"].rsplit("_seed", 1)[0]:
                for key, sfx in (("packing", ""), ("packingPeak", "_peak")):
                    d = abs(g[key] - m[key])
                    res.info("seedScatter_%s%s" % (g["name"], sfx), d,
                             "%.4g (seed %d %.4g, seed 1 %.4g)" % (d, g["seed"], g[key], m[key]),
                             "the run-to-run scatter of one granule: the scale of the trends",
                             "|packing(seed %d) - packing(seed 1)|" % g["seed"], g["runtime"] + m["runtime"])
    res.row("totalRuntime", rt(gs), "", "s (wall, sum over granules)", rt(gs))


    plots(main_gs, omegaOs, ratios, sfs, fit, fitPeak, CORE_MIN)
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
