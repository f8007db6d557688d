#!/usr/bin/env python3
"""Serial against parallel runs of the fast DEM engine granularCollision
(see Alltest for the case). The bed case is validation/performance/demBed/
engine with 512 particles instead of 5184.

Usage: engineParallel.py --work DIR [--steps N] [--np 2,4] [--csv FILE [--append]]
Prints one PASS/FAIL line per check and exits 1 when one fails; with --csv
also writes each check's row (quantity,value,target,unit,runtime_s), through
the validation kit (bin/sgResults.py); --append adds them to FILE.
"""
import argparse
import math
import os
import random
import re
import shutil
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.environ.get("SPRAYGRANULE_DIR",
                                             os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")),
                                "bin"))
import demLog  # noqa: E402  (the driver's 'DEM t ...' lines)
import sgResults  # noqa: E402  (the rows and verdict lines)

# The rows and lines of this run (main sets the file)
res = sgResults.Results(None)

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(HERE, "..", "performance", "demBed", "engine")

DT = 4e-8           # DEM step [s]
NSUB = 200          # DEM steps per fluid step
D = 2e-5            # particle diameter [m]
RHO = 2000.0

# Tolerances. Serial and parallel runs sum a particle's contact forces in
# another order: they differ by round-off, which the contacts of a
# collapsing bed amplify
# amplify. Before the cluster hits the floor (STEPS_MID) they must agree
# closely; after it (it shatters) within a factor of the differences that a
# round-off sized shift of the serial run's positions makes
STEPS_MID = 8000        # DEM steps before the floor impact (at ~8300)
TOL_POSITION = 1e-6     # largest position difference before it [d]
TOL_CONTACTS = 0        # largest contact count difference before it
TOL_KE = 1e-9           # largest relative kinetic energy difference before
TOL_ROUNDOFF = 10       # after it: at most this times the shifted run's
TOL_MASS = 1e-12        # relative total mass change


def lattice(shift=0.0):
    """A cohesive cluster: 8x8x8 sc lattice of spacing d, +-0.5 nm jitter
    (about half the neighbour pairs overlap, by up to 3 times the cohesive
    equilibrium overlap, 0.37 nm: they stick), centred in
    x, y and straddling z = 300 um (the 2-rank processor boundary);
    shift moves every particle along x [m]."""
    rnd = random.Random(12345)
    a, j = D, 0.5e-9
    x0 = 200e-6 - 3.5*a
    z0 = 300e-6 - 3.5*a
    return [(x0 + a*i + rnd.uniform(-j, j) + shift,
             x0 + a*k + rnd.uniform(-j, j), z0 + a*m + rnd.uniform(-j, j))
            for m in range(8) for k in range(8) for i in range(8)]


COHESION_AREA = "current"   # --cohesionArea: the engine's eq. 9 area
ROTATION = "free"           # --rotation: the engine's particle rotation
ROLLING = ("none", None)    # --rollingResistance, --rollingFriction


def make_case(d, steps, nProcs, shift=0.0):
    if os.path.exists(d):
        shutil.rmtree(d)
    shutil.copytree(TEMPLATE, d)
    pts = lattice(shift)
    with open(os.path.join(d, "constant", "kinematicCloudPositions"), "w") as f:
        f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                "    class vectorField;\n    object kinematicCloudPositions;"
                "\n}\n\n%d\n(\n" % len(pts))
        for p in pts:
            f.write("(%.17e %.17e %.17e)\n" % p)
        f.write(")\n")
    kcp = os.path.join(d, "constant", "kinematicCloudProperties")
    s = open(kcp).read()
    s = (s.replace("@COLLISIONMODEL@", "granularCollision")
         .replace("@MINSUB@", str(NSUB)).replace("@MAXSUB@", str(NSUB))
         .replace("@ADAPTIVE@", "no").replace("@RAYLEIGH@", "0.2")
         .replace("@CRS@", "50").replace("U0              (0 0 -0.05);",
                                         "U0              (0 0 -0.5);"))
    # The pair law of the engine (its wall law keeps the present area) and
    # the rotation, where not the defaults
    extra = "".join("        %s    %s;\n" % kv for kv in
                    (("cohesionArea", COHESION_AREA), ("rotation", ROTATION),
                     ("rollingResistance", ROLLING[0]),
                     ("rollingFriction", ROLLING[1]))
                    if kv[1] not in ("current", "free", "none", None))
    if extra:
        head = "    granularCollisionCoeffs\n    {\n"
        assert head in s, "granularCollisionCoeffs not found in " + kcp
        s = s.replace(head, head + extra, 1)
    open(kcp, "w").write(s)
    cd = os.path.join(d, "system", "controlDict")
    s = open(cd).read()
    s = (s.replace("@ENDTIME@", repr(steps*DT))
         .replace("@DELTAT@", repr(NSUB*DT)))
    # Every fluid step: the first write identifies the particles
    s = re.sub(r"writeInterval\s+\d+;", "writeInterval   1;", s)
    s = re.sub(r"writePrecision\s+\d+;", "writePrecision  17;", s)
    open(cd, "w").write(s)
    n = {1: "1 1 1", 2: "1 1 2", 4: "2 1 2"}[nProcs]
    dp = os.path.join(d, "system", "decomposeParDict")
    s = open(dp).read()
    s = re.sub(r"numberOfSubdomains\s+\d+;", "numberOfSubdomains %d;" % nProcs,
               s)
    s = re.sub(r"n \([^)]*\);", "n (%s);" % n, s)
    open(dp, "w").write(s)
    return pts


def sh(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        return subprocess.run(cmd, cwd=cwd, stdout=f,
                              stderr=subprocess.STDOUT).returncode


def run(work, steps, nProcs, shift=0.0):
    d = os.path.join(work, "np%d" % nProcs + ("shifted" if shift else ""))
    pts = make_case(d, steps, nProcs, shift)
    if sh(["blockMesh"], d, "log.blockMesh"):
        res.verdict("engineParallel_np%d_blockMesh" % nProcs, False, "see %s" % d)
        return None
    cmd = ["granularCollisionDriver"]
    if nProcs > 1:
        if sh(["decomposePar"], d, "log.decomposePar"):
            res.verdict("engineParallel_np%d_decomposePar" % nProcs, False,
                        "see %s" % d)
            return None
        # Waiting ranks yield the core: the machine is shared, and 4
        # ranks on 2 cores would otherwise spin against each other
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe",
               "--mca", "mpi_yield_when_idle", "1", "-np",
               str(nProcs)] + cmd + ["-parallel"]
    t0 = time.time()
    rc = sh(cmd, d, "log.run")
    wall = time.time() - t0
    rows = [dict(t=r["t"], n=r["parcels"], KE=r["KE"], contacts=r["contacts"],
                 z=r["xMean"][2], cpu=r["evolveCpu"], mass=r["mass"])
            for r in demLog.read(os.path.join(d, "log.run"),
                                 need=("xMean", "evolveCpu", "mass"))]
    if rc or len(rows) != steps//NSUB:
        res.verdict("engineParallel_np%d_run" % nProcs, False,
                    "rc %d, %d of %d steps, see %s/log.run"
                    % (rc, len(rows), steps//NSUB, d))
        return None
    roots = ([d] if nProcs == 1 else
             [os.path.join(d, "processor%d" % p) for p in range(nProcs)])
    first, mid, last, crossed = {}, {}, {}, 0
    tEnd = "%g" % (steps*DT)
    tMid = "%g" % (STEPS_MID*DT)
    for proc, root in enumerate(roots):
        times = sorted((float(t), t) for t in os.listdir(root)
                       if re.match(r"^[0-9.e-]+$", t) and t != "0"
                       and os.path.isdir(os.path.join(root, t, "lagrangian")))
        if not times:
            continue
        # A processor with no parcel at the end writes no cloud then
        pick = [(first, times[0])]
        if times[-1][1] == tEnd:
            pick.append((last, times[-1]))
        pick += [(mid, t) for t in times if t[1] == tMid]
        for store, (_, name) in pick:
            c = os.path.join(root, name, "lagrangian", "kinematicCloud")
            x = vectors(os.path.join(c, "positions"))
            op = scalars(os.path.join(c, "origProcId"))
            oi = scalars(os.path.join(c, "origId"))
            for k in range(len(x)):
                store[(int(op[k]), int(oi[k]))] = x[k]
            if store is last and nProcs > 1:
                crossed += sum(1 for p in op if int(p) != proc)
    # Each particle by its lattice site (moved far less than the spacing
    # within the first fluid step)
    final, before = {}, {}
    for key, x in first.items():
        m = min(range(len(pts)), key=lambda q: dist(pts[q], x))
        final[m] = last.get(key)
        before[m] = mid.get(key)
    return dict(rows=rows, final=final, before=before, crossed=crossed,
                wall=wall, nLast=len(last), n=len(pts))


def body(path):
    text = open(path).read()
    i = text.find("// * * *")
    if i >= 0:
        text = text[text.find("\n", i) + 1:]
    text = re.sub(r"//.*", "", text).strip()
    m = re.match(r"(\d+)\s*\{(.*)\}", text, re.S)
    if m:
        return int(m.group(1)), m.group(2), True
    m = re.match(r"(\d+)\s*\((.*)\)", text, re.S)
    return (int(m.group(1)), m.group(2), False) if m else (0, "", False)


def vectors(path):
    n, s, uniform = body(path)
    v = [tuple(float(c) for c in t.split()) for t in
         re.findall(r"\(([^()]*)\)", s)]
    return v*n if uniform else v


def scalars(path):
    n, s, uniform = body(path)
    v = [float(c) for c in s.split()]
    return v*n if uniform else v


def dist(a, b):
    return math.sqrt(sum((a[i] - b[i])**2 for i in range(3)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--steps", type=int, default=16000)
    ap.add_argument("--np", default="2,4")
    ap.add_argument("--csv", default=None)
    ap.add_argument("--append", action="store_true",
                    help="add the rows to the --csv file")
    ap.add_argument("--cohesionArea", default="current",
                    choices=["current", "maximum"],
                    help="the engine's cohesion area (each contact's largest"
                    " overlap then travels with its records and halos)")
    ap.add_argument("--rotation", default="free", choices=["free", "none"],
                    help="the particles' rotation (none: translation only)")
    ap.add_argument("--rollingResistance", default="none",
                    choices=["none", "cohesion", "normal"],
                    help="the engine's rolling resistance (a model extension;"
                    " its torques on halo pairs are evaluated on both sides)")
    ap.add_argument("--rollingFriction", type=float, default=0.3,
                    help="mu_r of the rolling resistance")
    ap.add_argument("--prefix", default="engine",
                    help="name prefix of the checks")
    a = ap.parse_args()
    global COHESION_AREA, ROTATION, ROLLING
    COHESION_AREA = a.cohesionArea
    ROTATION = a.rotation
    if a.rollingResistance != "none":
        ROLLING = (a.rollingResistance, repr(a.rollingFriction))
    os.makedirs(a.work, exist_ok=True)
    global res
    res = sgResults.Results(a.csv, append=a.append, value="%.6g",
                            runtime="%.1f")

    ser = run(a.work, a.steps, 1)
    if ser is None:
        return 1

    def check(name, value, op, limit, what, runtime):
        res.check(name, value, op, limit, runtime=runtime,
                  text="%.4g %s (tolerance %s %g)" % (value, what, op, limit))

    n0 = ser["n"]
    m0 = ser["rows"][0]["mass"]
    zEnd = ser["rows"][-1]["z"]
    wallContacts = ser["rows"][-1]["contacts"]
    print("serial: %d parcels, %d DEM steps, %d contacts at the end, mean "
          "height %.4g m (from %.4g m), %.1f s wall"
          % (n0, a.steps, wallContacts, zEnd, 300e-6, ser["wall"]))
    nMid = STEPS_MID//NSUB

    def differences(par, early):
        """Largest contact count, relative kinetic energy and position [d]
        differences to serial: before the impact (early) or at the end"""
        rs, rp = ser["rows"], par["rows"]
        if early:
            rs, rp = rs[:nMid], rp[:nMid]
        dc = max(abs(x["contacts"] - y["contacts"]) for x, y in zip(rs, rp))
        dk = max(abs(x["KE"] - y["KE"])/max(x["KE"], 1e-300)
                 for x, y in zip(rs, rp))
        which = "before" if early else "final"
        dx = max((dist(ser[which][m], par[which][m])/D
                  if par[which].get(m) else float("inf"))
                 for m in ser[which])
        return dc, dk, dx

    # What round-off does here: the serial run again with every particle
    # moved by SHIFT (a few units in the last place of a position)
    SHIFT = 1e-19
    ctl = run(a.work, a.steps, 1, SHIFT)
    if ctl is None:
        return 1
    cc, ck, cx = differences(ctl, False)
    res.info(a.prefix + "_serialShifted_positionDifference", cx,
             "serial with every particle moved by %g d: at the end a contact "
             "count difference of %d, kinetic energy %.3g relative, positions "
             "%.3g d" % (SHIFT/D, cc, ck, cx),
             "the growth of a round-off difference: the scale of the end "
             "checks", runtime=ctl["wall"])

    for nProcs in [int(p) for p in a.np.split(",")]:
        par = run(a.work, a.steps, nProcs)
        tag = "np%d" % nProcs
        if par is None:
            continue
        rp = par["rows"]
        dn = max(abs(r["n"] - n0) for r in rp)
        dm = max(abs(r["mass"] - m0)/m0 for r in rp)
        print("%s: %.1f s wall (serial %.1f s)" % (tag, par["wall"],
                                                  ser["wall"]))
        check(a.prefix + "_%s_parcelCount" % tag, dn, "<=", 0,
              "largest |parcels - %d| over the %d fluid steps"
              % (n0, len(rp)), par["wall"])
        check(a.prefix + "_%s_particlesWritten" % tag, abs(par["nLast"] - n0), "<=",
              0, "|particles in the last written time - %d|" % n0,
              par["wall"])
        check(a.prefix + "_%s_mass" % tag, dm, "<=", TOL_MASS,
              "largest relative change of the total mass", par["wall"])
        check(a.prefix + "_%s_crossedProcessors" % tag, par["crossed"], ">", 0,
              "parcels at the end on another processor than they started",
              par["wall"])
        dc, dk, dx = differences(par, True)
        check(a.prefix + "_%s_contactsVsSerial" % tag, dc, "<=", TOL_CONTACTS,
              "largest contact count difference to serial over the first %d"
              " steps (%d contacts then)" % (STEPS_MID, ser["rows"][nMid - 1]
                                            ["contacts"]), par["wall"])
        check(a.prefix + "_%s_kineticEnergyVsSerial" % tag, dk, "<=", TOL_KE,
              "largest relative kinetic energy difference to serial over "
              "the first %d steps" % STEPS_MID, par["wall"])
        check(a.prefix + "_%s_positionVsSerial" % tag, dx, "<=", TOL_POSITION,
              "largest position difference to serial after %d steps [d]"
              % STEPS_MID, par["wall"])
        dc, dk, dx = differences(par, False)
        check(a.prefix + "_%s_positionVsSerialEnd" % tag, dx, "<=",
              TOL_ROUNDOFF*cx, "largest position difference to serial at "
              "the end, after the impact [d] (%d contacts then; tolerance: "
              "%g x the shifted serial run's)" % (ser["rows"][-1]["contacts"],
                                                 TOL_ROUNDOFF), par["wall"])
        check(a.prefix + "_%s_contactsVsSerialEnd" % tag, dc, "<=",
              max(TOL_ROUNDOFF*cc, 1), "largest contact count difference to "
              "serial over the whole run", par["wall"])
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
