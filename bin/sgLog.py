#!/usr/bin/env python3
"""Read a sprayGranuleFoam log (no OpenFOAM needed): the one reader of the
solver's lines for the validation scripts.

fields(line): the figures one line gives, by key ({} for any other line):
    t, dt                       'Time = ', 'deltaT = '
    alphaMin, alphaMax          'Phase-1 volume fraction ...'
    V, dV, Vevap, balance       'Evaporation: liquid volume ...'
    nParcels, mass              'Cloud <name>: <n> parcels, mass <kg> kg'
    cloudWall, cloudCpu         'Cloud wall time ...'
    cpu, clock                  'ExecutionTime = ... ClockTime = ...'
    nCurrent, massCurrent, KElinear, KErot   the cloud's own info()
    added                       'Added <n> new parcels' (the injection)
    escaped, escapedMass        the patch interaction's '- escape = <n>, <kg>'
                                (cumulative; in read() summed over the
                                system and patch lines of a step)
    demSubSteps, demStep, contacts   the engine's 'granularCollision: <n>
                                sub-steps of <s> [to <s>] s, <n> contacts'
                                (demStep a list: the smallest and largest)
    demStep                     the pair path's '... collision step <s>'
    overlap, speed              'Stability: max overlap h/r = ..., max parcel speed ...'
    Pfluid, Pparticles, Ptotal  'Momentum: fluid (...) particles (...) total (...)'
    Lfluid, Lparticles, Ltotal, Lscale   'Angular momentum: ... scale <s>'
    dry                         '... the granule is dry ...'
    drift, spin, rmsSpeed, rmsResidual, p99Speed, maxSpeed
                                'Granule motion: N ..., drift <m/s>, spin <rad/s>, ...'
                                (controlDict motionReport)
values(path, key): every value of one key, line by line.
read(path, need): one row per time step ('Time = ' starts one): the fields
of its lines (alpha: min and max over them, added: summed, a repeated
field: the last, demStep: all of them); only the steps that have every key
of need (default: the liquid volume, i.e. a step that ran to its report).

    python3 bin/sgLog.py log.sprayGranuleFoam > history.csv
    python3 bin/sgLog.py log.sprayGranuleFoam --sum added      # parcels injected
    python3 bin/sgLog.py log.sprayGranuleFoam --first added    # the first injection
"""
import re
import sys

NUM = r"([-+0-9.eE]+|nan|-?inf)"
VEC = r"\(" + NUM + " " + NUM + " " + NUM + r"\)"


def _vec(m, i):
    return [float(x) for x in m.groups()[3 * i:3 * i + 3]]


def fields(line):
    """The figures of one log line, by key ({} for any other line, and for a
    line cut short: a run killed while it printed)"""
    try:
        return _fields(line)
    except (ValueError, IndexError):
        return {}


def _fields(line):
    if line.startswith("Time = "):
        return {"t": float(line.split()[2])}
    if line.startswith("deltaT = "):
        return {"dt": float(line.split()[2])}
    if line.startswith("Phase-1 volume fraction"):
        m = re.search(r"Min\(\S+\) = " + NUM + r"\s+Max\(\S+\) = " + NUM, line)
        return {"alphaMin": float(m.group(1)), "alphaMax": float(m.group(2))} if m else {}
    if line.startswith("Evaporation: liquid volume"):
        m = re.search(r"liquid volume = " + NUM + r" m\^3, evaporated this step = "
                      + NUM + r", in total = " + NUM + r", balance error = " + NUM, line)
        return dict(zip(("V", "dV", "Vevap", "balance"), map(float, m.groups()))) if m else {}
    if line.startswith("Cloud ") and "parcels" in line:
        out = {}
        m = re.search(r": (\d+) parcels", line)
        if m:
            out["nParcels"] = int(m.group(1))
        m = re.search(r"parcels, mass " + NUM + " kg", line)
        if m:
            out["mass"] = float(m.group(1))
        return out
    if line.startswith("Cloud wall time "):
        w = line.split()
        out = {"cloudWall": float(w[3])}
        if len(w) > 7 and w[5] == "CPU":
            out["cloudCpu"] = float(w[7])
        return out
    if line.startswith("ExecutionTime = "):
        w = line.split()
        out = {"cpu": float(w[2])}
        if len(w) > 6 and w[4] == "ClockTime":
            out["clock"] = float(w[6])
        return out
    # The cloud's info() (KinematicCloud, CollidingCloud), indented
    if "Linear kinetic energy" in line:
        return {"KElinear": float(line.split("=")[1])}
    if "Rotational kinetic energy" in line:
        return {"KErot": float(line.split("=")[1])}
    if "Current mass in system" in line:
        return {"massCurrent": float(line.split("=")[1])}
    if "Current number of parcels" in line:
        return {"nCurrent": int(line.split("=")[1])}
    m = re.match(r"\s+- escape\s.*= (\d+), " + NUM, line)
    if m:
        return {"escaped": int(m.group(1)), "escapedMass": float(m.group(2))}
    if line.startswith("Stability: max overlap"):
        m = re.search(r"h/r = " + NUM + r", max parcel speed " + NUM, line)
        return {"overlap": float(m.group(1)), "speed": float(m.group(2))} if m else {}
    # The pair path's sub-cycle choice (and its warning), granularContactCoeffs
    if "collision step" in line:
        m = re.search(r"collision step " + NUM, line)
        return {"demStep": [float(m.group(1))]} if m else {}
    if re.search(r"sub-steps of " + NUM, line):
        m = re.search(r"(?:(\d+) )?sub-steps of " + NUM + r"(?: to " + NUM + r")?(?: s, (\d+) contacts)?", line)
        out = {"demStep": [float(m.group(2))] + ([float(m.group(3))] if m.group(3) else [])}
        if m.group(1):
            out["demSubSteps"] = int(m.group(1))
        if m.group(4):
            out["contacts"] = int(m.group(4))
        return out
    w = line.split()
    if len(w) > 3 and w[0] == "Added" and w[2:4] == ["new", "parcels"]:
        return {"added": int(w[1])}
    if "the granule is dry" in line:
        return {"dry": 1}
    if line.startswith("Granule motion:"):
        m = re.search(r"drift " + NUM + r" m/s, spin " + NUM + r" rad/s, rms speed " + NUM
                      + r" m/s, rms residual " + NUM + r" m/s, p99 speed " + NUM
                      + r" m/s, max speed " + NUM, line)
        return dict(zip(("drift", "spin", "rmsSpeed", "rmsResidual", "p99Speed", "maxSpeed"),
                        map(float, m.groups()))) if m else {}
    if line.startswith("Momentum: fluid"):
        m = re.match(r"Momentum: fluid " + VEC + " particles " + VEC + " total " + VEC, line)
        return {"Pfluid": _vec(m, 0), "Pparticles": _vec(m, 1), "Ptotal": _vec(m, 2)} if m else {}
    if line.startswith("Angular momentum:"):
        m = re.match(r"Angular momentum: fluid " + VEC + " particles " + VEC + " total " + VEC
                     + " scale " + NUM, line)
        return {"Lfluid": _vec(m, 0), "Lparticles": _vec(m, 1), "Ltotal": _vec(m, 2),
                "Lscale": float(m.group(10))} if m else {}
    return {}


def read(path, need=("V",)):
    """One dictionary per time step that has every key of need"""
    rows = []
    cur = {}

    def close():
        if "t" in cur and all(k in cur for k in need):
            rows.append(cur)

    with open(path, errors="replace") as f:
        for line in f:
            got = fields(line)
            if "t" in got:
                close()
                cur = got
                continue
            for k, v in got.items():
                if k == "alphaMin":
                    cur[k] = min(cur.get(k, 1e300), v)
                elif k == "alphaMax":
                    cur[k] = max(cur.get(k, -1e300), v)
                elif k in ("added", "escaped", "escapedMass", "demStep"):
                    cur[k] = cur.get(k, [] if k == "demStep" else 0) + v
                else:
                    cur[k] = v
    close()
    return rows


def values(path, key):
    """Every value of one key, line by line (demStep: flattened)"""
    out = []
    with open(path, errors="replace") as f:
        for line in f:
            v = fields(line).get(key)
            if v is not None:
                out += v if key == "demStep" else [v]
    return out


def initial_volume(rows):
    """Liquid volume before the first step (the bookkeeping's V0)."""
    r = rows[0]
    return r["V"] + r["Vevap"]


if __name__ == "__main__":
    if len(sys.argv) > 3 and sys.argv[2] in ("--sum", "--first"):
        # over every line of the log (0 / nothing where none has the key)
        v = values(sys.argv[1], sys.argv[3])
        print(sum(v) if sys.argv[2] == "--sum" else (v[0] if v else ""))
        sys.exit(0)
    rows = read(sys.argv[1])
    keys = ["t", "dt", "V", "dV", "Vevap", "balance", "alphaMin", "alphaMax", "nParcels", "mass", "cloudWall", "cloudCpu", "cpu"]
    print(",".join(keys))
    for r in rows:
        print(",".join(str(r.get(k, "")) for k in keys))
