#!/usr/bin/env python3
"""Laplace pressure jump of a static drop: mean p inside (alpha > 0.999) minus
mean p outside (alpha < 0.001), against 2 sigma/R with R from the liquid volume.
The jump oscillates with the capillary waves the start excites, so it is
averaged over the written times from TSTART on.
    python3 laplace.py CASE TSTART SIGMA  -> prints dp, exact, relErr, nTimes
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bin"))
import foamField  # noqa: E402

case, tstart, sigma = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])


def is_time(d):
    try:
        return float(d) >= tstart and os.path.isfile(os.path.join(case, d, "p_rgh"))
    except ValueError:
        return False


times = sorted((d for d in os.listdir(case) if is_time(d)), key=float)
jumps, exact = [], None
for time in times:
    alpha = foamField.read_internal(os.path.join(case, time, "alpha.water"))
    p = foamField.read_internal(os.path.join(case, time, "p_rgh"))
    dx = 1e-3 / round(len(alpha) ** (1 / 3))
    R = (3 * sum(alpha) * dx ** 3 / (4 * math.pi)) ** (1 / 3)
    pin = [pi for a, pi in zip(alpha, p) if a > 0.999]
    pout = [pi for a, pi in zip(alpha, p) if a < 0.001]
    jumps.append(sum(pin) / len(pin) - sum(pout) / len(pout))
    exact = 2 * sigma / R
if not jumps:
    raise SystemExit("laplace.py: no written time >= %g in %s" % (tstart, case))
dp = sum(jumps) / len(jumps)
print("dp %.6g\nexact %.6g\nrelErr %.6g\nnTimes %d" % (dp, exact, (dp - exact) / exact, len(jumps)))
