#!/usr/bin/env python3
"""Fig. 4 of the paper: cross-sectional slabs, two particle diameters thick,
through the dry granules at omega_o = 150 kN/m^2, sigma0, omega_i/omega_o =
0, 0.5 and 1; below them the granules of the study that have a porous core.

    python3 fig4Slabs.py WORK

Renders each granule's slab with ParaView (granulePictures.py under pvbatch
and xvfb-run; the particles coloured by their Voronoi solid fraction) where
WORK/<granule>/postProcessing/granuleAnalysis/<t>/slab.png is missing, and
writes fig4_slabs.png here. Without pvbatch it says so and writes nothing.
"""
import csv
import glob
import os
import shutil
import subprocess
import sys

from paperStudies import CORE_MIN

PICTURES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../applications/utilities/"
                        "granuleAnalysis/granulePictures.py")
PAPER = ["wo150_r0_s1", "wo150_r0.5_s1", "wo150_r1_s1"]


def rendered(case):
    """The case's slab picture, of its last analysed time, or None"""
    found = glob.glob(os.path.join(case, "postProcessing", "granuleAnalysis", "*", "slab.png"))
    return max(found, key=lambda f: float(os.path.basename(os.path.dirname(f)))) if found else None


def slab(case):
    """The slab picture of the case's last analysed time (rendered if missing)"""
    if rendered(case):
        return rendered(case)
    with open(os.path.join(case, "log.granulePictures"), "w") as log:
        for _ in range(3):   # xvfb-run -a can race another X server starting
            if subprocess.call(["xvfb-run", "-a", "pvbatch", PICTURES, case], stdout=log,
                               stderr=subprocess.STDOUT) == 0:
                break
    return rendered(case)


def main():
    work = sys.argv[1]
    if not (shutil.which("pvbatch") and shutil.which("xvfb-run")):
        print("fig4Slabs: no pvbatch/xvfb-run (Debian paraview, xvfb): fig4_slabs.png not written")
        return 0
    rows = {r["name"]: r for r in csv.DictReader(open("granules.csv"))}
    cored = [n for n, r in sorted(rows.items(), key=lambda kv: float(kv[1]["Gamma"]))
             if "_seed" not in n and not n.endswith("_maximum")
             and float(r["coreRadius"]) >= CORE_MIN * float(r["outerRadius"])]
    panels = [[n for n in PAPER if n in rows], cored]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ncol = max(len(p) for p in panels)
    nrow = sum(1 for p in panels if p)
    fig, axs = plt.subplots(nrow, ncol, figsize=(3.2 * ncol, 3.5 * nrow), squeeze=False)
    status = 0
    row = 0
    for names in panels:
        if not names:
            continue
        for k in range(ncol):
            ax = axs[row][k]
            ax.axis("off")
            if k >= len(names):
                continue
            r = rows[names[k]]
            png = slab(os.path.join(work, names[k]))
            if not png:
                print("fig4Slabs: no slab for %s (see its log.granulePictures)" % names[k])
                status = 1
                continue
            ax.imshow(plt.imread(png))
            ax.set_title("%s\npacking %.3f, core/outer %.2f, $\\Gamma$ %.2g"
                         % (names[k], float(r["packing"]), float(r["coreRadius"]) / float(r["outerRadius"]),
                            float(r["Gamma"])), fontsize=7)
        row += 1
    fig.suptitle("fig. 4: slabs two particle diameters thick (colour: Voronoi solid fraction); top: the paper's "
                 "three, bottom: the study's granules with a porous core", fontsize=8)
    fig.tight_layout()
    fig.savefig("fig4_slabs.png", dpi=130)
    print("fig4Slabs: wrote fig4_slabs.png (%d + %d granules)" % (len(panels[0]), len(panels[1])))
    return status


if __name__ == "__main__":
    sys.exit(main())
