#!/usr/bin/env python3
"""Validation of granulePack and granuleAnalysis on packings with known answers.

    granuleValidation.py [--quick] [--work DIR]

Checks (each a PASS/FAIL line, a row of results.csv: quantity,value,target,
unit,runtime_s; rows with an empty target are reported figures):
  1. lattice balls (simple cubic pi/6, FCC pi/(3 sqrt 2)) of radius 4..16 d,
     four lattice offsets each: finite-size bias of the hull packing density
     at shifts s = 0, 0.5, 1; |bias| at 16 d below 2 % and below 30 % of the
     bias at 4 d (s = 0.5);
  2. a random dense packing of ~5000 spheres (grow-and-relax, 0.6 by
     construction in a 200 um ball): hull density at s = 1 (hull reaches the
     container) and the bulk Voronoi solid fraction against 0.6; Voronoi
     cells tile the hull;
  3. hollow shells of known radii: core and outer radius within one particle
     diameter; a porous core (0.3) in a dense shell (0.55) of known radius:
     the core radius within one diameter; a full ball has no core;
  4. run times of granulePack and granuleAnalysis for ~5,000 and ~100,000
     particles;
  5. a cloud written by icoUncoupledKinematicParcelFoam (manualInjection of a
     granulePack packing): the same density as the positions file, and the
     same again from the decomposed case with -parallel on 2 ranks;
  6. bad input: a clear message, a non-zero exit and no output.
--quick keeps every kind of check with fewer sizes and offsets (< 2 min).
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "bin"))
import sgResults  # noqa: E402  (the validation kit: rows and verdict lines)
D = 20e-6                      # particle diameter [m]
PI = math.pi
PHI_SC = PI / 6
PHI_FCC = PI / (3 * math.sqrt(2))

# The rows and lines of this run; main gives the file (the full run only)
res = sgResults.Results(None, value="%.6g", runtime="%s")


def check(name, value, op, limit, unit="", runtime="", note=""):
    """One target: PASS/FAIL line and a results.csv row."""
    ok = sgResults.passes(value, op, limit)
    res.verdict(name, ok, "%.6g %s (%s %g)%s" % (
        value, unit, op if ok else "required " + op, limit,
        " " + note if note else ""), value=value,
        target="%s %g" % (op, limit), unit=unit, runtime=runtime)


def report(name, value, unit="", runtime=""):
    res.row(name, value, "", unit, runtime)


def run(cmd, cwd, log):
    """Run a command, its output into log; returns (exit code, seconds).
    In a tree where others rebuild libsprayGranule.so at the same time, the
    loader can find it half-written ("file too short"): wait and retry."""
    for attempt in range(20):
        t0 = time.time()
        with open(log, "w") as f:
            rc = subprocess.call(cmd, cwd=cwd, stdout=f,
                                 stderr=subprocess.STDOUT)
        sec = time.time() - t0
        if rc != 127 or "error while loading shared libraries" not in \
                open(log).read():
            break
        time.sleep(5)
    return rc, sec


def make_case(path):
    """A case folder with only what granulePack/-positions need."""
    os.makedirs(os.path.join(path, "constant"), exist_ok=True)
    os.makedirs(os.path.join(path, "system"), exist_ok=True)
    shutil.copy(os.path.join(HERE, "cloudCase", "system", "controlDict"),
                os.path.join(path, "system"))


def pack(case, name, radius, method="random", fraction=0.3, inner=0.0,
         seed=1, extra=()):
    cmd = ["granulePack", "-noMeshCheck", "-name", name,
           "-radius", repr(radius), "-diameter", repr(D),
           "-method", method, "-fraction", repr(fraction),
           "-innerRadius", repr(inner), "-seed", str(seed)] + list(extra)
    rc, sec = run(cmd, case, os.path.join(case, "log.pack." + name))
    if rc != 0:
        raise RuntimeError("granulePack failed: see %s/log.pack.%s"
                           % (case, name))
    return sec


def analyse(case, name, shift=0.5, plot=False, extra=()):
    """granuleAnalysis -positions; returns (summary dict, wall seconds)."""
    cmd = ["granuleAnalysis", "-positions", name, "-shift", repr(shift)]
    cmd += [] if plot else ["-noPlot"]
    cmd += list(extra)
    rc, sec = run(cmd, case, os.path.join(case, "log.analysis." + name))
    if rc != 0:
        raise RuntimeError("granuleAnalysis failed: see %s/log.analysis.%s"
                           % (case, name))
    out = os.path.join(case, "postProcessing", "granuleAnalysis", name)
    with open(os.path.join(out, "summary.csv")) as f:
        summ = next(csv.DictReader(f))
    return {k: (float(v) if k not in ("time", "shiftMethod", "wall") else v)
            for k, v in summ.items()}, sec, out


def read_list(path):
    """Entries of an ASCII OpenFOAM list file: 'N(...)' or uniform 'N{v}'."""
    text = open(path).read()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    text = re.sub(r"//.*", "", text)
    m = re.search(r"(\d+)\s*\{([^}]*)\}", text)
    if m and "(" not in text[:m.start()]:
        return [m.group(2).strip()] * int(m.group(1))
    body = text[text.index("(") + 1:text.rindex(")")]
    if "(" in body:
        return ["(" + v + ")" for v in re.findall(r"\(([^()]*)\)", body)]
    return body.split()


def combine(case, parts, name):
    """One granulePack-style pair of files from several."""
    pts, ds = [], []
    for p in parts:
        pts += read_list(os.path.join(case, "constant", p))
        ds += read_list(os.path.join(case, "constant", p + "Diameters"))
    hdr = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
    with open(os.path.join(case, "constant", name), "w") as f:
        f.write(hdr % ("vectorField", name))
        f.write("%d\n(\n%s\n)\n" % (len(pts), "\n".join(pts)))
    with open(os.path.join(case, "constant", name + "Diameters"), "w") as f:
        f.write(hdr % ("scalarField", name + "Diameters"))
        f.write("%d\n(\n%s\n)\n" % (len(ds), "\n".join(ds)))


def particles(out):
    with open(os.path.join(out, "particles.csv")) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


# --------------------------------------------------------------------------- #

def lattice_balls(work, quick):
    case = os.path.join(work, "lattice")
    make_case(case)
    sizes = [4, 8, 16] if quick else [4, 6, 8, 12, 16]
    seeds = [1, 2] if quick else [1, 2, 3, 4]
    shifts = [0.5] if quick else [0.0, 0.5, 1.0]
    curves = {}
    t0 = time.time()
    for lat, exact in (("sc", PHI_SC), ("fcc", PHI_FCC)):
        for s in shifts:
            curves[(lat, s)] = []
        for n in sizes:
            acc = {s: 0.0 for s in shifts}
            # each row's run time: the packings of this size and their
            # analyses at its shift
            sec = {s: 0.0 for s in shifts}
            count = 0
            for seed in seeds:
                name = "%s_%d_%d" % (lat, n, seed)
                tp = pack(case, name, n * D, method=lat, seed=seed)
                for s in shifts:
                    summ, ta, _ = analyse(case, name, shift=s)
                    acc[s] += summ["packingDensity"] / len(seeds)
                    sec[s] += tp + ta
                    count = summ["nParticles"]
            for s in shifts:
                bias = acc[s] / exact - 1
                curves[(lat, s)].append((n, bias))
                report("latticeBias_%s_R%dd_s%g" % (lat, n, s), 100 * bias,
                       "%", "%.2f" % sec[s])
            print("    %s R = %2d d, N = %6d: bias %s" % (
                lat, n, count, ", ".join("s=%g %+.2f %%" % (s, 100 * (
                    acc[s] / exact - 1)) for s in shifts)), flush=True)
    runtime = time.time() - t0
    for lat in ("sc", "fcc"):
        b = dict(curves[(lat, 0.5)])
        check("latticeBias_%s_R16d" % lat, abs(b[16]) * 100, "<", 2.0, "%",
              "%.1f" % runtime, "(|bias| of the s=0.5 hull density, R=16d)")
        check("latticeBiasShrink_%s" % lat, abs(b[16]) / abs(b[4]), "<", 0.3,
              "", "%.1f" % runtime, "(|bias(16d)|/|bias(4d)|)")
    plot_lattice(work, curves, shifts)


def plot_lattice(work, curves, shifts):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("    (no matplotlib: latticeBias.png skipped)")
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for (lat, s), pts in sorted(curves.items()):
        x = [1.0 / n for n, _ in pts]
        y = [100 * b for _, b in pts]
        ax.plot(x, y, "o-" if lat == "sc" else "s--",
                label="%s, shift %g r" % (lat.upper(), s))
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("d / R (ball radius R, particle diameter d)")
    ax.set_ylabel("hull packing density bias [%]")
    ax.set_title("Lattice balls: finite-size bias (mean of lattice offsets)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "latticeBias.png"), dpi=120)


def random_dense(work):
    case = os.path.join(work, "random")
    make_case(case)
    R = 200e-6
    tp = pack(case, "dense", R, fraction=0.6)
    s05, ta, out = analyse(case, "dense", shift=0.5, plot=True)
    parts = particles(out)
    shutil.copy(os.path.join(out, "profile.png"),
                os.path.join(HERE, "randomDense_profile.png"))
    srad, trad, _ = analyse(case, "dense", shift=0.5,
                            extra=["-shiftMethod", "radial"])
    s10, _, _ = analyse(case, "dense", shift=1.0)
    n = int(s05["nParticles"])
    report("randomDense_phiHull_s0.5_radial", srad["packingDensity"], "",
           "%.2f" % trad)
    check("randomDense_radialVsNormalShift", abs(srad["packingDensity"]
          / s05["packingDensity"] - 1) * 100, "<", 1.0, "%",
          "%.2f" % (ta + trad),
          "(radial %.4f vs normal %.4f: the same on a ball)"
          % (srad["packingDensity"], s05["packingDensity"]))
    report("randomDense_N", n, "", "%.2f" % ta)
    report("randomDense_phiHull_s0.5", s05["packingDensity"], "",
           "%.2f" % ta)
    report("randomDense_biasHull_s0.5", 100 * (s05["packingDensity"] / 0.6
           - 1), "%", "%.2f" % ta)
    check("randomDense_phiHull_s1", abs(s10["packingDensity"] / 0.6 - 1)
          * 100, "<", 3.0, "%", "%.2f" % ta,
          "(|phi/0.6 - 1|, phi = %.4f, N = %d; s = 0.5 gives %.4f)"
          % (s10["packingDensity"], n, s05["packingDensity"]))
    interior = [p for p in parts if p["boundary"] == 0
                and p["radius"] < R - 3 * D]
    vp = sum(PI / 6 * p["d"] ** 3 for p in interior)
    vv = sum(p["voronoiVolume"] for p in interior)
    report("randomDense_phiVoronoiBulkValue", vp / vv, "", "%.2f" % ta)
    check("randomDense_phiVoronoiBulk", abs(vp / vv / 0.6 - 1) * 100, "<",
          5.0, "%", "%.2f" % ta, "(bulk r < R - 3d: %.4f vs 0.6)" % (vp / vv))
    tiling = abs(sum(p["voronoiVolume"] for p in parts) / s05["hullVolume"]
                 - 1)
    check("randomDense_voronoiTiling", tiling, "<", 1e-9, "",
          "%.2f" % ta, "(|sum V_voronoi / V_hull - 1|)")
    return tp


def hollow_shells(work, quick):
    case = os.path.join(work, "hollow")
    make_case(case)
    shells = [(150e-6, 250e-6, 0.55)]
    if not quick:
        shells.append((100e-6, 250e-6, 0.45))
    for Ri, Ro, phi in shells:
        name = "hollow_%d_%d" % (round(Ri * 1e6), round(Ro * 1e6))
        pack(case, name, Ro, fraction=phi, inner=Ri, seed=5)
        summ, ta, out = analyse(case, name, plot=True)
        check(name + "_core", abs(summ["coreRadius"] - Ri) / D, "<", 1.0,
              "d", "%.2f" % ta, "(|core - Ri|/d, core %.1f um, Ri %.0f um)"
              % (summ["coreRadius"] * 1e6, Ri * 1e6))
        check(name + "_outer", abs(summ["outerRadius"] - Ro) / D, "<", 1.0,
              "d", "%.2f" % ta, "(|outer - Ro|/d, outer %.1f um)"
              % (summ["outerRadius"] * 1e6))
        shutil.copy(os.path.join(out, "profile.png"),
                    os.path.join(HERE, name + "_profile.png"))
        pictures(case, name)
    # A porous core (0.3, r < 150 um) inside a dense shell (0.55, 150-250 um)
    pack(case, "shellPart", 250e-6, fraction=0.55, inner=150e-6, seed=4)
    pack(case, "corePart", 150e-6, fraction=0.3, seed=5)
    combine(case, ["shellPart", "corePart"], "porousCore")
    summ, ta, out = analyse(case, "porousCore", plot=True)
    check("porousCore_core", abs(summ["coreRadius"] - 150e-6) / D, "<", 1.0,
          "d", "%.2f" % ta, "(|core - 150 um|/d, core %.1f um)"
          % (summ["coreRadius"] * 1e6))
    shutil.copy(os.path.join(out, "profile.png"),
                os.path.join(HERE, "porousCore_profile.png"))
    pack(case, "denseBall", 200e-6, fraction=0.55, seed=3)
    summ, ta, out = analyse(case, "denseBall", plot=True)
    check("denseBall_noCore", summ["coreRadius"] / D, "<", 1.0, "d",
          "%.2f" % ta, "(core radius / d of a full ball)")
    shutil.copy(os.path.join(out, "profile.png"),
                os.path.join(HERE, "denseBall_profile.png"))


def pictures(case, name):
    """The pvbatch slab (fig. 4 view) and 3D pictures, where ParaView and
    an X server (xvfb-run) are available; skipped with a message if not."""
    if not (shutil.which("pvbatch") and shutil.which("xvfb-run")):
        print("    (pvbatch or xvfb-run missing: pictures skipped)")
        return
    script = os.path.join(os.environ.get("SPRAYGRANULE_DIR", ""),
                          "applications", "utilities", "granuleAnalysis",
                          "granulePictures.py")
    # -positions output lives under the positions name, not a time: a
    # link with a numeric name lets the script find it
    root = os.path.join(case, "postProcessing", "granuleAnalysis")
    link = os.path.join(root, "0")
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(name, link)
    rc, sec = run(["xvfb-run", "-a", "pvbatch", script, case, "--time", "0"],
                  case, os.path.join(case, "log.pictures." + name))
    if rc == 0:
        for png in ("slab.png", "view3d.png"):
            shutil.copy(os.path.join(root, name, png),
                        os.path.join(HERE, "%s_%s" % (name, png)))
    check("pictures_" + name, 0 if rc == 0 else 1, "<", 0.5, "",
          "%.1f" % sec, "(pvbatch exit %d, see log.pictures.%s)" % (rc, name))
    os.remove(link)


def run_times(work, tpDense):
    case = os.path.join(work, "timing")
    make_case(case)
    # The paper's drop: 30 vol% of 20 um in 500 um
    tp = pack(case, "drop", 250e-6, fraction=0.3)
    summ, ta, _ = analyse(case, "drop")
    report("packDrop_N", summ["nParticles"], "", "%.2f" % ta)
    check("packDrop_fraction", abs(summ["particleVolume"]
          / (4 / 3 * PI * 250e-6 ** 3) - 0.3), "<", 1e-3, "", "%.2f" % tp,
          "(|achieved - 0.3|, N = %d)" % summ["nParticles"])
    check("runtime_pack_5k_0.3", tp, "<", 5.0, "s", "%.2f" % tp)
    if tpDense is not None:
        check("runtime_pack_5k_0.6", tpDense, "<", 10.0, "s",
              "%.2f" % tpDense)
    check("runtime_analysis_5k", summ["runtime_s"], "<", 2.0, "s",
          "%.2f" % ta, "(analysis only; whole utility %.2f s)" % ta)
    # ~100k particles: 0.3 (grow-and-relax) and 0.6 (jittered FCC)
    tp = pack(case, "big03", 693e-6, fraction=0.3)
    check("runtime_pack_100k_0.3", tp, "<", 60.0, "s", "%.2f" % tp)
    tp = pack(case, "big06", 560e-6, method="jittered", fraction=0.6)
    check("runtime_pack_100k_0.6_jittered", tp, "<", 60.0, "s", "%.2f" % tp)
    summ, ta, _ = analyse(case, "big06")
    check("runtime_analysis_100k", summ["runtime_s"], "<", 30.0, "s",
          "%.2f" % ta, "(N = %d; whole utility %.2f s)"
          % (summ["nParticles"], ta))


def cloud_case(work):
    case = os.path.join(work, "cloud")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "cloudCase"), case)
    steps = [
        ["blockMesh"],
        ["granulePack", "-centre", "(5e-4 5e-4 5e-4)", "-radius", "250e-6",
         "-diameter", repr(D), "-fraction", "0.3"],
        ["icoUncoupledKinematicParcelFoam"],
        ["granuleAnalysis", "-latestTime"],
        ["decomposePar", "-latestTime"],
    ]
    t0 = time.time()
    sec = {}
    for cmd in steps:
        rc, sec[cmd[0]] = run(cmd, case, os.path.join(case, "log." + cmd[0]))
        if rc != 0:
            check("cloudCase_" + cmd[0], 1, "<", 0.5, "", "%.2f" % sec[cmd[0]],
                  "(%s failed: see %s/log.%s)" % (cmd[0], case, cmd[0]))
            return
    time_dir = sorted(d for d in os.listdir(
        os.path.join(case, "postProcessing", "granuleAnalysis"))
        if not d.startswith(".") and not d.endswith(".csv")
        and not d.endswith(".png"))[-1]
    out = os.path.join(case, "postProcessing", "granuleAnalysis", time_dir)
    with open(os.path.join(out, "summary.csv")) as f:
        serial = next(csv.DictReader(f))
    shutil.copy(os.path.join(out, "profile.png"),
                os.path.join(HERE, "cloud_profile.png"))
    pos, tpos, _ = analyse(case, "kinematicCloudPositions")
    # the rows that compare the cloud's analyses: their granuleAnalysis
    # runs and the solver run that wrote the cloud
    tCloud = sec["icoUncoupledKinematicParcelFoam"] + sec["granuleAnalysis"]
    check("cloud_vs_positions", abs(float(serial["packingDensity"])
          - pos["packingDensity"]), "<", 1e-9, "", "%.2f" % (tCloud + tpos),
          "(|phi(cloud) - phi(positions file)|)")
    # Decomposed: 2 ranks, gathered on the master
    shutil.move(out, out + ".serial")
    rc, tpar = run(["mpirun", "-np", "2", "granuleAnalysis", "-parallel",
                    "-latestTime", "-noPlot"], case,
                   os.path.join(case, "log.granuleAnalysis.parallel"))
    if rc != 0 or not os.path.isdir(out):
        check("parallel_vs_serial", 1, "<", 1e-9, "", "%.2f" % tpar,
              "(parallel run failed: see log.granuleAnalysis.parallel)")
        return
    with open(os.path.join(out, "summary.csv")) as f:
        par = next(csv.DictReader(f))
    check("parallel_vs_serial_N", abs(float(par["nParticles"])
          - float(serial["nParticles"])), "<", 0.5, "",
          "%.2f" % (tCloud + sec["decomposePar"] + tpar))
    check("parallel_vs_serial_phi", abs(float(par["packingDensity"])
          - float(serial["packingDensity"])), "<", 1e-9, "",
          "%.2f" % (tCloud + sec["decomposePar"] + tpar),
          "(|phi(2 ranks) - phi(serial)|)")
    check("parallel_vs_serial_core", abs(float(par["coreRadius"])
          - float(serial["coreRadius"])) / D, "<", 0.05, "d",
          "%.2f" % (tCloud + sec["decomposePar"] + tpar))
    tAll = time.time() - t0
    report("cloudCase_runtime", tAll, "s", "%.2f" % tAll)
    cloud_function(work, float(serial["packingDensity"]))
    return case


def cloud_function(work, phiSerial):
    """The packingDensity cloud function on the same packing, serial and on
    2 ranks, through the pure-DEM driver of sprayGranuleCloud."""
    case = os.path.join(work, "cloudFunction")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, "cloudCase"), case)
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read().replace("endTime         1e-6;",
                                   "endTime         3e-6;")
    open(cd, "w").write(text + '\nlibs ("libsprayGranule.so");\n')
    cp = os.path.join(case, "constant", "kinematicCloudProperties")
    text = open(cp).read().replace("cloudFunctions\n{}", """cloudFunctions
{
    packingDensity1
    {
        type            packingDensity;
        profile         true;
    }
}""")
    open(cp, "w").write(text)
    for cmd in (["blockMesh"],
                ["granulePack", "-centre", "(5e-4 5e-4 5e-4)", "-radius",
                 "250e-6", "-diameter", repr(D), "-fraction", "0.3"]):
        run(cmd, case, os.path.join(case, "log." + cmd[0]))
    dat = os.path.join(case, "postProcessing", "lagrangian", "kinematicCloud",
                       "packingDensity1", "packingDensity.dat")

    def last_row():
        rows = [l.split() for l in open(dat) if not l.startswith("#")]
        return rows, float(rows[-1][2])

    rc, tser = run(["granularCollisionDriver"], case,
                   os.path.join(case, "log.driver"))
    if rc != 0 or not os.path.isfile(dat):
        check("cloudFunction_serial", 1, "<", 0.5, "", "%.2f" % tser,
              "(granularCollisionDriver failed: see %s/log.driver)" % case)
        return
    rows, phi = last_row()
    check("cloudFunction_vs_granuleAnalysis", abs(phi - phiSerial), "<",
          1e-9, "", "%.2f" % tser, "(%d rows, phi %.6f)" % (len(rows), phi))
    subprocess.call([sys.executable, os.path.join(
        os.environ.get("SPRAYGRANULE_DIR", ""), "applications", "utilities",
        "granuleAnalysis", "plotGranuleAnalysis.py"), "--dat", dat])
    os.remove(dat)
    run(["decomposePar", "-force"], case,
        os.path.join(case, "log.decomposePar"))
    rc, tpar = run(["mpirun", "-np", "2", "granularCollisionDriver",
                    "-parallel"], case, os.path.join(case, "log.driver.par"))
    if rc != 0 or not os.path.isfile(dat):
        check("cloudFunction_parallel", 1, "<", 0.5, "", "%.2f" % tpar,
              "(parallel driver failed: see %s/log.driver.par)" % case)
        return
    rows, phi = last_row()
    check("cloudFunction_parallel_vs_serial", abs(phi - phiSerial), "<",
          1e-9, "", "%.2f" % tpar, "(%d rows on 2 ranks)" % len(rows))


def bad_input(work, cloud):
    def expect_fatal(name, cmd, cwd, pattern, outdir=None):
        log = os.path.join(cwd, "log.bad." + name)
        rc, sec = run(cmd, cwd, log)
        text = open(log).read()
        crashed = any(k in text for k in ("Segmentation", "sigSegv",
                                          "sigFpe", "core dumped"))
        ok = rc != 0 and pattern in text and not crashed and \
            (outdir is None or not os.path.exists(outdir))
        check("badInput_" + name, 0 if ok else 1, "<", 0.5, "", "%.2f" % sec,
              "(exit %d, message '%s'%s)" % (
                  rc, pattern, ", no output" if outdir else ""))

    if cloud:
        pp = os.path.join(cloud, "postProcessing", "granuleAnalysis")
        expect_fatal("noCloudAtTime", ["granuleAnalysis", "-time", "0"],
                     cloud, "No cloud kinematicCloud at time 0",
                     os.path.join(pp, "0"))
        # A decomposed case whose cloud exists only in processor*/
        dec = os.path.join(work, "decomposedOnly")
        shutil.rmtree(dec, ignore_errors=True)
        shutil.copytree(cloud, dec, ignore=shutil.ignore_patterns(
            "postProcessing"))
        for d in os.listdir(dec):
            if d not in ("0", "constant", "system") and \
                    not d.startswith("processor") and \
                    os.path.isdir(os.path.join(dec, d)):
                shutil.rmtree(os.path.join(dec, d))
        expect_fatal("decomposedWithoutParallel",
                     ["granuleAnalysis", "-latestTime"], dec,
                     "run with -parallel",
                     os.path.join(dec, "postProcessing"))
        expect_fatal("dropOutsideMesh", ["granulePack", "-centre",
                     "(5e-4 5e-4 5e-4)", "-radius", "600e-6", "-diameter",
                     repr(D), "-name", "tooBig"], cloud,
                     "does not fit the mesh bounds",
                     os.path.join(cloud, "constant", "tooBig"))
    case = os.path.join(work, "bad")
    make_case(case)
    expect_fatal("missingOptionValue", ["granuleAnalysis", "-shift"], case,
                 "requires an argument",
                 os.path.join(case, "postProcessing"))
    with open(os.path.join(case, "constant", "three"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField;"
                " object three; }\n3((0 0 0) (1e-4 0 0) (0 1e-4 0))\n")
    with open(os.path.join(case, "constant", "threeDiameters"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class scalarField;"
                " object threeDiameters; }\n3{2e-5}\n")
    expect_fatal("fewerThan4Particles", ["granuleAnalysis", "-positions",
                 "three"], case, "at least 4",
                 os.path.join(case, "postProcessing", "granuleAnalysis",
                              "three"))
    expect_fatal("fractionAboveRCP", ["granulePack", "-noMeshCheck",
                 "-radius", "250e-6", "-diameter", repr(D), "-fraction",
                 "0.7", "-name", "over"], case, "0.64",
                 os.path.join(case, "constant", "over"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--work", default=os.path.join(HERE, "run"))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    global res
    res = sgResults.Results(None if a.quick else os.path.join(HERE, "results.csv"),
                            value="%.6g", runtime="%s")
    t0 = time.time()
    sections = [
        ("1. Lattice balls", lambda: lattice_balls(a.work, a.quick)),
        ("2. Random dense packing", lambda: random_dense(a.work)),
        ("3. Hollow shells", lambda: hollow_shells(a.work, a.quick)),
        ("4. Run times", lambda: run_times(a.work, state.get("tpDense"))),
        ("5. Cloud case: serial, positions file, 2 ranks",
         lambda: cloud_case(a.work)),
        ("6. Bad input", lambda: bad_input(a.work, state.get("cloud"))),
    ]
    state = {}
    for title, fn in sections:
        print(title, flush=True)
        ts = time.time()
        try:
            value = fn()
        except (RuntimeError, OSError, StopIteration, KeyError) as e:
            # A section that cannot run is a failed check, not a traceback
            check(title.split(". ")[1].replace(" ", "_"), 1, "<", 0.5, "",
                  "%.1f" % (time.time() - ts), "(error: %s)" % e)
            continue
        if title.startswith("2."):
            state["tpDense"] = value
        if title.startswith("5."):
            state["cloud"] = value
    print("%d checks, %d failed, %.0f s" % (
        sum(1 for r in res.rows if r[2]), res.failed, time.time() - t0))
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
