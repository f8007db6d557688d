#!/usr/bin/env python3
"""Plots of granuleAnalysis output (python3-matplotlib, headless).

    plotGranuleAnalysis.py <dir>               <dir>/profile.png from
                                               profile.csv, particles.csv,
                                               summary.csv
    plotGranuleAnalysis.py --series <csv>      packingDensity.png next to
                                               timeSeries.csv (>= 2 rows)
    plotGranuleAnalysis.py --dat <dat>         packingDensity.png next to the
                                               packingDensity cloud function's
                                               packingDensity.dat

The profile plot shows the local solid fraction V_p/V_voronoi (the inverse
of the paper's local porosity) per particle against its distance from the
centre of mass (grey dots; wall-cut cells left out), the shell values
(line), the dense-shell threshold and the core and outer radii.
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plot_profile(folder):
    prof = read_csv(os.path.join(folder, "profile.csv"))
    summ = read_csv(os.path.join(folder, "summary.csv"))[0]
    parts = read_csv(os.path.join(folder, "particles.csv"))
    um = 1e6

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    pr = [float(p["radius"]) * um for p in parts if p["boundary"] == "0"]
    ps = [float(p["localSolidFraction"]) for p in parts
          if p["boundary"] == "0"]
    ax.plot(pr, ps, ".", color="0.75", ms=2, label="particles (interior)")
    r = [float(p["rMid"]) * um for p in prof if int(p["nParticles"]) > 0]
    s = [float(p["solidFraction"]) for p in prof if int(p["nParticles"]) > 0]
    ax.plot(r, s, "o-", color="C0", label="shells (sum Vp / sum Vvor)")
    thr = float(summ["threshold"]) * float(summ["phiRef"])
    ax.axhline(thr, color="C3", ls="--", lw=1,
               label="threshold %.2f" % thr)
    core = float(summ["coreRadius"]) * um
    outer = float(summ["outerRadius"]) * um
    if core > 0:
        ax.axvspan(0, core, color="C2", alpha=0.15, label="porous core")
    ax.axvspan(core, outer, color="C0", alpha=0.08, label="dense shell")
    ax.set_xlim(0, outer * 1.05)
    ax.set_ylim(0, 1)
    ax.set_xlabel("distance from centre of mass [um]")
    ax.set_ylabel("local solid fraction Vp/Vvoronoi [-]")
    label = summ["time"]
    try:
        label = "t = %g s" % float(label)
    except ValueError:
        pass
    ax.set_title("%s: N = %s, packing density %.4f"
                 % (label, summ["nParticles"],
                    float(summ["packingDensity"])))
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "profile.png"), dpi=120)


def read_dat(path):
    """Rows of the packingDensity cloud function's whitespace table."""
    names = ["time", "nParticles", "packingDensity", "hullVolume",
             "particleVolume", "outerRadius", "coreRadius", "shellThickness"]
    rows = []
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                rows.append(dict(zip(names, line.split())))
    return rows


def plot_series(path):
    rows = read_dat(path) if path.endswith(".dat") else read_csv(path)
    if len(rows) < 2:
        return
    t = [float(r["time"]) for r in rows]
    phi = [float(r["packingDensity"]) for r in rows]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(t, phi, "o-")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("packing density [-]")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(os.path.dirname(path), "packingDensity.png"),
                dpi=120)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] in ("--series", "--dat"):
        plot_series(sys.argv[2])
    elif len(sys.argv) == 2:
        plot_profile(sys.argv[1])
    else:
        sys.exit(__doc__)
