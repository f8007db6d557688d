#!/usr/bin/env python3
"""Engine (granularCollision) against the stock path (pairCollision +
granularContact) on small problems, through granularCollisionDriver.

Cases (no gravity, no fluid force, no wall contact):
  headOn   two spheres meeting head-on at 1 m/s, damped and cohesive
  cluster  a cohesive 3x3x3 cluster of touching spheres hit off-centre by
           a sphere at 0.3 m/s (friction, rotation, contacts forming and
           breaking)
Both paths use the same law coefficients and the same sub-step rule
(granularContactCoeffs::nSubCycles), so they integrate with the same step.

Checks, per case, on the per-fluid-step lines of the driver:
  - kinetic energy history: max |KE_engine - KE_stock| / max KE_stock
  - contact count history: the largest difference in any step
  - final mean position: |x_engine - x_stock| / d
Prints one PASS/FAIL line per check (and writes its row to $SG_RESULTS,
bin/sgResults.py); exits non-zero on a failure.
"""
import argparse
import os
import random
import resource
import re
import shutil
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.environ.get("SPRAYGRANULE_DIR",
                                             os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")),
                                "bin"))
import demLog  # noqa: E402  (the driver's 'DEM t ...' lines)
import sgLog  # noqa: E402  (the solver's lines)
import sgResults  # noqa: E402  (the rows and verdict lines)

# Every check's line, and its row in $SG_RESULTS when set (the validation kit)
res = sgResults.Results(os.environ.get("SG_RESULTS"), append=True)

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "cases", "small")

# Tolerances (see the module docstring). The two paths evaluate the same
# law with the same step; they differ in round-off (the stock path rebuilds
# positions from barycentric coordinates) and in the first force evaluation
# of each fluid step (the stock path reuses the force computed with the
# half-step velocity), so histories agree closely, not bit for bit.
# Measured on headOn and cluster: 6e-12 (KE), 0 (contacts), < 1e-12 d
# (position). These are step-by-step checks.
TOL_KE = {"headOn": 1e-6, "cluster": 1e-6}
TOL_CONTACTS = {"headOn": 0, "cluster": 0}
TOL_Z = 1e-6  # of a diameter

# The bed is statistical: under gravity the stock path integrates the
# ParticleForces in its tracking (x += U h, then U += g h: first order),
# the engine in its Verlet step (exact for a constant force), so the two
# differ by ~1e-6 relative after the first fluid step, before any contact,
# and the collapse amplifies that chaotically. Compared: the KE history
# (max difference of max KE), the contact count averaged over the last
# quarter of the run (relative), the final mean position (of d).
TOL_BED = {"KE": 0.15, "contacts": 0.25, "position": 0.05}

# Sensitivity: a change of the stock path's damping by this fraction must
# make the KE check fail (the checks can fail)
PERTURB_GAMMA = 0.01

# singleGranule: frozen explicit fluid forces over a fluid step against the
# stock path's per-sub-cycle forces (measured 3.8e-2)
TOL_GRANULE = 0.1

# Restart: the written fields carry 17 digits, so the restart repeats the
# continuous run bit for bit (with 8 digits: 1.73e-6 of max KE)
TOL_RESTART = 1e-10

D = 2e-5


def write_positions(path, pts):
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                "    class vectorField;\n    object %s;\n}\n\n%d\n(\n"
                % (os.path.basename(path), len(pts)))
        for p in pts:
            f.write("(%.12e %.12e %.12e)\n" % p)
        f.write(")\n")


def case_setup(name):
    c = 100e-6
    if name == "headOn":
        a = [(c - 0.5*D - 1e-6, c, c)]
        b = [(c + 0.5*D + 1e-6, c, c)]
        return dict(a=a, b=b, UA="(0.5 0 0)", UB="(-0.5 0 0)",
                    GAMMA="10", OMEGA="1e5", ENDTIME="6e-6",
                    DELTAT="1e-7", G="(0 0 0)", WALLS="none",
                    WALLMODEL="noWall", FORCES="")
    if name == "cluster":
        rnd = random.Random(7)
        s = D
        a = []
        for k in range(3):
            for j in range(3):
                for i in range(3):
                    a.append(tuple(c + (n - 1)*s + rnd.uniform(-2e-9, 2e-9)
                                   for n in (i, j, k)))
        b = [(c - s - D - 1e-6, c + 0.3*D, c + 0.2*D)]
        return dict(a=a, b=b, UA="(0 0 0)", UB="(0.3 0 0)",
                    GAMMA="10", OMEGA="1e5", ENDTIME="2e-5",
                    DELTAT="2e-7", G="(0 0 0)", WALLS="none",
                    WALLMODEL="noWall", FORCES="")
    if name == "bed":
        # The reference bed's lattice (22 um spacing, +-0.9 um jitter),
        # 6x6x6 spheres, collapsing onto the box floor under 1e4 m/s^2
        rnd = random.Random(12345)
        a = []
        for k in range(6):
            for j in range(6):
                for i in range(6):
                    a.append(tuple(11e-6 + 22e-6*n + rnd.uniform(-9e-7, 9e-7)
                                   for n in (i, j, k)))
        b = [(100e-6, 100e-6, 160e-6)]
        return dict(a=a, b=b, UA="(0 0 -0.05)", UB="(0 0 -0.05)",
                    GAMMA="10", OMEGA="1e5", ENDTIME="1.6e-4",
                    DELTAT="2e-6", G="(0 0 -1e4)", WALLS="planes",
                    WALLMODEL="granularWall", FORCES="gravity;")
    raise ValueError(name)


def run(name, path, out, gammaFactor=1.0):
    cfg = case_setup(name)
    cfg["GAMMA"] = repr(float(cfg["GAMMA"])*gammaFactor)
    run_dir = os.path.join(out, name + "_" + path
                           + ("" if gammaFactor == 1.0 else "_perturbed"))
    if os.path.exists(run_dir):
        shutil.rmtree(run_dir)
    shutil.copytree(CASE, run_dir)
    model = {"engine": "granularCollision", "stock": "pairCollision"}[path]
    tpl = os.path.join(run_dir, "constant", "kinematicCloudProperties")
    s = open(tpl + ".template").read()
    for k in ("UA", "UB", "GAMMA", "OMEGA", "WALLS", "WALLMODEL", "FORCES"):
        s = s.replace("@%s@" % k, cfg[k])
    for k, v in (("COLLISIONMODEL", model),):
        s = s.replace("@%s@" % k, v)
    open(tpl, "w").write(s)
    os.remove(tpl + ".template")
    cd = os.path.join(run_dir, "system", "controlDict")
    s = open(cd).read()
    for k, v in (("ENDTIME", cfg["ENDTIME"]), ("DELTAT", cfg["DELTAT"]),
                 ("WRITEINTERVAL", "1000000")):
        s = s.replace("@%s@" % k, v)
    open(cd, "w").write(s)
    gf = os.path.join(run_dir, "constant", "g")
    s = open(gf).read().replace("(0 0 0)", cfg["G"])
    open(gf, "w").write(s)
    write_positions(os.path.join(run_dir, "constant", "positionsA"), cfg["a"])
    write_positions(os.path.join(run_dir, "constant", "positionsB"), cfg["b"])

    with open(os.path.join(run_dir, "log.blockMesh"), "w") as log:
        subprocess.run(["blockMesh", "-case", run_dir], stdout=log,
                       stderr=subprocess.STDOUT, check=True)
    t0 = time.time()
    with open(os.path.join(run_dir, "log.run"), "w") as log:
        rc = subprocess.run(["granularCollisionDriver", "-case", run_dir],
                            stdout=log, stderr=subprocess.STDOUT).returncode
    wall = time.time() - t0
    rows = [dict(t=r["t"], n=r["parcels"], KE=r["KE"], c=r["contacts"],
                 x=r["xMean"])
            for r in demLog.read(os.path.join(run_dir, "log.run"),
                                 need=("xMean",))]
    return rc, rows, wall


def parse(log):
    return [(r["t"], r["KE"], r["contacts"]) for r in demLog.read(log)]


def restart_check(out):
    """The cluster by the engine, written half-way and restarted from
    there: the histories and forces come back from the parcels' fields
    (collision records, f, torque), so the second half must repeat the
    continuous run bit for bit (writePrecision 17)."""
    src = os.path.join(out, "cluster_engine")
    d = os.path.join(out, "cluster_engine_restart")
    if os.path.exists(d):
        shutil.rmtree(d)
    shutil.copytree(src, d, ignore=shutil.ignore_patterns("[1-9]*", "0.*"))
    cd = os.path.join(d, "system", "controlDict")
    s = open(cd).read().replace("1000000;", "50;")
    open(cd, "w").write(s)
    with open(os.path.join(d, "log.full"), "w") as log:
        rc1 = subprocess.run(["granularCollisionDriver", "-case", d],
                             stdout=log, stderr=subprocess.STDOUT).returncode
    s = open(cd).read().replace("startFrom       startTime;",
                                "startFrom       latestTime;")
    open(cd, "w").write(s)
    shutil.rmtree(os.path.join(d, "2e-05"), ignore_errors=True)
    with open(os.path.join(d, "log.restart"), "w") as log:
        rc2 = subprocess.run(["granularCollisionDriver", "-case", d],
                             stdout=log, stderr=subprocess.STDOUT).returncode
    full = parse(os.path.join(d, "log.full"))
    rest = parse(os.path.join(d, "log.restart"))
    if rc1 or rc2 or len(full) != 100 or len(rest) != 50:
        res.verdict("restart", False, "run: rc %d/%d, %d/%d steps"
                    % (rc1, rc2, len(full), len(rest)))
        return 1
    keMax = max(r[1] for r in full)
    dKE = max(abs(a[1] - b[1]) for a, b in zip(full[50:], rest))/keMax
    dC = max(abs(a[2] - b[2]) for a, b in zip(full[50:], rest))
    ok = dKE <= TOL_RESTART and dC == 0
    res.verdict("restart", ok, "cluster restarted half-way repeats the "
                "continuous run to %.3g of max KE (tolerance %g, write precision"
                " 17), contacts differ by %d (tolerance 0)"
                % (dKE, TOL_RESTART, dC), value="%.3g" % dKE,
                target="<=%g" % TOL_RESTART)
    return 0 if ok else 1


def granule_check(out):
    """tutorials/singleGranule (4687 particles in the drying drop, capillary
    force and Stokes drag, sprayGranuleFoam) for its first 1e-4 s with the
    stock path and with the engine. The engine freezes the explicit fluid
    forces over a fluid step and integrates the drag implicitly, the stock
    path re-evaluates both every sub-cycle: the KE histories agree within
    TOL_GRANULE of the largest KE."""
    tut = os.path.join(HERE, "..", "..", "..", "tutorials", "singleGranule")
    runs = {}
    for path in ("stock", "engine"):
        d = os.path.join(out, "singleGranule_" + path)
        if os.path.exists(d):
            shutil.rmtree(d)
        shutil.copytree(tut, d, ignore=shutil.ignore_patterns(
            "[1-9]*", "0", "processor*", "log.*", "postProcessing"))
        shutil.copytree(os.path.join(d, "0.orig"), os.path.join(d, "0"))
        cd = os.path.join(d, "system", "controlDict")
        s = re.sub(r"\nendTime\s+[^;]+;", "\nendTime         1e-4;",
                   open(cd).read())
        s = re.sub(r"\nwriteInterval\s+[^;]+;", "\nwriteInterval   1;", s)
        open(cd, "w").write(s)
        # The tutorial's own choice is the engine (granularCollisionCoeffs
        # and pairCollisionCoeffs with the same law are both there): set
        # the model of each path explicitly
        kcp = os.path.join(d, "constant", "kinematicCloudProperties")
        s = open(kcp).read()
        s = re.sub(r"\n(\s*)collisionModel\s+\w+;",
                   r"\n\1collisionModel %s;"
                   % {"engine": "granularCollision",
                      "stock": "pairCollision"}[path], s, count=1)
        open(kcp, "w").write(s)
        for cmd in (["blockMesh"], ["setAlphaField"],
                    ["granulePack", "-radius", "250e-6", "-centre",
                     "(5e-4 5e-4 5e-4)", "-diameter", "20e-6", "-fraction",
                     "0.3", "-seed", "1"]):
            with open(os.path.join(d, "log." + cmd[0]), "w") as log:
                subprocess.run(cmd + ["-case", d], stdout=log,
                               stderr=subprocess.STDOUT)
        ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        with open(os.path.join(d, "log.run"), "w") as log:
            rc = subprocess.run(["sprayGranuleFoam", "-case", d], stdout=log,
                                stderr=subprocess.STDOUT).returncode
        ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        ke = sgLog.values(os.path.join(d, "log.run"), "KElinear")
        runs[path] = (rc, ke, ru1.ru_utime - ru0.ru_utime)
    (rcS, s, cS), (rcE, e, cE) = runs["stock"], runs["engine"]
    if rcS or rcE or not s or len(s) != len(e):
        res.verdict("singleGranule_first_1e_4_s", False, "run: stock rc %d "
                    "(%d steps), engine rc %d (%d steps)"
                    % (rcS, len(s), rcE, len(e)))
        return 1
    dKE = max(abs(a - b) for a, b in zip(e, s))/max(s)
    ok = dKE <= TOL_GRANULE
    res.verdict("singleGranule_first_1e_4_s_%d_fluid_steps" % len(s), ok,
                "KE history engine vs stock within %.3g of max KE (tolerance "
                "%g); CPU of the whole solver %.1f s vs %.1f s"
                % (dKE, TOL_GRANULE, cE, cS), value="%.3g" % dKE,
                target="<=%g" % TOL_GRANULE)
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(HERE, "..", "run"))
    ap.add_argument("--cases", default="headOn,cluster,bed")
    ap.add_argument("--granule", type=int, default=1,
                    help="also compare on tutorials/singleGranule (1/0)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    for name in args.cases.split(","):
        rcE, e, wE = run(name, "engine", args.out)
        rcS, s, wS = run(name, "stock", args.out)
        if rcE or rcS or not e or len(e) != len(s):
            res.verdict(name + "_run", False, "engine rc %d (%d steps), stock"
                        " rc %d (%d steps)" % (rcE, len(e), rcS, len(s)))
            continue
        keMax = max(r["KE"] for r in s)
        dKE = max(abs(a["KE"] - b["KE"]) for a, b in zip(e, s))/keMax
        dC = max(abs(a["c"] - b["c"]) for a, b in zip(e, s))
        if name == "bed":
            q = len(s)*3//4
            cE = sum(r["c"] for r in e[q:])/len(e[q:])
            cS = sum(r["c"] for r in s[q:])/len(s[q:])
            dZ = sum((a - b)**2 for a, b in zip(e[-1]["x"], s[-1]["x"]))**0.5/D
            dCp = 100*abs(cE - cS)/cS if cS > 0 else float("nan")
            for q, ok, text, v, t in (
                ("bed_KE_history", dKE <= TOL_BED["KE"],
                 "max |engine - stock| = %.3g of max KE (tolerance %.3g)"
                 % (dKE, TOL_BED["KE"]), "%.3g" % dKE,
                 "<=%.3g" % TOL_BED["KE"]),
                # the row: the relative difference in per cent
                ("bed_contacts_last_quarter_mean",
                 abs(cE - cS) <= TOL_BED["contacts"]*cS and cS > 0,
                 "engine %.1f, stock %.1f, %.3g %% apart (tolerance %.0f%%)"
                 % (cE, cS, dCp, 100*TOL_BED["contacts"]), "%.3g" % dCp,
                 "<=%.0f" % (100*TOL_BED["contacts"])),
                ("bed_final_mean_position", dZ <= TOL_BED["position"],
                 "difference %.3g d (tolerance %.3g d)"
                 % (dZ, TOL_BED["position"]), "%.3g" % dZ,
                 "<=%.3g" % TOL_BED["position"]),
            ):
                res.verdict(q, ok, text, value=v, target=t)
            print("     bed: %d parcels, %d fluid steps, wall time engine "
                  "%.2f s, stock %.2f s" % (e[0]["n"], len(e), wE, wS))
            continue
        cMax = max(r["c"] for r in s)
        dZ = sum((a - b)**2 for a, b in zip(e[-1]["x"], s[-1]["x"]))**0.5/D
        keDrop = e[-1]["KE"]/e[0]["KE"]
        for q, ok, text, v, t in (
            ("KE_history", dKE <= TOL_KE[name],
             "max |engine - stock| = %.3g of max KE (tolerance %.3g; KE "
             "end/start %.3f)" % (dKE, TOL_KE[name], keDrop), "%.3g" % dKE,
             "<=%.3g" % TOL_KE[name]),
            ("contact_count", dC <= TOL_CONTACTS[name] and cMax > 0,
             "largest difference %d, peak %d (tolerance %d)"
             % (dC, cMax, TOL_CONTACTS[name]), "%d" % dC,
             "<=%d" % TOL_CONTACTS[name]),
            ("final_mean_position", dZ <= TOL_Z,
             "difference %.3g d (tolerance %.3g d)" % (dZ, TOL_Z),
             "%.3g" % dZ, "<=%.3g" % TOL_Z),
        ):
            res.verdict(name + "_" + q, ok, text, value=v, target=t)
        print("     %s: %d fluid steps, wall time engine %.2f s, stock "
              "%.2f s" % (name, len(e), wE, wS))
    if "cluster" in args.cases.split(","):
        restart_check(args.out)
    if args.granule:
        granule_check(args.out)

    # The checks can fail: the cluster with a perturbed stock damping
    rcE, e, _ = run("cluster", "engine", args.out)
    rcS, s, _ = run("cluster", "stock", args.out, 1 + PERTURB_GAMMA)
    if rcE or rcS or len(e) != len(s) or not s:
        res.verdict("sensitivity", False, "run: engine rc %d, stock rc %d"
                    % (rcE, rcS))
    else:
        keMax = max(r["KE"] for r in s)
        dKE = max(abs(a["KE"] - b["KE"]) for a, b in zip(e, s))/keMax
        ok = dKE > TOL_KE["cluster"]
        res.verdict("sensitivity", ok, "stock gamma +%g%% gives a KE "
                    "difference of %.3g of max KE, detected by the tolerance "
                    "%.3g" % (100*PERTURB_GAMMA, dKE, TOL_KE["cluster"]),
                    value="%.3g" % dKE, target=">%.3g" % TOL_KE["cluster"])
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
