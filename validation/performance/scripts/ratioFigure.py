#!/usr/bin/env python3
"""ratioFigure.py RESULTS PNG TITLE: the ratios of a benchmark's results.csv
as points on a log axis, each target as a red mark with its direction, so
that a reader sees at a glance which ratio meets its target.

Ratios are the rows with unit '-' whose name contains 'ratio', '_over_' or
'Over'; the other rows (times, rates, bytes) stay in results.csv.
"""
import csv
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    path, png, title = argv[1:]
    rows = []
    for r in csv.DictReader(open(path)):
        name = r["quantity"]
        if r["unit"] != "-" or not re.search(r"ratio|_over_|Over", name):
            continue
        try:
            v = float(r["value"])
        except ValueError:
            continue
        m = re.match(r"\s*(<=|>=|<|>)\s*([0-9.eE+-]+)", r["target"] or "")
        rows.append((name, v, (m.group(1), float(m.group(2))) if m else None))
    if not rows:
        sys.exit("ratioFigure.py: no ratio rows in " + path)
    fig, ax = plt.subplots(figsize=(8, 0.45*len(rows) + 1.2))
    y = list(range(len(rows)))[::-1]
    for yi, (name, v, t) in zip(y, rows):
        ok = None
        if t:
            op, lim = t
            ok = {"<=": v <= lim, "<": v < lim, ">=": v >= lim, ">": v > lim}[op]
        colour = "tab:gray" if ok is None else ("tab:green" if ok else "tab:red")
        ax.plot([v], [yi], "o", color=colour, ms=8)
        ax.text(v, yi + 0.18, "%.3g" % v, ha="center", fontsize=8)
        if t:
            ax.plot([t[1], t[1]], [yi - 0.35, yi + 0.35], "r-", lw=2)
            ax.text(t[1], yi - 0.42, "target %s %g" % t, ha="center", va="top", fontsize=7,
                    color="r")
    ax.axvline(1, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_ylim(-0.8, len(rows) - 0.3)
    ax.set_yticks(y)
    ax.set_yticklabels([r[0] for r in rows], fontsize=8)
    ax.set_xlabel("ratio, log scale (green: target met, red: missed, grey: no target)")
    ax.set_title(title, fontsize=10)
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote " + png)


if __name__ == "__main__":
    main(sys.argv)
