#!/usr/bin/env python3
"""Spurious currents and Laplace jump of a static drop (no evaporation).

    python3 spurious.py CASE SIGMA TSTART [TEND]

From the written times in [TSTART, TEND]: the largest |U| anywhere and inside
the liquid (alpha > 0.99), and the mean Laplace jump (mean p_rgh where
alpha > 0.999 minus mean where alpha < 0.001) against 2 sigma/R, R from the
liquid volume. With the fieldMinMax function object (postProcessing/Umax) the
largest |U| anywhere is also taken over every time step of the window.
Prints 'key value' lines: peakU, peakULiquid, peakUSteps, dp, exact, relErr,
nTimes, and the time of the largest value (tPeakU, tPeakULiquid).

    python3 spurious.py --compare CASE1 CASE2

prints the largest relative difference of the per-step largest |U| of two
runs of the same case (serial against parallel) over the steps both have
after the first ten (the start from rest); nan if their time steps differ.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import foamField  # noqa: E402

def umax_series(c):
    """Times and largest |U| of each step (fieldMinMax in postProcessing/Umax;
    a parallel run writes a 'processor' column before the max)"""
    f = os.path.join(c, "postProcessing", "Umax", "0", "fieldMinMax.dat")
    t, u, col = [], [], None
    if os.path.isfile(f):
        for line in open(f):
            w = line.strip("# \n").split("\t")
            if line.startswith("#"):
                names = [x.strip() for x in w]
                if "max" in names:
                    col = names.index("max")
                continue
            if col is not None:
                t.append(float(w[0]))
                u.append(float(w[col]))
    return t, u


def compare(c1, c2, skip=10):
    """Largest relative difference of the per-step largest |U| over the
    steps both runs have (the same times) after the first 'skip': from
    U = 0, p = 0 the first step's velocity differs by the pressure solver's
    residual (7e-4 on 2 ranks), which the next ~8 steps damp to 1e-6"""
    (t1, u1), (t2, u2) = umax_series(c1), umax_series(c2)
    n = min(len(u1), len(u2))
    if n < skip + 10 or any(abs(a - b) > 1e-9 * a for a, b in zip(t1[:n], t2[:n])):
        return float("nan")
    return max(abs(a - b) / a for a, b in zip(u1[skip:n], u2[skip:n]))


def main(case, sigma, t0, t1):
    def is_time(d):
        try:
            # the initial time has U uniform 0
            return (t0 <= float(d) <= t1 * (1 + 1e-9) and float(d) > 0
                    and os.path.isfile(os.path.join(case, d, "U")))
        except ValueError:
            return False


    def field(time, name):
        v = foamField.read_internal(os.path.join(case, time, name))
        if isinstance(v, tuple):
            raise SystemExit("spurious.py: uniform %s at %s in %s" % (name, time, case))
        return v


    times = sorted((d for d in os.listdir(case) if is_time(d)), key=float)
    if not times:
        raise SystemExit("spurious.py: no written time in [%g, %g] in %s" % (t0, t1, case))
    peak = (0.0, None)
    peakL = (0.0, None)
    jumps = []
    for time in times:
        alpha = field(time, "alpha.water")
        U = field(time, "U")
        p = field(time, "p_rgh")
        mags = [math.sqrt(u[0] ** 2 + u[1] ** 2 + u[2] ** 2) for u in U]
        m = max(mags)
        mL = max((v for a, v in zip(alpha, mags) if a > 0.99), default=0.0)
        if m > peak[0]:
            peak = (m, time)
        if mL > peakL[0]:
            peakL = (mL, time)
        dx = 1e-3 / round(len(alpha) ** (1 / 3))
        pin = [pi for a, pi in zip(alpha, p) if a > 0.999]
        pout = [pi for a, pi in zip(alpha, p) if a < 0.001]
        jumps.append(sum(pin) / len(pin) - sum(pout) / len(pout))

    # Every time step (fieldMinMax), if present
    peakSteps = max((u for t, u in zip(*umax_series(case)) if t0 <= t <= t1), default=float("nan"))

    alpha = field(times[-1], "alpha.water")
    dx = 1e-3 / round(len(alpha) ** (1 / 3))
    R = (3 * sum(alpha) * dx ** 3 / (4 * math.pi)) ** (1 / 3)
    exact = 2 * sigma / R
    dp = sum(jumps) / len(jumps)
    print("peakU %.6g\ntPeakU %s\npeakULiquid %.6g\ntPeakULiquid %s\npeakUSteps %.6g" % (
        peak[0], peak[1], peakL[0], peakL[1], peakSteps))
    print("dp %.6g\nexact %.6g\nrelErr %.6g\nnTimes %d" % (dp, exact, (dp - exact) / exact, len(jumps)))


if __name__ == "__main__":
    if sys.argv[1] == "--compare":
        print("relDiff %.6g" % compare(sys.argv[2], sys.argv[3]))
    else:
        main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]),
             float(sys.argv[4]) if len(sys.argv) > 4 else 1e300)
