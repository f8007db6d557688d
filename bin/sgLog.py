#!/usr/bin/env python3
"""Read a sprayGranuleFoam log into columns (no OpenFOAM needed).

Per time step: t, dt, liquid volume V, evaporated this step and in total,
balance error, min/max alpha, and (if a cloud is present) the parcel count,
their total mass and the wall and CPU time of the cloud so far.

    python3 bin/sgLog.py log.sprayGranuleFoam > history.csv
"""
import re
import sys

NUM = r"([-+0-9.eE]+|nan|-?inf)"


def read(path):
    rows = []
    cur = {}
    with open(path) as f:
        for line in f:
            if line.startswith("Time = "):
                if "t" in cur and "V" in cur:
                    rows.append(cur)
                cur = {"t": float(line.split()[2])}
            elif line.startswith("deltaT = "):
                cur["dt"] = float(line.split()[2])
            elif line.startswith("Phase-1 volume fraction"):
                m = re.search(r"Min\(\S+\) = " + NUM + r"\s+Max\(\S+\) = " + NUM, line)
                if m:
                    cur["alphaMin"] = min(cur.get("alphaMin", 1e300), float(m.group(1)))
                    cur["alphaMax"] = max(cur.get("alphaMax", -1e300), float(m.group(2)))
            elif line.startswith("Evaporation: liquid volume"):
                m = re.search(r"liquid volume = " + NUM + r" m\^3, evaporated this step = "
                              + NUM + r", in total = " + NUM + r", balance error = " + NUM, line)
                if m:
                    cur["V"], cur["dV"], cur["Vevap"], cur["balance"] = map(float, m.groups())
            elif line.startswith("Cloud ") and "parcels" in line:
                m = re.search(r": (\d+) parcels", line)
                if m:
                    cur["nParcels"] = int(m.group(1))
                m = re.search(r"parcels, mass " + NUM + " kg", line)
                if m:
                    cur["mass"] = float(m.group(1))
            elif line.startswith("Cloud wall time "):
                w = line.split()
                cur["cloudWall"] = float(w[3])
                if len(w) > 7 and w[5] == "CPU":
                    cur["cloudCpu"] = float(w[7])
            elif line.startswith("ExecutionTime"):
                cur["cpu"] = float(line.split()[2])
    if "t" in cur and "V" in cur:
        rows.append(cur)
    return rows


def initial_volume(rows):
    """Liquid volume before the first step (the bookkeeping's V0)."""
    r = rows[0]
    return r["V"] + r["Vevap"]


if __name__ == "__main__":
    rows = read(sys.argv[1])
    keys = ["t", "dt", "V", "dV", "Vevap", "balance", "alphaMin", "alphaMax", "nParcels", "mass", "cloudWall", "cloudCpu", "cpu"]
    print(",".join(keys))
    for r in rows:
        print(",".join(str(r.get(k, "")) for k in keys))
