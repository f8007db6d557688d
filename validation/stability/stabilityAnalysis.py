#!/usr/bin/env python3
"""Figures of the stability suite's runs (validation/stability/README.md).

    stabilityAnalysis.py OUT.csv ROW:CASEDIR [ROW:CASEDIR ...]

Each CASEDIR holds log.sprayGranuleFoam and 'runinfo' (exit code, wall
time). Prints one PASS/FAIL line per row and writes OUT.csv with the
project's columns (quantity,value,target,unit,runtime_s) first, one row per
case, then the figures and, for a failing row, why. Also
kineticEnergy.png (KE over the bound against time).

Kinetic-energy bound (derived in README.md):
    E_bound = sum_i [W_cap(r_i) + m_i v_int^2/2] + N_c W_coh
    W_cap   = (2 pi/3) r^2 sigma (1 + |cos Theta|)^2      (capillary well)
    W_coh   = largest release of a contact between the cohesive wells of
              omega in [omega_min, omega_max]; pure well: pi rBar omega h^2/5
              at h = 9 pi^2 rBar omega^2/Ebar^2
    N_c     = sum_i 1/(1 - cos a_i), sin a_i = r_min/(r_i + r_min)
    v_int   = D (c_f - c_inf)/(rho_l R_g), R_g = R0 (phi0/0.64)^(1/3)
"""
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import sgLog  # noqa: E402
import sgResults  # noqa: E402  (the validation kit: rows and verdict lines)

ALPHA_TOL = 1e-6      # the evaporation issue's bound on alpha
BALANCE_TOL = 1e-6    # liquid bookkeeping |V0 - Vevap - V|/V0


def fd(case, f, entry):
    """A dictionary entry's value (foamDictionary), or None."""
    try:
        out = subprocess.run(["foamDictionary", "-entry", entry, "-value", os.path.join(case, f)],
                             capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    v = out.stdout.strip()
    return v if out.returncode == 0 and v else None


def read_field(path):
    """Numbers of an ASCII OpenFOAM list file (scalars or vectors)."""
    txt = open(path).read()
    body = txt[txt.index("(", txt.index("}")) + 1: txt.rindex(")")]
    return [float(x) for x in body.replace("(", " ").replace(")", " ").split()]


def cohesion_release(rbar, ebar, omegas):
    """Largest energy a contact can release falling into a cohesive well:
    U_w(h) = -pi rBar w h^2 + (4/15) Ebar sqrt(rBar) h^(5/2); the contact
    sits at the equilibrium h_eq(w') of one cohesion value (or is new, h = 0)
    and falls to the minimum of another w."""
    def U(w, h):
        return -math.pi * rbar * w * h * h + 4.0 / 15.0 * ebar * math.sqrt(rbar) * h ** 2.5

    def heq(w):
        return 9 * math.pi ** 2 * rbar * w * w / ebar ** 2
    best = 0.0
    for w in omegas:
        for w0 in omegas:
            best = max(best, U(w, heq(w0)) - U(w, heq(w)), U(w, 0) - U(w, heq(w)))
    return best


def ke_bound(case):
    """The bound and its parts for a case, from its dictionaries."""
    kcp = "constant/kinematicCloudProperties"
    coll = fd(case, kcp, "subModels.collisionModel")
    law = ("subModels.granularCollisionCoeffs" if coll == "granularCollision"
           else "subModels.pairCollisionCoeffs.granularContactCoeffs")
    E = float(fd(case, kcp, law + ".E"))
    nu = float(fd(case, kcp, law + ".nu"))
    ow = float(fd(case, kcp, law + ".omegaWet"))
    od = float(fd(case, kcp, law + ".omegaDry"))
    rho_p = float(fd(case, kcp, "constantProperties.rho0"))
    sigma = float(fd(case, "constant/transportProperties", "sigma"))
    rho_l = float(fd(case, "constant/transportProperties", "water.rho"))
    theta = math.radians(float(fd(case, kcp, "subModels.particleForces.capillary.theta")))
    ev = "constant/evaporationProperties"
    D = float(fd(case, ev, "diffusionControlledCoeffs.D"))
    dc = float(fd(case, ev, "diffusionControlledCoeffs.cSurface")) - float(fd(case, ev, "diffusionControlledCoeffs.cInfinity"))
    R0 = float(fd(case, "system/setAlphaFieldDict", "radius"))
    # the particles: every positions file's count, the size from its injector
    radii = []
    for name in ("drop", "dropSmall"):
        pf = fd(case, kcp, "subModels.injectionModels.%s.positionsFile" % name)
        if not pf:
            continue
        d = float(fd(case, kcp, "subModels.injectionModels.%s.sizeDistribution.fixedValueDistribution.value" % name))
        n = len(read_field(os.path.join(case, "constant", pf.strip('"')))) // 3
        radii += [0.5 * d] * n
    N = len(radii)
    vol = sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii)
    phi0 = vol / (4.0 / 3.0 * math.pi * R0 ** 3)
    Rg = R0 * (min(phi0, 0.64) / 0.64) ** (1.0 / 3.0)
    v_int = D * dc / (rho_l * Rg)
    ebar = E / (1 - nu * nu)
    rmin, rmax = min(radii), max(radii)
    w_cap = sum(2 * math.pi / 3 * r * r * sigma * (1 + abs(math.cos(theta))) ** 2 for r in radii)
    w_int = sum(0.5 * rho_p * 4.0 / 3.0 * math.pi * r ** 3 * v_int ** 2 for r in radii)
    nc = sum(1.0 / (1 - math.cos(math.asin(rmin / (r + rmin)))) for r in radii)
    omegas = [min(ow, od) + k / 10.0 * abs(od - ow) for k in range(11)]
    w_coh = cohesion_release(0.5 * rmax, ebar, omegas)
    m_min = rho_p * 4.0 / 3.0 * math.pi * rmin ** 3
    return {
        "N": N, "phi0": phi0, "W_cap": w_cap, "W_int": w_int, "N_c": nc, "W_coh": w_coh,
        "bound": w_cap + w_int + nc * w_coh, "v_int": v_int, "collision": coll,
        # a lone particle given the capillary well and the interface speed
        "v_release": math.sqrt(2 * (2 * math.pi / 3 * rmin ** 2 * sigma * (1 + abs(math.cos(theta))) ** 2) / m_min + v_int ** 2),
    }


def parse(log):
    """Whole-run figures of the log: each line's fields from sgLog, and
    whether the run ended, its NaN lines and its FatalError's text."""
    out = {"KE": [], "t": [], "mass": [], "nCur": [], "overlap": 0.0, "speed": 0.0,
           "demStep": [], "injected": 0, "nan": 0, "fatal": "", "dried": False, "ended": False}
    t = 0.0
    ke_lin = 0.0
    fatal = []
    in_fatal = False
    with open(log, errors="replace") as f:
        for line in f:
            got = sgLog.fields(line)
            t = got.get("t", t)
            ke_lin = got.get("KElinear", ke_lin)
            if "KErot" in got:
                out["KE"].append(ke_lin + got["KErot"])
                out["t"].append(t)
            if "massCurrent" in got:
                out["mass"].append(got["massCurrent"])
            if "nCurrent" in got:
                out["nCur"].append(got["nCurrent"])
            if "overlap" in got:
                out["overlap"] = max(out["overlap"], got["overlap"])
                out["speed"] = max(out["speed"], got["speed"])
            out["demStep"] += got.get("demStep", [])
            out["injected"] += got.get("added", 0)
            out["dried"] = out["dried"] or "dry" in got
            if line.startswith("End"):
                out["ended"] = True
            if re.search(r"(?<![A-Za-z])(nan|-?inf)(?![A-Za-z])", line, re.I) and "=" in line:
                out["nan"] += 1
            if "FOAM FATAL" in line:
                in_fatal = True
            elif in_fatal:
                if line.strip().startswith("From ") or line.strip() == "FOAM exiting":
                    in_fatal = False
                elif line.strip():
                    fatal.append(line.strip())
    # the case's own paths say nothing in a table
    out["fatal"] = re.sub(r'"?/\S*/(run[^/]*)/[^/ ]+/', "", " ".join(fatal))
    return out


def analyse(row, case):
    info = dict(l.split(None, 1) for l in open(os.path.join(case, "runinfo")).read().splitlines() if l.strip())
    rc = int(info.get("rc", "1").split()[0])
    wall = float(info.get("wall", "0").split()[0])
    log = os.path.join(case, "log.sprayGranuleFoam")
    p = parse(log)
    rows = sgLog.read(log)
    b = ke_bound(case)
    res = {"case": row, "runtime_s": wall, "collision": b["collision"], "N": b["N"], "phi0": b["phi0"]}
    res["steps"] = len(rows)
    res["endTime"] = rows[-1]["t"] if rows else 0
    res["liquidLeft"] = rows[-1]["V"] / sgLog.initial_volume(rows) if rows else 1
    res["alphaMin"] = min((r.get("alphaMin", 0) for r in rows), default=float("nan"))
    res["alphaMax"] = max((r.get("alphaMax", 1) for r in rows), default=float("nan"))
    res["balanceMax"] = max((abs(r.get("balance", 1)) for r in rows), default=float("nan"))
    dts = [r["dt"] for r in rows if "dt" in r]
    res["dtMin"] = min(dts, default=float("nan"))
    res["dtMax"] = max(dts, default=float("nan"))
    res["dtMedian"] = sorted(dts)[len(dts) // 2] if dts else float("nan")
    res["demStepMin"] = min(p["demStep"], default=float("nan"))
    res["demStepMax"] = max(p["demStep"], default=float("nan"))
    res["injected"] = p["injected"]
    res["nMin"] = min(p["nCur"], default=0)
    res["nMax"] = max(p["nCur"], default=0)
    # through the box's walls (patch interaction escape): the only way out
    res["escaped"] = rows[-1].get("escaped", 0) if rows else 0
    escapedMass = rows[-1].get("escapedMass", 0.0) if rows else 0.0
    m = p["mass"]
    res["massDrift"] = (max(m) - min(m)) / max(m) if m else float("nan")
    res["KEmax"] = max(p["KE"], default=float("nan"))
    res["KEend"] = p["KE"][-1] if p["KE"] else float("nan")
    res["KEbound"] = b["bound"]
    res["KEratio"] = res["KEmax"] / b["bound"]
    res["W_cap"], res["W_int"], res["N_c"], res["W_coh"] = b["W_cap"], b["W_int"], b["N_c"], b["W_coh"]
    res["speedMax"] = p["speed"]
    res["v_release"] = b["v_release"]
    res["overlapMax"] = p["overlap"]
    res["nanLines"] = p["nan"]
    why = []
    stopped = bool(p["fatal"])
    if rc != 0 and not stopped:
        why.append("crashed or timed out (exit %d) without a FatalError" % rc)
    if stopped:
        # a stop with a message naming the parameter is the required behaviour
        # for a case that cannot be made stable: the row is then 'stopped'
        if "stabilityChecks" not in p["fatal"]:
            why.append("FatalError not from the stability checks: " + p["fatal"][:200])
    elif not (p["ended"] and p["dried"]):
        why.append("did not finish drying")
    if p["nan"]:
        why.append("%d log lines with nan/inf" % p["nan"])
    if not (res["alphaMin"] >= -ALPHA_TOL and res["alphaMax"] <= 1 + ALPHA_TOL):
        why.append("alpha in [%g, %g] beyond 1e-6" % (res["alphaMin"], res["alphaMax"]))
    if not (res["nMin"] + res["escaped"] == res["nMax"] == res["injected"] and res["injected"] == b["N"]):
        why.append("parcels %d..%d of %d injected (%d packed, %d escaped)"
                   % (res["nMin"], res["nMax"], res["injected"], b["N"], res["escaped"]))
    # the mass leaves with the escaped parcels only (the log's mass has ~15 digits)
    if not (m and abs(max(m) - min(m) - escapedMass) <= 1e-9 * max(m)):
        why.append("mass drift %g (%d escaped, %g kg)" % (res["massDrift"], res["escaped"], escapedMass))
    if not res["balanceMax"] < BALANCE_TOL:
        why.append("liquid bookkeeping %g > 1e-6" % res["balanceMax"])
    if not res["KEmax"] < res["KEbound"]:
        why.append("kinetic energy %.3g J > bound %.3g J (x%.2g)" % (res["KEmax"], res["KEbound"], res["KEratio"]))
    res["verdict"] = ("FAIL" if why else ("STOPPED" if stopped else "PASS"))
    res["why"] = "; ".join(why) if why else ("stopped: " + p["fatal"][:300] if stopped else "")
    res["_ke"] = (p["t"], p["KE"])
    return res


COLS = ["verdict", "collision", "N", "phi0", "steps", "endTime", "liquidLeft", "dtMin", "dtMedian", "dtMax",
        "demStepMin", "demStepMax", "injected", "nMin", "nMax", "escaped", "massDrift", "alphaMin", "alphaMax",
        "balanceMax", "KEmax", "KEend", "KEbound", "KEratio", "W_cap", "W_int", "N_c", "W_coh",
        "speedMax", "v_release", "overlapMax", "nanLines", "why"]


def main():
    out = sys.argv[1]
    results = []
    for arg in sys.argv[2:]:
        row, case = arg.split(":", 1)
        try:
            results.append(analyse(row, case))
        except Exception as e:  # a row whose case could not be read fails, with why
            results.append({"case": row, "verdict": "FAIL", "why": "analysis failed: %s" % e, "runtime_s": 0})
    # the README's table
    with open(os.path.splitext(out)[0] + ".md", "w") as f:
        f.write("| row | verdict | N | steps | t_end [ms] | CFD dt [s] min / median / max | DEM step [s] min / max "
                "| parcels (injected) | alpha min / max-1 | bookkeeping | KE max [J] | KE bound [J] | KE/bound "
                "| v max [m/s] | overlap max [r] | run time [s] | why |\n")
        f.write("|" + "---|" * 17 + "\n")
        for r in results:
            if "KEmax" not in r:
                f.write("| %s | FAIL |" % r["case"] + " |" * 14 + " %s |\n" % r["why"])
                continue
            f.write("| %s | %s | %d | %d | %.3f | %.2g / %.2g / %.2g | %.2g / %.2g | %d..%d (%d) | %.1e / %.1e "
                    "| %.1e | %.2e | %.2e | %.3g | %.2f | %.3f | %.0f | %s |\n" % (
                        r["case"], r["verdict"], r["N"], r["steps"], r["endTime"] * 1e3, r["dtMin"], r["dtMedian"],
                        r["dtMax"], r["demStepMin"], r["demStepMax"], r["nMin"], r["nMax"], r["injected"],
                        r["alphaMin"], r["alphaMax"] - 1, r["balanceMax"], r["KEmax"], r["KEbound"], r["KEratio"],
                        r["speedMax"], r["overlapMax"], r["runtime_s"], r["why"][:400]))
    # One line and one row per case (the validation kit), the figures in
    # the further columns; value 1 for a row that finished or stopped with
    # a message
    res = sgResults.Results(out, value="%.6g", runtime="%.1f", columns=COLS)
    for r in results:
        ok = r["verdict"] in ("PASS", "STOPPED")
        extra = {c: r.get(c, "") for c in COLS}
        extra["why"] = str(extra["why"]).replace('"', "'")
        if not ok:
            text = r["why"]
        else:
            text = ("%s; KE %.3g of the bound %.3g J; dt %.3g..%.3g s, DEM step %.3g..%.3g s; "
                    "%d parcels kept, %d escaped through the box; alpha [%.2g, 1%+.2g]; bookkeeping %.2g (tolerances: alpha 1e-6, "
                    "balance 1e-6, KE < bound, count and mass exact)%s" % (
                        "finished" if r["verdict"] == "PASS" else "stopped with a message",
                        r["KEratio"], r["KEbound"], r["dtMin"], r["dtMax"], r["demStepMin"], r["demStepMax"],
                        r["nMin"], r["escaped"], r["alphaMin"], r["alphaMax"] - 1, r["balanceMax"],
                        ("; " + r["why"][:160]) if r["verdict"] == "STOPPED" else ""))
        res.verdict("stable_" + r["case"], ok, text, value=int(ok), target="1",
                    runtime=float(r.get("runtime_s", 0)), **extra)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 5))
        for i, r in enumerate(results):
            if "_ke" in r and r["_ke"][0]:
                t, ke = r["_ke"]
                ax.semilogy([x * 1e3 for x in t], [max(k / r["KEbound"], 1e-12) for k in ke], label=r["case"],
                            ls=("-", "--", ":")[(i // 10) % 3])
        ax.axhline(1, color="k", ls="--", lw=1)
        ax.set_xlabel("t [ms]")
        ax.set_ylabel("particle kinetic energy / bound")
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(os.path.join(os.path.dirname(os.path.abspath(out)), "kineticEnergy.png"), dpi=110)
    except ImportError:
        pass
    return res.status()


if __name__ == "__main__":
    sys.exit(main())
