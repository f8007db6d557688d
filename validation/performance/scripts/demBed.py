#!/usr/bin/env python3
"""Throughput benchmark on the reference bed of /work/shared/bench/dem-bed
(README there): 5184 cohesive Hertz spheres of 20 um, DEM step 4e-8 s,
collapse from a lattice then packed, in one invocation:

  (a) engine:   granularCollisionDriver, collisionModel granularCollision
                (fluid step 200 DEM steps, 200 fixed sub-steps), collapse
                segment then packed segment of NSTEPS DEM steps each;
  (b) stock:    Debian's icoUncoupledKinematicParcelFoam on the reference's
                openfoam-stock case (pairCollision + pairSpringSliderDashpot,
                one sub-cycle per 4e-8 s step), the first STOCK_STEPS steps
                of the collapse (the stock figure of the README is the same
                window);
  (d) adaptive: (a) with adaptiveSubSteps (ADAPTIVE below), compared with
                (a): packing density at the end, CPU time saved;
  (c) LIGGGHTS: the reference's in.liggghts (Debian package liggghts,
                installed if missing), the two segments of NSTEPS steps.

Throughput is particle-steps per second of CPU time of the time loop (the
machine is shared: CPU time is the measure that does not depend on what
else runs): the driver's CPU time in evolve() for (a), OpenFOAM's
ExecutionTime between the first and the last step for (b), the LIGGGHTS
process's CPU time split over its two segments in the ratio of their "Loop
time" for (c). The wall-clock figures are printed too.

(a), (b) and (c) run again on 2 ranks (simple decomposition 2 1 1, mpirun
with mpi_yield_when_idle so that a waiting rank gives its core away on
this shared machine). Per core there: the particle-steps over the CPU time
summed over the ranks (engine: the driver's cpuSum; LIGGGHTS: mpirun's
children; stock: 2 x the master's ExecutionTime), and over 2 x the wall
time.

Peak memory: VmHWM of every rank, summed (the driver reads
/proc/self/status), over the particle count; and the engine's own data
(its 'DEM data ... bytes per particle at most' line: particles, list,
histories, halos, walls, start states), apart from the mesh and libraries.

Writes results.csv (quantity,value,target,unit,runtime_s, through the
validation kit bin/sgResults.py), prints PASS/FAIL per target
(engine/LIGGGHTS >= 1.5 on the packed phase serial, >= 1.5 per core on 2
ranks, engine/stock >= 20, the engine's own data <= 1000 B per particle
serial and on 2 ranks) and exits non-zero on a miss.

--quick (demBed/Alltest): the ratios measured side by side on short runs
(QUICK_STEPS per segment, QUICK_STOCK_STEPS of the stock run), serial only,
without the adaptive run, in a few seconds of CPU: engine/stock on the
collapse (>= 20), and engine/LIGGGHTS over both short segments (the bed is
still falling: the packed phase needs the full runs), an INFO line: a
speed ratio of short runs on a shared machine is a report, not a test.
"""
import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.environ.get("SPRAYGRANULE_DIR",
                                             os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")),
                                "bin"))
import demLog  # noqa: E402  (the driver's 'DEM t ...' lines)
import sgLog  # noqa: E402  (the engine's sub-step and OpenFOAM's time lines)
import sgResults  # noqa: E402  (the rows and verdict lines)

HERE = os.path.dirname(os.path.abspath(__file__))
BENCH = "/work/shared/bench/dem-bed"
ENGINE_CASE = os.path.join(HERE, "..", "demBed", "engine")

DT = 4e-8
NSUB = 200          # DEM steps per fluid step of the engine (8e-6 s)
NSTEPS = 20000      # DEM steps per segment (engine, LIGGGHTS)
STOCK_STEPS = 500   # DEM steps of the stock run
QUICK_STEPS = 2000  # --quick: DEM steps per segment (the bed still falls)
QUICK_STOCK_STEPS = 100
NPART = 5184

# Adaptive sub-steps (item 5): bounds and resolution
ADAPTIVE = dict(minSubSteps=10, maxSubSteps=1000, rayleighFraction=0.3,
                collisionResolutionSteps=20)

TOL_PACKING = 0.01  # relative change of the final packing density

TARGET_LIGGGHTS = 1.5     # issue 16: engine >= 1.5x LIGGGHTS per core, packed
TARGET_LIGGGHTS_2 = 1.5   # the same per core on 2 ranks
MPIRUN = ["mpirun", "--allow-run-as-root", "--mca", "mpi_yield_when_idle",
          "1", "-np", "2"]
TARGET_STOCK = 20.0
TARGET_DEM_BYTES = 1000.0  # issue 16: the DEM's own data <= 1 kB per particle

# Figures of the reference README (same machine type), used when LIGGGHTS
# cannot run here
README_LIGGGHTS = {"collapse": 1.2e7, "packed": 6.8e6}


def sh(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        return subprocess.run(cmd, cwd=cwd, stdout=f,
                              stderr=subprocess.STDOUT).returncode


def positions(run_dir):
    subprocess.run([sys.executable, os.path.join(BENCH, "genpos.py")],
                   cwd=run_dir, stdout=subprocess.DEVNULL, check=True)


def run_engine(out, adaptive=False, nProcs=1):
    d = os.path.join(out, "engine" + ("Adaptive" if adaptive else "")
                     + ("_np%d" % nProcs if nProcs > 1 else ""))
    if os.path.exists(d):
        shutil.rmtree(d)
    shutil.copytree(ENGINE_CASE, d)
    positions(d)
    shutil.copy(os.path.join(d, "kinematicCloudPositions"),
                os.path.join(d, "constant"))
    kcp = os.path.join(d, "constant", "kinematicCloudProperties")
    s = open(kcp).read()
    s = s.replace("@COLLISIONMODEL@", "granularCollision")
    if adaptive:
        s = (s.replace("@MINSUB@", str(ADAPTIVE["minSubSteps"]))
             .replace("@MAXSUB@", str(ADAPTIVE["maxSubSteps"]))
             .replace("@ADAPTIVE@", "yes")
             .replace("@RAYLEIGH@", str(ADAPTIVE["rayleighFraction"]))
             .replace("@CRS@", str(ADAPTIVE["collisionResolutionSteps"])))
    else:
        s = (s.replace("@MINSUB@", str(NSUB)).replace("@MAXSUB@", str(NSUB))
             .replace("@ADAPTIVE@", "no").replace("@RAYLEIGH@", "0.2")
             .replace("@CRS@", "50"))
    open(kcp, "w").write(s)
    cd = os.path.join(d, "system", "controlDict")
    s = open(cd).read()
    s = (s.replace("@ENDTIME@", repr(2*NSTEPS*DT))
         .replace("@DELTAT@", repr(NSUB*DT)))
    open(cd, "w").write(s)
    if sh(["blockMesh"], d, "log.blockMesh"):
        return None
    cmd = ["granularCollisionDriver"]
    if nProcs > 1:
        if sh(["decomposePar"], d, "log.decomposePar"):
            return None
        cmd = MPIRUN + cmd + ["-parallel"]
    t0 = time.time()
    rc = sh(cmd, d, "log.run")
    wall = time.time() - t0
    # Peak resident memory, summed over the ranks (the driver's VmHWM)
    hwm = [float(m.group(1))*1024.0 for m in
           (re.match(r"^VmHWM (\d+) kB", l)
            for l in open(os.path.join(d, "log.run"))) if m]
    rss = hwm[-1] if hwm else float("nan")
    # The engine's own data (particles, lists, histories, halos, walls, start
    # states) at its largest, per particle (of the master's, on 2 ranks)
    dem = [float(m.group(1)) for m in
           (re.search(r"DEM data ([0-9.eE+-]+) bytes per particle", l)
            for l in open(os.path.join(d, "log.run"))) if m]
    demBytes = dem[-1] if dem else float("nan")
    # evolveCpu: the largest rank's; cpuSum: all ranks'
    rows = [(r["t"], r["parcels"], r["KE"], r["contacts"], r["xMean"][2],
             r["evolve"], r["cpuSum"])
            for r in demLog.read(os.path.join(d, "log.run"),
                                 need=("xMean", "evolve", "cpuSum"))]
    nFluid = NSTEPS//NSUB
    if rc or len(rows) != 2*nFluid:
        print("engine run failed (rc %d, %d steps), see %s/log.run"
              % (rc, len(rows), d))
        return None
    n = rows[0][1]
    tCollapse = rows[nFluid - 1][6]
    tPacked = rows[-1][6] - tCollapse
    wCollapse = rows[nFluid - 1][5]
    wPacked = rows[-1][5] - wCollapse
    # Per core: over the CPU time summed over the ranks, and over the
    # ranks' wall time
    return dict(
        collapse=n*NSTEPS/tCollapse, packed=n*NSTEPS/tPacked,
        collapseWall=n*NSTEPS/(nProcs*wCollapse),
        packedWall=n*NSTEPS/(nProcs*wPacked),
        cpu=rows[-1][6],
        nSub=sum(sgLog.values(os.path.join(d, "log.run"), "demSubSteps")),
        wall=wall, rss=rss, demBytes=demBytes, n=n,
        KE=(rows[nFluid - 1][2], rows[-1][2]),
        contacts=(rows[nFluid - 1][3], rows[-1][3]),
        zMean=(rows[nFluid - 1][4], rows[-1][4]))


def run_stock(out, nProcs=1):
    d = os.path.join(out, "stock" + ("_np%d" % nProcs if nProcs > 1 else ""))
    if os.path.exists(d):
        shutil.rmtree(d)
    shutil.copytree(os.path.join(BENCH, "openfoam-stock"), d)
    positions(d)
    shutil.copy(os.path.join(d, "kinematicCloudPositions"),
                os.path.join(d, "constant"))
    cd = os.path.join(d, "system", "controlDict")
    s = open(cd).read()
    s = re.sub(r"endTime\s+[^;]+;", "endTime %r;" % (STOCK_STEPS*DT), s,
               count=1)
    open(cd, "w").write(s)
    if sh(["blockMesh"], d, "log.blockMesh"):
        return None
    cmd = ["icoUncoupledKinematicParcelFoam"]
    if nProcs > 1:
        if sh(["decomposePar"], d, "log.decomposePar"):
            return None
        cmd = MPIRUN + cmd + ["-parallel"]
    t0 = time.time()
    rc = sh(cmd, d, "log.run")
    wall = time.time() - t0
    log = os.path.join(d, "log.run")
    tt = list(zip(sgLog.values(log, "cpu"), sgLog.values(log, "clock")))
    times = [t[0] for t in tt]
    if rc or len(times) < STOCK_STEPS:
        print("stock run failed (rc %d), see %s/log.run" % (rc, d))
        return None
    # ExecutionTime is the CPU time of the (master) process, ClockTime the
    # wall time
    loop = times[-1] - times[0]
    loopWall = max(tt[-1][1] - tt[0][1], 1)
    return dict(collapse=NPART*(len(times) - 1)/(nProcs*loop),
                collapseWall=NPART*(len(times) - 1)/(nProcs*loopWall),
                wall=wall)


def run_liggghts(out, nProcs=1):
    exe = shutil.which("liggghts")
    if not exe:
        print("liggghts not found: apt-get install -y liggghts")
        subprocess.run(["apt-get", "install", "-y", "liggghts"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        exe = shutil.which("liggghts")
    if not exe:
        return None
    d = os.path.join(out, "liggghts" + ("_np%d" % nProcs if nProcs > 1
                                         else ""))
    if os.path.exists(d):
        shutil.rmtree(d)
    os.makedirs(d)
    shutil.copy(os.path.join(BENCH, "in.liggghts"), d)
    positions(d)
    t0 = time.time()
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cmd = [exe, "-in", "in.liggghts", "-var", "dt", repr(DT),
           "-var", "nsteps", str(NSTEPS)]
    if nProcs > 1:
        cmd = MPIRUN + cmd
    rc = sh(cmd, d, "log.run")
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (ru1.ru_utime + ru1.ru_stime) - (ru0.ru_utime + ru0.ru_stime)
    wall = time.time() - t0
    loops = [(float(m.group(1)), int(m.group(2)), int(m.group(3))) for m in
             (re.match(r"^Loop time of (\S+) on %d procs for (\d+) steps "
                       r"with (\d+) atoms" % nProcs, l)
              for l in open(os.path.join(d, "log.run"))) if m]
    if rc or len(loops) != 2:
        print("liggghts run failed (rc %d), see %s/log.run" % (rc, d))
        return None
    # LIGGGHTS reports wall time per segment; its CPU time is the
    # process's (all ranks', mpirun's children; set-up is a few hundredths
    # of a second), split between the segments in the ratio of their wall
    # times
    cw = cpu/(loops[0][0] + loops[1][0])
    return dict(collapse=loops[0][2]*loops[0][1]/(cw*loops[0][0]),
                packed=loops[1][2]*loops[1][1]/(cw*loops[1][0]),
                collapseWall=loops[0][2]*loops[0][1]/(nProcs*loops[0][0]),
                packedWall=loops[1][2]*loops[1][1]/(nProcs*loops[1][0]),
                wall=wall)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(HERE, "..", "run",
                                                  "demBed"))
    ap.add_argument("--csv", default=os.path.join(HERE, "..", "demBed",
                                                  "results.csv"))
    ap.add_argument("--quick", action="store_true",
                    help="short runs, serial, no adaptive run (Alltest)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    global NSTEPS, STOCK_STEPS
    if args.quick:
        NSTEPS, STOCK_STEPS = QUICK_STEPS, QUICK_STOCK_STEPS
    res = sgResults.Results(args.csv, value="%.6g", runtime="%.1f")

    e = run_engine(args.out)
    a = None if args.quick else run_engine(args.out, adaptive=True)
    s = run_stock(args.out)
    lg = run_liggghts(args.out)
    # The same on 2 ranks, in the same invocation
    e2 = s2 = lg2 = None
    if not args.quick:
        e2 = run_engine(args.out, nProcs=2)
        s2 = run_stock(args.out, nProcs=2)
        lg2 = run_liggghts(args.out, nProcs=2)
    lgSource = "measured"
    if lg is None:
        lg = dict(README_LIGGGHTS, wall=0, collapseWall=0, packedWall=0)
        lgSource = "README figures (LIGGGHTS did not run here)"

    if e is None or s is None or (a is None and not args.quick):
        res.verdict("demBed", False, "a run failed (engine %s, adaptive %s, stock %s)"
                    % (e is not None, a is not None, s is not None))
        return 1

    # Packing: the bed's mass and cross-section are fixed, so its solid
    # fraction goes as 1/height and the relative change of the mean height
    # is the relative change of the packing density
    if a:
        dPacking = abs(a["zMean"][1] - e["zMean"][1])/e["zMean"][1]
        saving = 1 - a["cpu"]/e["cpu"]

    rEL = e["packed"]/lg["packed"]
    rES = e["collapse"]/s["collapse"]

    print("Reference bed, %d particles, DEM step %g s, serial" % (e["n"], DT))
    print("  engine   collapse %.3g, packed %.3g particle-steps/s/core "
          "(%d + %d steps, %.1f s wall)"
          % (e["collapse"], e["packed"], NSTEPS, NSTEPS, e["wall"]))
    print("           end of collapse: KE %.3g J, %d contacts, zMean %.3g m;"
          " end: KE %.3g J, %d contacts, zMean %.3g m"
          % (e["KE"][0], e["contacts"][0], e["zMean"][0], e["KE"][1],
             e["contacts"][1], e["zMean"][1]))
    print("  stock    collapse %.3g particle-steps/s/core (first %d steps, "
          "%.1f s wall)" % (s["collapse"], STOCK_STEPS, s["wall"]))
    print("  LIGGGHTS collapse %.3g, packed %.3g particle-steps/s/core (%s)"
          % (lg["collapse"], lg["packed"], lgSource))
    print("  per second of wall-clock time instead (load-dependent): engine "
          "%.3g / %.3g, stock %.3g, LIGGGHTS %.3g / %.3g"
          % (e["collapseWall"], e["packedWall"], s["collapseWall"],
             lg["collapseWall"], lg["packedWall"]))
    if a:
        print("  adaptive %d sub-steps instead of %d (resolution %d, %g t_R cap):"
              " CPU %.1f s instead of %.1f s (%.0f%% saved); end: %d contacts "
              "(fixed %d), zMean %.5g m (fixed %.5g m)"
              % (a["nSub"], e["nSub"], ADAPTIVE["collisionResolutionSteps"],
                 ADAPTIVE["rayleighFraction"], a["cpu"], e["cpu"], 100*saving,
                 a["contacts"][1], e["contacts"][1], a["zMean"][1],
                 e["zMean"][1]))
    print("  peak memory of the engine run %.3g MB, %.3g kB per particle "
          "(mostly OpenFOAM's mesh and libraries)"
          % (e["rss"]/1e6, e["rss"]/e["n"]/1e3))

    # A figure's row, or (text given) a target's line and row
    def out(q, v, t, u, rt, ok=None, text=None):
        if text is None:
            res.row(q, v, t, u, rt)
        else:
            res.verdict(q, ok, text, v, t, u, rt)

    out("engine_collapse", e["collapse"], "", "particle-steps/s/core", e["wall"])
    out("engine_packed", e["packed"], "", "particle-steps/s/core", e["wall"])
    out("stock_pairCollision_collapse", s["collapse"], "", "particle-steps/s/core", s["wall"])
    out("liggghts_collapse", lg["collapse"], "", "particle-steps/s/core", lg["wall"])
    out("liggghts_packed", lg["packed"], "", "particle-steps/s/core", lg["wall"])
    if args.quick:
        # The short runs end long before the bed is packed (a few hundred
        # contacts of the packed bed's 10000): their throughput over both
        # segments, against the packed phase's target
        both = lambda r: 2/(1/r["collapse"] + 1/r["packed"])
        rEarly = both(e)/both(lg)
        # a speed ratio in ./Alltest is a report, not a test (it moved
        # 0.77-1.3 with the machine's load); the target is the full run's
        res.info("ratio_engine_liggghts_early", rEarly,
                 "engine/LIGGGHTS over the first %d steps of the collapse, serial: %.3g (LIGGGHTS %s)"
                 % (2*NSTEPS, rEarly, lgSource),
                 "a speed ratio of short runs on a shared machine: reported; demBed/Allrun has the target",
                 "-", e["wall"] + lg["wall"])
    else:
        out("ratio_engine_liggghts_packed", rEL, ">= %g" % TARGET_LIGGGHTS, "-",
            e["wall"] + lg["wall"], rEL >= TARGET_LIGGGHTS,
            "engine/LIGGGHTS packed, serial: %.3g (target >= %g; LIGGGHTS %s)"
            % (rEL, TARGET_LIGGGHTS, lgSource))
    out("ratio_engine_liggghts_collapse", e["collapse"]/lg["collapse"], "", "-",
        e["wall"] + lg["wall"])
    out("ratio_engine_stock_collapse", rES, ">= %g" % TARGET_STOCK, "-",
        e["wall"] + s["wall"], rES >= TARGET_STOCK,
        "engine/stock pairCollision, collapse, serial: %.3g (target >= %g)"
        % (rES, TARGET_STOCK))
    out("engine_peak_memory_per_particle", e["rss"]/e["n"], "", "B", e["wall"])
    if args.quick:
        # the short runs hold a fraction of the packed bed's contacts
        out("engine_dem_data_per_particle", e["demBytes"], "", "B", e["wall"])
        return res.status()
    out("engine_dem_data_per_particle", e["demBytes"], "<= %g" % TARGET_DEM_BYTES, "B",
        e["wall"], e["demBytes"] <= TARGET_DEM_BYTES,
        "the engine's own data (particles, list, histories, walls, start states) at its "
        "largest: %.0f B per particle, serial (target <= %g B; the process's peak, mesh and "
        "libraries included: %.3g kB)" % (e["demBytes"], TARGET_DEM_BYTES, e["rss"]/e["n"]/1e3))
    out("engine_adaptive_cpu_saving", saving, "", "-", a["wall"])
    out("engine_adaptive_packing_change", dPacking, "<= %g" % TOL_PACKING, "-",
        a["wall"], dPacking <= TOL_PACKING,
        "adaptive sub-steps: packing density change %.3g against the fixed "
        "4e-8 s step (tolerance %g), %.0f%% CPU saved"
        % (dPacking, TOL_PACKING, 100*saving))

    if e2 is None:
        res.verdict("engine_np2", False, "the run failed")
        return 1
    print("Reference bed on 2 ranks (per core: CPU time summed over the "
          "ranks; wall: 2 x the wall time)")
    print("  engine   collapse %.3g, packed %.3g particle-steps/s/core "
          "(wall: %.3g / %.3g; %.1f s wall); end: KE %.3g J, %d contacts, "
          "zMean %.5g m (serial %d contacts, %.5g m)"
          % (e2["collapse"], e2["packed"], e2["collapseWall"],
             e2["packedWall"], e2["wall"], e2["KE"][1], e2["contacts"][1],
             e2["zMean"][1], e["contacts"][1], e["zMean"][1]))
    if s2:
        print("  stock    collapse %.3g particle-steps/s/core (wall %.3g)"
              % (s2["collapse"], s2["collapseWall"]))
    if lg2:
        print("  LIGGGHTS collapse %.3g, packed %.3g particle-steps/s/core "
              "(wall: %.3g / %.3g)" % (lg2["collapse"], lg2["packed"],
                                      lg2["collapseWall"], lg2["packedWall"]))
    print("  peak memory: engine serial %.3g kB per particle, 2 ranks %.3g "
          "kB per particle (VmHWM summed over the ranks)"
          % (e["rss"]/e["n"]/1e3, e2["rss"]/e2["n"]/1e3))
    out("engine_np2_collapse", e2["collapse"], "", "particle-steps/s/core", e2["wall"])
    out("engine_np2_packed", e2["packed"], "", "particle-steps/s/core", e2["wall"])
    out("engine_np2_packed_wall", e2["packedWall"], "", "particle-steps/s/core", e2["wall"])
    out("engine_np2_peak_memory_per_particle", e2["rss"]/e2["n"], "", "B", e2["wall"])
    out("engine_np2_dem_data_per_particle", e2["demBytes"], "<= %g" % TARGET_DEM_BYTES, "B",
        e2["wall"], e2["demBytes"] <= TARGET_DEM_BYTES,
        "the engine's own data at its largest on 2 ranks, halos included: %.0f B per own "
        "particle of rank 0 (target <= %g B)" % (e2["demBytes"], TARGET_DEM_BYTES))
    if s2:
        out("stock_pairCollision_np2_collapse", s2["collapse"], "",
            "particle-steps/s/core", s2["wall"])
        out("ratio_engine_stock_np2_collapse", e2["collapse"]/s2["collapse"], "",
            "-", e2["wall"] + s2["wall"])
    if lg2:
        rEL2 = e2["packed"]/lg2["packed"]
        rEL2w = e2["packedWall"]/lg2["packedWall"]
        out("liggghts_np2_collapse", lg2["collapse"], "", "particle-steps/s/core", lg2["wall"])
        out("liggghts_np2_packed", lg2["packed"], "", "particle-steps/s/core", lg2["wall"])
        out("ratio_engine_liggghts_np2_packed", rEL2, ">= %g" % TARGET_LIGGGHTS_2,
            "-", e2["wall"] + lg2["wall"], rEL2 >= TARGET_LIGGGHTS_2,
            "engine/LIGGGHTS packed, 2 ranks, per core: %.3g (target >= %g; "
            "per core of wall time %.3g)" % (rEL2, TARGET_LIGGGHTS_2, rEL2w))
        out("ratio_engine_liggghts_np2_packed_wall", rEL2w, "", "-", e2["wall"] + lg2["wall"])
        out("ratio_engine_liggghts_np2_collapse", e2["collapse"]/lg2["collapse"],
            "", "-", e2["wall"] + lg2["wall"])
    else:
        res.verdict("ratio_engine_liggghts_np2_packed", False, "LIGGGHTS did not run on 2 ranks")
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
