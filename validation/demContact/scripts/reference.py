#!/usr/bin/python3
"""Independent Python versions of the contact law of Breinlinger et al. (2015)
(eqs. 7-9, 15-16) and of the reference solutions the verification compares
with. Written again from the paper, not from the C++ code, so that the two
implementations check each other.
"""
import math


def hertz_contact_time(mStar, rBar, Ebar, v):
    """t_c = 2.868 (m*^2/(rBar E*^2 v))^(1/5), E* = Ebar/2 [s]."""
    Estar = 0.5 * Ebar
    return 2.868 * (mStar**2 / (rBar * Estar**2 * v))**0.2


def effective_cohesion(aI, aJ, wet, dry):
    """Eqs. 15-16 as corrected: wet for alpha_ij >= 0.5, dry for <= 0."""
    c = min(max(aI + aJ, 0.0), 1.0)     # 2 alpha_ij clipped to [0, 1]
    return dry + c * (wet - dry)


def circle_area(rI, rJ, d):
    """Area of the circle in which two spheres intersect [m^2]."""
    if d >= rI + rJ or d <= abs(rI - rJ):
        return 0.0
    x = (d * d + rI * rI - rJ * rJ) / (2 * d)
    return math.pi * max(rI * rI - x * x, 0.0)


def hertz(Ebar, rBar, h):
    return (2.0 / 3.0) * Ebar * math.sqrt(rBar) * h**1.5 if h > 0 else 0.0


def cohesive_equilibrium(Ebar, rI, rJ, omega):
    """Overlap where (2/3) Ebar sqrt(rBar) h^1.5 = omega A(h), by bisection."""
    rBar = rI * rJ / (rI + rJ)
    if omega <= 0:
        return 0.0

    def net(h):
        return hertz(Ebar, rBar, h) - omega * circle_area(rI, rJ, rI + rJ - h)
    lo, hi = 1e-9 * rBar, 0.5 * min(rI, rJ)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if net(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def pull_off(Ebar, rI, rJ, omega):
    """Largest tensile force the contact holds and its overlap."""
    rBar = rI * rJ / (rI + rJ)
    heq = cohesive_equilibrium(Ebar, rI, rJ, omega)
    best = (0.0, 0.0)
    n = 20000
    for i in range(1, n + 1):
        h = heq * i / n
        F = omega * circle_area(rI, rJ, rI + rJ - h) - hertz(Ebar, rBar, h)
        if F > best[0]:
            best = (F, h)
    return best


def restitution(m, r, Ebar, gamma, v, steps=20000):
    """Restitution of a head-on impact of two equal spheres (mass m, radius
    r) at relative speed v with Hertz elasticity and the damping of eq. 8,
    integrated on the overlap h with velocity Verlet at 'steps' steps per
    Hertz contact time (m* = m/2, rBar = r/2)."""
    mStar = 0.5 * m
    rBar = 0.5 * r
    dt = hertz_contact_time(mStar, rBar, Ebar, v) / steps
    h, hd = 0.0, v
    a = 0.0
    for _ in range(100 * steps):
        hd_half = hd + 0.5 * dt * a
        h += dt * hd_half
        if h <= 0:
            # Separation within the step: the speed at h = 0 is hd_half
            return hd_half / -v if hd_half < 0 else -hd_half / v
        F = hertz(Ebar, rBar, h) + gamma * math.sqrt(rBar * h) * hd_half
        a = -F / mStar
        hd = hd_half + 0.5 * dt * a
    raise RuntimeError('no separation')


def impact_state(m, r, Ebar, gamma, v, t, steps=20000):
    """Overlap h [m] and approach speed dh/dt [m/s] at time t [s] after
    the touch of a head-on impact of two equal spheres (as restitution()),
    integrated with velocity Verlet at 'steps' steps per Hertz contact time;
    (h, dh/dt) at the separation if they separate before t."""
    mStar = 0.5 * m
    rBar = 0.5 * r
    dt = hertz_contact_time(mStar, rBar, Ebar, v) / steps
    h, hd, a = 0.0, v, 0.0
    for _ in range(int(round(t / dt))):
        hd_half = hd + 0.5 * dt * a
        h += dt * hd_half
        if h <= 0:
            return 0.0, hd_half
        F = hertz(Ebar, rBar, h) + gamma * math.sqrt(rBar * h) * hd_half
        a = -F / mStar
        hd = hd_half + 0.5 * dt * a
    return h, hd


def restitution_series(m, r, Ebar, gamma, v):
    """Restitution of viscoelastic spheres as a series in x ~ v^(1/5):
    Ramirez, Poeschel, Brilliantov, Schwager, PRE 60 (1999) 4465 (first two
    coefficients), continued by Schwager & Poeschel, PRE 78 (2008) 051304.
    For the force rho (h^{3/2} + (3/2) A sqrt(h) dh/dt) of two equal spheres,
    rho = (2/3) Ebar sqrt(rBar); eq. 8 gives (3/2) A = 3 gamma/(2 Ebar), and
    x = (3/2) A (rho/m*)^(2/5) v^(1/5). Good to ~1e-3 for x < 0.25."""
    mStar = 0.5 * m
    rBar = 0.5 * r
    rho = (2.0 / 3.0) * Ebar * math.sqrt(rBar)
    x = 1.5 * gamma / Ebar * (rho / mStar)**0.4 * v**0.2
    h = (-1.15344, 0.79826, -0.483582, 0.285279)
    return 1 + sum(hk * x**(k + 1) for k, hk in enumerate(h)), x
