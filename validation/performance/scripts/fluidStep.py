#!/usr/bin/env python3
"""The fluid step's cost under different solver settings, side by side.

On the mesh of tutorials/singleGranule (30^3 cells, the 500 um drop), by
default with the cloud inactive (solution { active false; }: the evaporating
drop without particles), each variant of the settings runs
the same number of fluid steps. A round runs the reference before and after
every variant (R A R B R ...), and a variant's ratio is its cost over the mean
of the two reference runs around it, so a change of the machine's load
cancels; --reps rounds, the median ratio is reported with its spread.

The cost of a step is CPU time, from the solver's own ExecutionTime (user +
system CPU of the process, OpenFOAM's cpuTime): (ExecutionTime after the last
step - after step --skip)/(steps - skip), so the start-up and the first steps
are not counted. With --cloud the particles are in: the cloud's own CPU time
(the solver prints 'Cloud wall time ..., CPU time ...' every step) is taken
out, the rest is the fluid's.

Variants (VARIANTS below): 'old' is the tutorial's fvSolution and time-step
settings before issue 16 (written out here, so 'old' stays the same whatever
the tutorial says now); 'tutorial' takes the tutorial's files as they are;
'interFoam' is Debian's stock interFoam on the same case with the old
settings (interFoamTutorial: with the tutorial's); every other variant is
'old' with the changes it lists.

    fluidStep.py --out DIR [--variants old,tutorial,interFoam] [--reference old]
                 [--reps 3] [--steps 30] [--skip 5] [--cloud] [--csv FILE]
    fluidStep.py --list        the variants and what each changes

Prints, per variant: median CPU ms per fluid step, median ratio to the
reference, the spread of the ratio over the rounds, the time step and the
number of steps run. The runs start at the variant's own largest time step
(deltaT = its limit), so they do not ramp up.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
TUTORIAL = os.path.join(ROOT, "tutorials", "singleGranule")

FVS = "system/fvSolution"
CD = "system/controlDict"

# The settings of tutorials/singleGranule before issue 16 (written out):
# fvSolution's entries (rendered by fvSolution() below) and controlDict's
OLD = {
    "nAlphaCorr": "1", "nAlphaSubCycles": "1", "cAlpha": "1", "MULESCorr": "no", "nLimiterIter": "3",
    "pcorr": "solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0;",
    "p_rgh": "solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0.01;",
    "p_rghFinal": "solver PCG; preconditioner DIC; tolerance 1e-8; relTol 0;",
    "U": "solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0;",
    "UFinal": None,   # None: as U
    "momentumPredictor": "yes", "nOuterCorrectors": "1", "nCorrectors": "3",
    CD: {"maxCapillaryCo": "1", "maxDeltaT": "2e-5", "maxCo": "0.25", "maxAlphaCo": "0.25"},
}

FVSOLUTION = """FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }
solvers
{
    "alpha.water.*"
    {
        nAlphaCorr %(nAlphaCorr)s; nAlphaSubCycles %(nAlphaSubCycles)s; cAlpha %(cAlpha)s;
        MULESCorr %(MULESCorr)s; nLimiterIter %(nLimiterIter)s;
    }
    "pcorr.*" { %(pcorr)s }
    p_rgh { %(p_rgh)s }
    p_rghFinal { %(p_rghFinal)s }
    U { %(U)s }
    UFinal { %(UFinal)s }
}
PIMPLE
{
    momentumPredictor %(momentumPredictor)s; nOuterCorrectors %(nOuterCorrectors)s;
    nCorrectors %(nCorrectors)s; nNonOrthogonalCorrectors 0;
    pRefPoint (0.05e-3 0.05e-3 0.05e-3); pRefValue 0;
}
relaxationFactors { equations { ".*" 1; } }
"""


def fvSolution(settings):
    s = dict(settings)
    s["UFinal"] = s["UFinal"] or s["U"]
    return FVSOLUTION % s


GAMG = "solver GAMG; smoother DIC; tolerance %s; relTol %s;"
PCG = "solver PCG; preconditioner DIC; tolerance %s; relTol %s;"


def pRgh(kind, tol, relTol, finalTol=None, finalRelTol="0"):
    return {"p_rgh": kind % (tol, relTol), "p_rghFinal": kind % (finalTol or tol, finalRelTol)}


def with_(*changes):
    """OLD with the changes (dicts) applied."""
    s = dict(OLD)
    s[CD] = dict(OLD[CD])
    for c in changes:
        for k, v in c.items():
            if k == CD:
                s[CD].update(v)
            else:
                s[k] = v
    return s


SMOOTH = "solver smoothSolver; smoother symGaussSeidel; tolerance %s; relTol %s;"
# name: (application, settings (None: the tutorial's files), what)
VARIANTS = {
    "old": ("sprayGranuleFoam", OLD, "the settings before issue 16, the allocator's defaults (as then)"),
    "tutorial": ("sprayGranuleFoam", None, "the tutorial's files as they are"),
    "tutorialOldStep": ("sprayGranuleFoam", "oldStep",
                        "the tutorial's files with the old time step (maxCapillaryCo 1, maxDeltaT 2e-5)"),
    "interFoam": ("interFoam", OLD, "Debian's interFoam, the old settings"),
    "interFoamTutorial": ("interFoam", None, "Debian's interFoam, the tutorial's settings"),
    # pressure
    "pGAMG": ("sprayGranuleFoam", with_(pRgh(GAMG, "1e-8", "0.01"), {"pcorr": GAMG % ("1e-8", "0")}),
              "GAMG for p_rgh and pcorr"),
    "pTol1e-7": ("sprayGranuleFoam", with_(pRgh(PCG, "1e-7", "0.01")), "p_rgh tolerance 1e-7"),
    "pTol1e-6": ("sprayGranuleFoam", with_(pRgh(PCG, "1e-6", "0.01")), "p_rgh tolerance 1e-6"),
    "pGAMGTol1e-7": ("sprayGranuleFoam", with_(pRgh(GAMG, "1e-7", "0.01")), "GAMG, tolerance 1e-7"),
    "pRelTol0.05": ("sprayGranuleFoam", with_(pRgh(PCG, "1e-8", "0.05")), "p_rgh relTol 0.05"),
    "pFinalRelTol0.01": ("sprayGranuleFoam", with_(pRgh(PCG, "1e-8", "0.01", None, "0.01")),
                         "final p_rgh relTol 0.01 (not 0)"),
    # PISO
    "nCorr2": ("sprayGranuleFoam", with_({"nCorrectors": "2"}), "nCorrectors 2"),
    "noPredictor": ("sprayGranuleFoam", with_({"momentumPredictor": "no"}), "momentumPredictor no"),
    "noPredictorNCorr2": ("sprayGranuleFoam", with_({"momentumPredictor": "no", "nCorrectors": "2"}),
                          "momentumPredictor no, nCorrectors 2"),
    # momentum
    "uTol1e-6": ("sprayGranuleFoam", with_({"U": SMOOTH % ("1e-6", "0")}), "U tolerance 1e-6"),
    "uRelTol0.01": ("sprayGranuleFoam", with_({"U": SMOOTH % ("1e-8", "0.01")}), "U relTol 0.01"),
    "uRelTol0.1": ("sprayGranuleFoam", with_({"U": SMOOTH % ("1e-8", "0.1")}), "U relTol 0.1"),
    "uPBiCGStabRelTol0.01": ("sprayGranuleFoam",
                             with_({"U": "solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 0.01;"}),
                             "U PBiCGStab+DILU relTol 0.01"),
    "uRelTol0.001": ("sprayGranuleFoam", with_({"U": SMOOTH % ("1e-8", "0.001")}), "U relTol 0.001"),
    "uGAMG": ("sprayGranuleFoam", with_({"U": "solver GAMG; smoother symGaussSeidel; tolerance 1e-8; relTol 0;"}),
              "U GAMG+symGaussSeidel"),
    "uPBiCGStab": ("sprayGranuleFoam",
                   with_({"U": "solver PBiCGStab; preconditioner DILU; tolerance 1e-8; relTol 0;"}),
                   "U PBiCGStab+DILU"),
    # alpha
    "alphaCorr2": ("sprayGranuleFoam", with_({"nAlphaCorr": "2"}), "nAlphaCorr 2"),
    "alphaSub2": ("sprayGranuleFoam", with_({"nAlphaSubCycles": "2"}), "nAlphaSubCycles 2"),
    "alphaLimiter1": ("sprayGranuleFoam", with_({"nLimiterIter": "1"}), "nLimiterIter 1"),
}
# The solver keeps freed memory for reuse (src/sprayGranule/include/
# heapSettings.H) since 2026-12-24; before, it ran with glibc's defaults
MALLOC_DEFAULTS = {"SPRAYGRANULE_MALLOC_DEFAULTS": "1"}
VARIANT_ENV = {"old": MALLOC_DEFAULTS}
VARIANTS["oldHeapKept"] = ("sprayGranuleFoam", OLD, "the settings before issue 16, freed memory kept (the solver now)")
VARIANTS["tutorialOldStepMallocDefaults"] = (
    "sprayGranuleFoam", "oldStep", "tutorialOldStep with the allocator's defaults")
VARIANT_ENV["tutorialOldStepMallocDefaults"] = MALLOC_DEFAULTS
for co in ("2", "4", "8"):
    VARIANTS["capCo" + co] = ("sprayGranuleFoam",
                              with_({CD: {"maxCapillaryCo": co, "maxDeltaT": "%g" % (2e-5 * float(co))}}),
                              "maxCapillaryCo %s, maxDeltaT %g" % (co, 2e-5 * float(co)))


def combine(name, *parts):
    """A variant of several others' changes (all derived from OLD)."""
    settings = with_()
    for p in parts:
        s = VARIANTS[p][1]
        for k, v in s.items():
            if k == CD:
                settings[CD].update({kk: vv for kk, vv in v.items() if vv != OLD[CD][kk]})
            elif v != OLD[k]:
                settings[k] = v
    VARIANTS[name] = ("sprayGranuleFoam", settings, " + ".join(VARIANTS[p][2] for p in parts))

combine("noPredictorNCorr2pTol1e-7", "noPredictorNCorr2", "pTol1e-7")
combine("uRelTol0.01pTol1e-7", "uRelTol0.01", "pTol1e-7")
combine("nCorr2uRelTol0.01", "nCorr2", "uRelTol0.01")
combine("uPBiCGStabPTol1e-7", "uPBiCGStab", "pTol1e-7")
combine("uRelTol0.001pTol1e-7", "uRelTol0.001", "pTol1e-7")
combine("uPBiCGStabPTol1e-6", "uPBiCGStab", "pTol1e-6")
combine("uPBiCGStabPTol1e-7Limiter1", "uPBiCGStab", "pTol1e-7", "alphaLimiter1")


def foamSet(case, f, entry, value):
    subprocess.run(["foamDictionary", "-entry", entry, "-set", value, os.path.join(case, f)],
                   check=True, stdout=subprocess.DEVNULL)


def foamGet(case, f, entry):
    r = subprocess.run(["foamDictionary", "-entry", entry, "-value", os.path.join(case, f)],
                       capture_output=True, text=True)
    return r.stdout.strip() if r.returncode == 0 else None


def run(cmd, cwd, log, extraEnv=None):
    cwd = os.path.abspath(cwd)
    env = dict(os.environ, PWD=cwd)   # OpenFOAM takes the case from $PWD
    env.update(extraEnv or {})
    with open(os.path.join(cwd, log), "w") as out:
        return subprocess.run(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT).returncode


def prepare(out, cloud):
    """The base case: the tutorial with its mesh, 0/ and (with cloud) packing."""
    base = os.path.join(out, "base")
    if os.path.isfile(os.path.join(base, "prepared")):
        return base
    shutil.rmtree(base, ignore_errors=True)
    ignore = shutil.ignore_patterns("processor*", "log.*", "[1-9]*", "0.[0-9]*", "postProcessing",
                                    "*.png", "polyMesh", "0")
    shutil.copytree(TUTORIAL, base, ignore=ignore)
    shutil.copytree(os.path.join(base, "0.orig"), os.path.join(base, "0"))
    for cmd in (["blockMesh"], ["setAlphaField"]):
        if run(cmd, base, "log." + cmd[0]):
            raise SystemExit("fluidStep.py: %s failed in %s" % (cmd[0], base))
    # the solver checks the positions file also for an inactive cloud
    if True:
        if run(["granulePack", "-radius", "250e-6", "-centre", "(5e-4 5e-4 5e-4)",
                "-diameter", "20e-6", "-fraction", "0.3", "-seed", "1"], base, "log.granulePack"):
            raise SystemExit("fluidStep.py: granulePack failed in " + base)
    if not cloud:
        foamSet(base, "constant/kinematicCloudProperties", "solution.active", "false")
    open(os.path.join(base, "prepared"), "w").close()
    return base


def capillaryDeltaT(case):
    """Brackbill's limit x maxCapillaryCo on the case's uniform mesh (createTimeStepLimits.H)."""
    import math
    tp = os.path.join(case, "constant/transportProperties")
    rho1 = float(foamGet(case, "constant/transportProperties", "water.rho"))
    rho2 = float(foamGet(case, "constant/transportProperties", "air.rho"))
    sigma = float(foamGet(case, "constant/transportProperties", "sigma"))
    bm = open(os.path.join(case, "system/blockMeshDict")).read()
    scale = float(re.search(r"^scale\s+([^;]+);", bm, re.M).group(1))
    n = float(re.search(r"^N\s+([^;]+);", bm, re.M).group(1))
    dx = scale / n
    co = float(foamGet(case, CD, "maxCapillaryCo") or 1)
    del tp
    return co * math.sqrt((rho1 + rho2) * dx ** 3 / (4 * math.pi * sigma))


def makeVariant(out, base, name, steps):
    app, settings, _ = VARIANTS[name]
    c = os.path.join(out, name)
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(base, c, symlinks=True)
    if settings == "oldStep":
        for e in ("maxCapillaryCo", "maxDeltaT"):
            foamSet(c, CD, e, OLD[CD][e])
    elif settings is not None:
        open(os.path.join(c, FVS), "w").write(fvSolution(settings))
        for e, v in settings[CD].items():
            foamSet(c, CD, e, v)
    dt = min(float(foamGet(c, CD, "maxDeltaT")), capillaryDeltaT(c))
    # start at the step's limit (no ramp) and stop after 'steps' steps
    foamSet(c, CD, "application", app)
    foamSet(c, CD, "deltaT", "%.10g" % dt)
    foamSet(c, CD, "endTime", "%.10g" % (dt * (steps + 0.5)))
    foamSet(c, CD, "writeInterval", "1")
    foamSet(c, CD, "stopAtLiquidFraction", "0")
    if app == "interFoam":
        # stock interFoam has no capillary limit: fixed steps of the same size
        foamSet(c, CD, "adjustTimeStep", "no")
    return c, app, dt


def measure(case, app, skip, extraEnv=None):
    """CPU seconds per step after 'skip' steps (fluid only: minus the cloud's)."""
    for d in os.listdir(case):
        if re.match(r"^[0-9.e+-]+$", d) and d != "0":
            shutil.rmtree(os.path.join(case, d))
    rc = run(["nice", "-n", "5", app], case, "log.run", extraEnv)
    exe, cloud, dts, cos = [], [], [], []
    lastCloud = 0.0
    for line in open(os.path.join(case, "log.run")):
        m = re.match(r"^ExecutionTime = ([0-9.eE+-]+) s", line)
        if m:
            exe.append(float(m.group(1)))
            cloud.append(lastCloud)
            continue
        m = re.match(r"^Cloud wall time \S+ s, CPU time ([0-9.eE+-]+) s", line)
        if m:
            lastCloud = float(m.group(1))
            continue
        m = re.match(r"^deltaT = ([0-9.eE+-]+)", line)
        if m:
            dts.append(float(m.group(1)))
        m = re.match(r"^Courant Number mean: \S+ max: ([0-9.eE+-]+)", line)
        if m:
            cos.append(float(m.group(1)))
    n = len(exe)
    if rc or n <= skip + 1:
        return {"rc": rc, "steps": n}
    total = (exe[-1] - exe[skip - 1]) / (n - skip)
    cloudPart = (cloud[-1] - cloud[skip - 1]) / (n - skip)
    return {"rc": rc, "steps": n, "step": total, "fluid": total - cloudPart,
            "dt": statistics.median(dts) if dts else float("nan"),
            "maxCo": max(cos) if cos else float("nan")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "validation", "performance", "run", "fluidStep"))
    ap.add_argument("--variants", default="old,tutorial,interFoam")
    ap.add_argument("--reference", default="old")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--skip", type=int, default=5)
    ap.add_argument("--cloud", action="store_true", help="with the particles (default: inactive cloud)")
    ap.add_argument("--csv", help="write variant,rep,cpu_ms_per_step,fluid_ms_per_step,dt,steps")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--results", help="append the benchmark's rows (fluid step new/old with its target "
                    "--target, new/interFoam) to this results.csv and print their PASS/FAIL/INFO lines")
    ap.add_argument("--new", default="tutorialOldStep",
                    help="with --results: the variant that is 'new' (per step, at the old time step)")
    ap.add_argument("--newOwnStep", default="tutorial",
                    help="with --results: 'new' with its own time step (cost per simulated time)")
    ap.add_argument("--target", type=float, help="with --results: new/old at most this (none: an INFO row)")
    ap.add_argument("--prefix", default="fluidStep", help="with --results: the rows' name prefix")
    a = ap.parse_args()
    if a.list:
        for k, v in VARIANTS.items():
            print("%-24s %-16s %s" % (k, v[0], v[2]))
        return 0
    names = a.variants.split(",")
    if a.reference not in names:
        names.insert(0, a.reference)
    for n in names:
        if n not in VARIANTS:
            raise SystemExit("fluidStep.py: unknown variant %s (--list)" % n)
    out = os.path.abspath(a.out + ("_cloud" if a.cloud else ""))
    os.makedirs(out, exist_ok=True)
    base = prepare(out, a.cloud)
    cases = {n: makeVariant(out, base, n, a.steps) for n in names}
    # each round: ref v1 ref v2 ref ... ref; a variant's ratio is taken
    # against the mean of the reference runs just before and after it
    res = {n: [] for n in names}
    ratios = {n: [] for n in names}
    others = [n for n in names if n != a.reference]

    def one(rep, n):
        c, app, dt = cases[n]
        r = measure(c, app, a.skip, VARIANT_ENV.get(n))
        print("round %d %-24s %s" % (rep + 1, n, "rc %d, %d steps" % (r["rc"], r["steps"])
                                      if "step" not in r else
                                      "%.1f ms/step (fluid %.1f), dt %.3g, max Co %.3g"
                                      % (1e3 * r["step"], 1e3 * r["fluid"], r["dt"], r["maxCo"])),
              flush=True)
        return r

    key = "fluid"
    for rep in range(a.reps):
        before = one(rep, a.reference)
        res[a.reference].append(before)
        ratios[a.reference].append(1.0)
        for n in others:
            r = one(rep, n)
            after = one(rep, a.reference)
            res[n].append(r)
            res[a.reference].append(after)
            ratios[a.reference].append(1.0)
            if "step" in r and "step" in before and "step" in after:
                ratios[n].append(r[key] / (0.5 * (before[key] + after[key])))
            before = after
    print("\n%-24s %10s %10s %22s %10s %7s" % ("variant", "ms/step", "ratio", "ratio min..max", "dt [s]", "steps"))
    summary = {}
    for n in names:
        ok = [r for r in res[n] if "step" in r]
        if len(ok) < len(res[n]) or not ok:
            print("%-24s failed: %s" % (n, res[n]))
            summary[n] = None
            continue
        rs = ratios[n]
        summary[n] = {"ms": 1e3 * statistics.median(r[key] for r in ok),
                      "ratio": statistics.median(rs) if rs else float("nan"),
                      "min": min(rs, default=float("nan")), "max": max(rs, default=float("nan")), "dt": ok[0]["dt"], "steps": ok[0]["steps"]}
        s = summary[n]
        print("%-24s %10.1f %10.3f %10.3f..%-10.3f %10.3g %7d" % (n, s["ms"], s["ratio"], s["min"], s["max"],
                                                                   s["dt"], s["steps"]))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("variant,rep,cpu_ms_per_step,fluid_ms_per_step,dt,steps\n")
            for n in names:
                for i, r in enumerate(res[n]):
                    if "step" in r:
                        f.write("%s,%d,%.4g,%.4g,%.4g,%d\n" % (n, i + 1, 1e3 * r["step"], 1e3 * r["fluid"],
                                                             r["dt"], r["steps"]))
    status = 0 if all(summary.values()) else 1
    if a.results:
        status |= results(a, summary)
    return status


def results(a, summary):
    """The benchmark's rows: the fluid step new/old at the old time step (target), the
    fluid's cost per simulated time with the new time step (new/old), new/interFoam and
    old/interFoam at the old step (INFO)."""
    import time
    runtime = "%.0f" % (time.time() - START)
    new, old, ref = summary.get(a.new), summary.get(a.reference), summary.get("interFoam")
    own = summary.get(a.newOwnStep) if a.newOwnStep else None
    if a.newOwnStep and own is None:
        print("INFO %s_perSimulatedTime_new_over_old: not measured (%s not among the variants)"
              % (a.prefix, a.newOwnStep))
    rows, status = [], 0
    what = "median over %d rounds of CPU per fluid step (ExecutionTime), each against the mean of the " \
        "%s runs just before and after it; %d steps after %d, %s" % (
            a.reps, a.reference, a.steps - a.skip, a.skip,
            "with the cloud: the fluid's part" if a.cloud else "cloud inactive")
    target = "" if a.target is None else "<=%g" % a.target
    if new is None or old is None:
        print("FAIL %s_new_over_old: a run failed (see %s)" % (a.prefix, a.out))
        rows.append(("%s_new_over_old" % a.prefix, "nan", target, "-"))
        status = 1
    else:
        ok = a.target is None or new["ratio"] <= a.target
        status |= not ok
        print("%s %s_new_over_old: ratio = %.3f (rounds %.3f..%.3f; %.1f against %.1f ms at dt %.3g s), %s %s"
              % ("INFO" if a.target is None else "PASS" if ok else "FAIL", a.prefix, new["ratio"],
                 new["min"], new["max"], new["ms"], old["ms"], new["dt"], what,
                 "(a figure, no target)" if a.target is None else "(tolerance %g)" % a.target))
        rows.append(("%s_new_over_old" % a.prefix, "%.4g" % new["ratio"], target, "-"))
        rows.append(("%s_new_ms" % a.prefix, "%.4g" % new["ms"], "", "ms"))
        rows.append(("%s_old_ms" % a.prefix, "%.4g" % old["ms"], "", "ms"))
    if own is not None and old is not None:
        perTime = own["ratio"] * old["dt"] / own["dt"]
        print("INFO %s_perSimulatedTime_new_over_old: ratio = %.3f (the new time step %.3g s against %.3g s: "
              "%.3f per step) (a figure, no target: with the particles the Courant limit holds the step near "
              "the old one)" % (a.prefix, perTime, own["dt"], old["dt"], own["ratio"]))
        rows.append(("%s_perSimulatedTime_new_over_old" % a.prefix, "%.4g" % perTime, "", "-"))
        rows.append(("%s_newOwnStep_over_old" % a.prefix, "%.4g" % own["ratio"], "", "-"))
    if ref is not None and new is not None:
        r = new["ratio"] / ref["ratio"]
        print("INFO %s_new_over_interFoam: ratio = %.3f (Debian's interFoam on the same case and the old "
              "settings, %.1f ms; old/interFoam %.3f) (a reference, no target)"
              % (a.prefix, r, ref["ms"], 1 / ref["ratio"]))
        rows.append(("%s_new_over_interFoam" % a.prefix, "%.4g" % r, "", "-"))
        rows.append(("%s_old_over_interFoam" % a.prefix, "%.4g" % (1 / ref["ratio"]), "", "-"))
    fresh = not os.path.isfile(a.results)
    with open(a.results, "a") as f:
        if fresh:
            f.write("quantity,value,target,unit,runtime_s\n")
        for q, v, t, u in rows:
            f.write("%s,%s,%s,%s,%s\n" % (q, v, t, u, runtime))
    return status


START = __import__("time").time()

if __name__ == "__main__":
    sys.exit(main())
