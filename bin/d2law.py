#!/usr/bin/env python3
"""Compare an evaporating drop's history with the d^2-law.

(R/R0)^2 = (V/V0)^(2/3) from the liquid volume; the d^2-law of eq. 5 for a
sphere: (R/R0)^2 = 1 - 2 D (c_f - c_inf) t/(rho_l R0^2), with R0 the radius
of the initial liquid volume. The error is taken at the time the law gives
for half the liquid gone, t_half = (1 - 0.5^(2/3)) rho_l R0^2/(2 D dc).

    python3 bin/d2law.py LOG --D 2.07e-5 --dc 50 --rho 1000 [--png out.png] [--label x]
prints: tHalf, simulated and exact (R/R0)^2 at tHalf, absolute and relative error,
max |balance error|, alpha bounds, cpu time.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sgLog  # noqa: E402


def analyse(log, D, dc, rho):
    rows = sgLog.read(log)
    if not rows:
        raise SystemExit("d2law.py: no time steps with evaporation lines in " + log)
    V0 = sgLog.initial_volume(rows)
    R0 = (3 * V0 / (4 * math.pi)) ** (1 / 3)
    K = 2 * D * dc / rho
    tHalf = (1 - 0.5 ** (2 / 3)) * R0 ** 2 / K
    t = [0.0] + [r["t"] for r in rows]
    s = [1.0] + [(r["V"] / V0) ** (2 / 3) for r in rows]
    res = {"tHalf": tHalf, "R0": R0, "V0": V0, "t": t, "s": s, "K": K}
    if t[-1] >= tHalf:
        for i in range(1, len(t)):
            if t[i] >= tHalf:
                w = (tHalf - t[i - 1]) / (t[i] - t[i - 1])
                res["sim"] = s[i - 1] + w * (s[i] - s[i - 1])
                break
        res["exact"] = 1 - K * tHalf / R0 ** 2
        res["errAbs"] = res["sim"] - res["exact"]
        res["errRel"] = res["errAbs"] / res["exact"]
    res["balance"] = max(abs(r.get("balance", 0)) for r in rows)
    res["alphaMin"] = min(r.get("alphaMin", 0) for r in rows)
    res["alphaMax"] = max(r.get("alphaMax", 1) for r in rows)
    res["cpu"] = rows[-1].get("cpu", float("nan"))
    return res


def plot(results, png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    tmax = 0
    for label, r in results:
        ax.plot([1e3 * x for x in r["t"]], r["s"], label=label)
        tmax = max(tmax, r["t"][-1])
    r = results[0][1]
    tt = [tmax * i / 50 for i in range(51)]
    ax.plot([1e3 * x for x in tt], [1 - r["K"] * x / r["R0"] ** 2 for x in tt], "k--",
            label=r"d$^2$-law  $1 - 2D\Delta c\,t/(\rho_l R_0^2)$")
    ax.axvline(1e3 * r["tHalf"], color="grey", lw=0.8, ls=":")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel(r"$(R/R_0)^2$")
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("--D", type=float, required=True)
    ap.add_argument("--dc", type=float, required=True)
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--png")
    ap.add_argument("--label", default="sprayGranuleFoam")
    a = ap.parse_args()
    r = analyse(a.log, a.D, a.dc, a.rho)
    for k in ["tHalf", "sim", "exact", "errAbs", "errRel", "balance", "alphaMin", "alphaMax", "cpu"]:
        if k in r:
            print("%s %.8g" % (k, r[k]))
    if a.png:
        plot([(a.label, r)], a.png, "Evaporating drop against the d$^2$-law")
