#!/usr/bin/python3
"""The cases of the DEM contact-law verification (demContact.py): running
a small box through sprayGranuleFoam (run_case), reading the cloud back
from the written lagrangian fields, and one function per case returning
its measured numbers next to the analytic or reference ones."""
import math
import os
import re
import shutil
import subprocess
import time

import reference as ref
import makeCase

HERE = os.path.dirname(os.path.abspath(__file__))

# Particle and material set (Table 1 density; soft modulus, paper-notes.md)
R = 1e-5            # radius [m]
D = 2 * R
RHO = 2000.0        # [kg/m^3]
E = 1e7             # [Pa]
NU = 0.3
EBAR = E / (1 - NU**2)
MASS = RHO * 4.0 / 3.0 * math.pi * R**3
BOX = (200e-6, 100e-6, 100e-6)
Y0 = 43e-6          # off the cell faces (2 cells of 50 um)
Z0 = 43e-6

# The collision model of the cases: pairCollision (pair model
# granularContact, wall model granularWall/noWall) or granularCollision
# (the fast engine, walls planes/none), set by main for each variant
MODEL = 'pairCollision'


# --------------------------------------------------------------------------
# Running and reading cases
# --------------------------------------------------------------------------

def run_case(case, particles, endTime, deltaT, np_=1, cluster=None,
             **coeffs):
    """Make, mesh and run a case; return the wall-clock time of the solver.

    particles: ((x, y, z), (u, v, w), d) triples, one injector each;
    cluster: optional list of positions injected at rest by the first
    injector instead of its single particle."""
    parts = ';'.join('%r,%r,%r:%r,%r,%r:%r' % (tuple(x) + tuple(u) + (d,))
                     for x, u, d in particles)
    args = [case, 'sprayGranuleFoam', repr(endTime), repr(deltaT), parts]
    coeffs.setdefault('COLLISIONMODEL', MODEL)
    args += ['%s=%s' % (k, v) for k, v in coeffs.items() if k != '_tries']
    makeCase.make(*args)
    if cluster:
        with open(os.path.join(case, 'constant', 'positions0'), 'w') as f:
            f.write('FoamFile\n{\n    version 2.0;\n    format ascii;\n'
                    '    class vectorField;\n    object positions0;\n}\n\n'
                    '%d\n(\n' % len(cluster))
            for x in cluster:
                f.write('(%r %r %r)\n' % tuple(x))
            f.write(')\n')
    with open(os.path.join(case, 'log.blockMesh'), 'w') as log:
        subprocess.run(['blockMesh', '-case', case], stdout=log,
                       stderr=subprocess.STDOUT, check=True)
    t0 = time.time()
    with open(os.path.join(case, 'log.sprayGranuleFoam'), 'w') as log:
        if np_ == 1:
            cmd = ['sprayGranuleFoam', '-case', case]
        else:
            subprocess.run(['decomposePar', '-case', case], stdout=log,
                           stderr=subprocess.STDOUT, check=True)
            cmd = ['mpirun', '--allow-run-as-root', '-np', str(np_),
                   'sprayGranuleFoam', '-parallel', '-case', case]
        r = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT)
    runtime = time.time() - t0
    logText = open(os.path.join(case, 'log.sprayGranuleFoam')).read()
    if r.returncode != 0 and 'error while loading shared libraries' in logText:
        # The library is being rebuilt by another developer in this tree:
        # wait for the build and run again
        tries = coeffs.pop('_tries', 0)
        if tries < 10:
            time.sleep(30)
            return run_case(case, particles, endTime, deltaT, np_, cluster,
                            _tries=tries + 1, **coeffs)
    if r.returncode != 0:
        raise RuntimeError('%s failed, see %s/log.sprayGranuleFoam'
                           % (case, case))
    return runtime


def _body(path):
    text = open(path).read()
    i = text.find('// * * *')
    if i >= 0:
        text = text[text.find('\n', i) + 1:]
    return re.sub(r'//.*', '', text).strip()


def read_field(path):
    """A lagrangian field: list of floats or of 3-tuples."""
    body = _body(path)
    m = re.match(r'(\d+)\s*\{(.*)\}', body, re.S)
    if m:
        n = int(m.group(1))
        v = _values(m.group(2))
        return [v[0]] * n
    m = re.match(r'(\d+)\s*\((.*)\)', body, re.S)
    if not m:
        return []
    return _values(m.group(2))


def _values(s):
    vecs = re.findall(r'\(([^()]*)\)', s)
    if vecs:
        return [tuple(float(c) for c in v.split()) for v in vecs]
    return [float(c) for c in s.split()]


def time_dirs(case):
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, name, 'lagrangian')):
            out.append((t, name))
    return sorted(out)


def read_cloud(case, tname, fields=('U', 'angularMomentum', 'd')):
    """Positions and fields of the cloud at one time, ordered by origId."""
    d = os.path.join(case, tname, 'lagrangian', 'kinematicCloud')
    pos = [v for v in read_field(os.path.join(d, 'positions'))]
    ids = read_field(os.path.join(d, 'origId'))
    procs = read_field(os.path.join(d, 'origProcId'))
    data = {'positions': pos}
    for f in fields:
        data[f] = read_field(os.path.join(d, f))
    order = sorted(range(len(ids)), key=lambda i: (procs[i], ids[i]))
    return {k: [v[i] for i in order] for k, v in data.items()}


def history(case, fields=('U', 'angularMomentum', 'd')):
    return [(t, read_cloud(case, name, fields)) for t, name in time_dirs(case)]


def sub_cycles(case):
    """The largest number of collision sub-cycles the model chose."""
    n = [int(m) for m in re.findall(r'nSubCycles = (\d+)',
                                    open(os.path.join(case,
                                         'log.sprayGranuleFoam')).read())]
    return max(n) if n else 1


def sep(a, b):
    return math.sqrt(sum((a[i] - b[i])**2 for i in range(3)))


# --------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------

def approach(v, nFree):
    """Two equal spheres nFree fluid steps (of t_c/2.5) of free flight
    apart at relative speed v along x: (t_c, deltaT, xa, xb, t_touch)."""
    tc = ref.hertz_contact_time(0.5 * MASS, 0.5 * R, EBAR, v)
    deltaT = tc / 2.5
    gap = nFree * deltaT * v
    xa = 0.5 * BOX[0] - R - 0.5 * gap
    xb = 0.5 * BOX[0] + R + 0.5 * gap
    return tc, deltaT, xa, xb, gap / v


def head_on(work, v, gamma, steps, adaptive=False):
    """Two equal spheres approaching at relative speed v along x.

    The contact starts and ends where the free flights before and after
    (fitted to two written steps each) reach a centre distance 2r, so
    the measured duration does not depend on the write interval."""
    # Six written steps of free flight before the contact
    tc, deltaT, xa, xb, t_touch = approach(v, 6)
    endTime = t_touch + 3 * tc + 8 * deltaT
    case = os.path.join(work, 'headOn_v%g_g%g_N%d%s'
                        % (v, gamma, steps, '_adaptive' if adaptive else ''))
    runtime = run_case(
        case,
        [((xa, Y0, Z0), (0.5 * v, 0, 0), D), ((xb, Y0, Z0), (-0.5 * v, 0, 0), D)],
        endTime, deltaT, GAMMA=gamma, STEPS=steps,
        ADAPTIVE='yes' if adaptive else 'no')
    h = history(case)
    s = [(t, sep(c['positions'][0], c['positions'][1]) - D) for t, c in h]
    pre = [p for p in s if p[1] > 0 and p[0] < t_touch]
    post = [p for p in s if p[1] > 0 and p[0] > t_touch + tc]
    (t1, s1), (t2, s2) = pre[-2], pre[-1]
    vin = -(s2 - s1) / (t2 - t1)
    tin = t2 + s2 / vin
    (t3, s3), (t4, s4) = post[-2], post[-1]
    vout = (s4 - s3) / (t4 - t3)
    tout = t4 - s4 / vout
    Ua = h[-1][1]['U']
    ke = sum(0.5 * MASS * sum(c * c for c in u) for u in Ua)
    ke0 = 2 * 0.5 * MASS * (0.5 * v)**2
    nsub = sub_cycles(case)
    spc = tc / (deltaT / nsub)
    return dict(duration=tout - tin, tc=tc, e=vout / vin, keRatio=ke / ke0,
                stepsPerContact=spc, runtime=runtime)


def overdamped(work, v, gamma, adaptive, dampingSteps=1.25):
    """An overdamped head-on pair (damping time far below the contact
    time): its final overlap and approach speed, 3 contact times after the
    touch, and the largest kinetic energy it had. The damping of eq. 8 is
    explicit; a collision step above the damping time (not the contact
    time) makes it gain energy instead."""
    tc, deltaT, xa, xb, t_touch = approach(v, 4)
    endTime = t_touch + 3 * tc
    case = os.path.join(work, 'overdamped_v%g_g%g_%s'
                        % (v, gamma, ('adaptive%g' % dampingSteps) if adaptive
                           else 'fixed'))
    runtime = run_case(
        case,
        [((xa, Y0, Z0), (0.5 * v, 0, 0), D), ((xb, Y0, Z0), (-0.5 * v, 0, 0), D)],
        endTime, deltaT, GAMMA=gamma, STEPS=50,
        ADAPTIVE='yes' if adaptive else 'no', DAMPINGSTEPS=dampingSteps)
    h = history(case)
    # The touch from the last written step of free flight
    s = [(t, sep(cc['positions'][0], cc['positions'][1]) - D) for t, cc in h]
    tw, sw = [q for q in s if q[1] > 0][-1]
    t_touch = tw + sw / v
    c = h[-1][1]
    hEnd = D - sep(c['positions'][0], c['positions'][1])
    vEnd = c['U'][0][0] - c['U'][1][0]
    keMax = max(sum(0.5 * MASS * sum(x * x for x in u) for u in cc['U'])
                for _, cc in h)
    hRef, vRef = ref.impact_state(MASS, R, EBAR, gamma, v, h[-1][0] - t_touch)
    return dict(h=hEnd, hRef=hRef, v=vEnd, vRef=vRef,
                keMaxRatio=keMax / (2 * 0.5 * MASS * (0.5 * v)**2),
                runtime=runtime)


def cohesive_rest(work, alpha, omegaWet, omegaDry, gamma=5.0):
    """A pair at rest with a small overlap settles at h_eq.

    gamma = 5 Pa s damps the contact oscillation within 15 decay times of
    the run also at the weakest cohesion (omega = 20 kN/m^2, h_eq/r ~ 1e-4)
    """
    omega = ref.effective_cohesion(alpha, alpha, omegaWet, omegaDry)
    heq = ref.cohesive_equilibrium(EBAR, R, R, omega)
    h0 = 0.5 * heq
    xa = 0.5 * BOX[0] - R + 0.5 * h0
    xb = 0.5 * BOX[0] + R - 0.5 * h0
    deltaT = 1e-6
    case = os.path.join(work, 'cohesive_a%g' % alpha)
    runtime = run_case(
        case, [((xa, Y0, Z0), (0, 0, 0), D), ((xb, Y0, Z0), (0, 0, 0), D)],
        3e-4, deltaT, GAMMA=gamma, OMEGAWET=omegaWet, OMEGADRY=omegaDry,
        ALPHA='uniform %r' % alpha, WRITEINTERVAL=50)
    h = history(case)
    c = h[-1][1]
    hend = D - sep(c['positions'][0], c['positions'][1])
    vend = max(math.sqrt(sum(x * x for x in u)) for u in c['U'])
    return dict(h=hend, heq=heq, omega=omega, v=vend, runtime=runtime,
                series=[(t, D - sep(cc['positions'][0], cc['positions'][1]))
                        for t, cc in h])


# The floor cases: one sphere on the floor of the box under gravity
FLOOR_G = 9.81
FLOOR_G_EFF = FLOOR_G * (1 - 1.0 / RHO)   # OpenFOAM's gravity force has buoyancy (gas 1 kg/m^3)
FLOOR_X0 = 20e-6


def floor_sphere(work, name, v0, mu, kappa, steps, endTime, **coeffs):
    """A sphere set on the floor at its Hertz overlap under its weight and
    launched along x at v0 without spin; returns (history, runtime).

    The injector moves a new parcel once under gravity before its first
    collision, so it lands with g dt = 1e-4 m/s; gamma = 20 Pa s damps that
    bounce within ~2% of the sliding time (with less the sphere hops and
    slides only part of the time)."""
    Fn = MASS * FLOOR_G_EFF
    hs = (Fn / ((2.0 / 3.0) * EBAR * math.sqrt(R)))**(2.0 / 3.0)
    case = os.path.join(work, name)
    runtime = run_case(
        case, [((FLOOR_X0, Y0, R - hs), (v0, 0, 0), D)],
        endTime, 1e-5, GAMMA=20.0, KAPPA=kappa, MU=mu,
        WALLMODEL='granularWall', GRAVITY=-FLOOR_G, FORCES='gravity;',
        STEPS=steps, WRITEINTERVAL=5, **coeffs)
    return history(case), runtime


def wall_hit(work, interaction, v=1.0, deltaT=1e-6, endTime=8e-5, x0=3 * R,
             np_=1):
    """A sphere launched at v along -x from x0 (3 r) off the x = 0 wall patch,
    with standardWallInteraction's type interaction (rebound or escape)
    and no wall contact law (walls none, noWall): the patch interaction
    alone turns or removes it. Returns the last written cloud with a parcel,
    its time, the log's escape count and last parcel count, the number
    of "hit a boundary face" warnings, whether the engine warned that its
    rebound acts at the step's end, and the run time. np_ = 2: the
    processor boundary at x = 100 um lies on the way for x0 > 100 um."""
    case = os.path.join(work, 'wallHit_%s_np%d' % (interaction, np_))
    runtime = run_case(
        case, [((x0, Y0, Z0), (-v, 0, 0), D)], endTime, deltaT, np_=np_,
        PATCHMODEL='standardWallInteraction', WALLINTERACTION=interaction,
        WRITEINTERVAL=10)
    log = open(os.path.join(case, 'log.sprayGranuleFoam')).read()
    esc = re.findall(r'Parcel fate: patch[^\n]*walls\n\s*- escape\s*= (\d+)', log)
    nEscape = int(esc[-1]) if esc else 0
    nPinned = log.count('hit a boundary face')
    warned = 'engine reflects a parcel at the end of the fluid' in log
    counts = re.findall(r'Cloud kinematicCloud: (\d+) parcels', log)
    roots = ([case] if np_ == 1 else
             [os.path.join(case, 'processor%d' % p) for p in range(np_)])
    t, name, root = max((td + (r,) for r in roots for td in time_dirs(r)))
    return dict(cloud=read_cloud(root, name), t=t, nEscape=nEscape,
                nPinned=nPinned, warned=warned,
                nEnd=int(counts[-1]) if counts else -1,
                runtime=runtime)


def line_slope(samples):
    """Least-squares slope of (t, y) samples"""
    n = len(samples)
    mt = sum(t for t, _ in samples) / n
    my = sum(y for _, y in samples) / n
    return (sum((t - mt) * (y - my) for t, y in samples)
            / sum((t - mt)**2 for t, _ in samples))


def rolling(work, v0=0.01, mu=0.3, kappa=1e3, steps=50):
    """A sphere launched sliding without spin on the floor under gravity.

    Sliding friction mu m g decelerates it and spins it up until it rolls
    at 5/7 v0 after t = 2 v0/(7 mu g) (solid sphere); from then on the
    contact sticks (v = omega r) and no more energy is lost."""
    gEff = FLOOR_G_EFF
    tRoll = 2 * v0 / (7 * mu * gEff)
    h, runtime = floor_sphere(work, 'rolling', v0, mu, kappa, steps, 2.5 * tRoll)
    c = h[-1][1]
    I = 0.4 * MASS * R**2
    v = c['U'][0][0]
    w = c['angularMomentum'][0][1] / I
    ke = 0.5 * MASS * sum(x * x for x in c['U'][0]) + 0.5 * I * w * w
    ke0 = 0.5 * MASS * v0**2
    series = [(t, cc['U'][0][0], cc['angularMomentum'][0][1] / I * R)
              for t, cc in h]
    # v - omega r falls linearly at (7/2) mu g while the sphere slides; fit
    # a line to the sliding samples. The time to rolling is v0 over that
    # rate: OpenFOAM's injector moves a new parcel once more within the
    # first fluid step, which shifts the clock of the whole history by up
    # to one step (1% of the sliding time here) but not the rate
    slope = line_slope([(t, vv - wr) for t, vv, wr in series if vv - wr > 0.05 * v0])
    tMeet = v0 / -slope
    return dict(v=v, wr=w * R, v0=v0, keRatio=ke / ke0, tRoll=tRoll,
                tMeet=tMeet, runtime=runtime, series=series, mu=mu, g=gEff)


def sliding(work, v0=0.01, mu=0.3, kappa=1e3, steps=50):
    """The rolling case with the engine's rotation none (eq. 6 as the paper
    prints it: translation only). Nothing spins the sphere up, so friction
    mu m g decelerates it until it stops, after t = v0/(mu g) and a
    distance v0^2/(2 mu g); its angular momentum stays zero."""
    gEff = FLOOR_G_EFF
    tStop = v0 / (mu * gEff)
    h, runtime = floor_sphere(work, 'sliding', v0, mu, kappa, steps, 1.5 * tStop, ROTATION='none')
    # the deceleration: a line through the samples well inside the slide
    slope = line_slope([(t, cc['U'][0][0]) for t, cc in h if 0.1 * v0 < cc['U'][0][0] < 0.9 * v0])
    c = h[-1][1]
    return dict(decel=-slope, muG=mu * gEff,
                distance=c['positions'][0][0] - FLOOR_X0,
                distanceRef=v0**2 / (2 * mu * gEff),
                Lmax=max(abs(x) for _, cc in h for x in cc['angularMomentum'][0]),
                vEnd=abs(c['U'][0][0]), v0=v0, runtime=runtime)


def agglomerate(work, np_, steps=50, endTime=3e-5, writeInterval=10):
    """A cohesive, frictional, compressed cluster of 360 particles of 10 um
    (lattice spacing 0.98 d, positions perturbed by up to 2% of d) across
    the processor boundary at x = 100 um; the left half of the box is
    liquid (alpha = 1), the right half gas, so pairs across the boundary
    blend omega_wet and omega_dry from both particles' alpha.
    Returns {lattice index: final position}, the particle count and the
    run time."""
    import random
    rnd = random.Random(1)
    d = 1e-5
    a = 0.98 * d
    n = (10, 6, 6)
    c0 = [0.5 * BOX[0] - 0.5 * (n[0] - 1) * a, 50e-6 - 0.5 * (n[1] - 1) * a,
          50e-6 - 0.5 * (n[2] - 1) * a]
    lattice = []
    for i in range(n[0]):
        for j in range(n[1]):
            for k in range(n[2]):
                lattice.append(tuple(c0[m] + (i, j, k)[m] * a
                                     + 0.02 * d * (rnd.random() - 0.5)
                                     for m in range(3)))
    alpha = 'nonuniform List<scalar> 16(%s)' % ' '.join(['1 1 0 0'] * 4)
    case = os.path.join(work, 'agglomerate_np%d_N%d' % (np_, steps))
    runtime = run_case(
        case, [(lattice[0], (0, 0, 0), d)], endTime, 1e-6, np_=np_,
        STEPS=steps,
        cluster=lattice, GAMMA=1.0, KAPPA=1e3, MU=0.5, OMEGAWET=2e4,
        OMEGADRY=1.5e5, ALPHA=alpha, WRITEINTERVAL=writeInterval)
    roots = ([case] if np_ == 1 else
             [os.path.join(case, 'processor%d' % p) for p in range(np_)])
    first, last = {}, {}
    for root in roots:
        tds = time_dirs(root)
        for store, (t, name) in ((first, tds[0]), (last, tds[-1])):
            c = read_cloud(root, name, fields=('origProcId', 'origId', 'U'))
            for x, p, i, u in zip(c['positions'], c['origProcId'],
                                  c['origId'], c['U']):
                store[(p, i)] = (x, u)
    # Identify each particle by its lattice site (it moves far less than
    # the spacing over the first written steps)
    final = {}
    vel = {}
    for key, (x, _) in first.items():
        m = min(range(len(lattice)), key=lambda q: sep(lattice[q], x))
        final[m], vel[m] = last[key]
    ke = sum(0.5 * RHO * math.pi / 6 * d**3 * sum(c * c for c in u)
             for u in vel.values())
    return final, len(last), runtime, lattice, ke


def bad_input(work):
    """Each bad coefficient must stop the solver with a FatalIOError that
    names the keyword and the file; omegaWet > omegaDry and too few steps
    per contact only warn. Returns (name, ok, detail, runtime) tuples
    (runtime: the solver run's wall-clock s, 0 when there was none)."""
    base = os.path.join(work, 'badInput_base')
    parts = [((0.5 * BOX[0] - 1.5 * R, Y0, Z0), (0.1, 0, 0), D),
             ((0.5 * BOX[0] + 1.5 * R, Y0, Z0), (-0.1, 0, 0), D)]
    # Through the pair model (the engine reads the same checked class)
    run_case(base, parts, 2e-6, 1e-6, OMEGAWET=1e4, OMEGADRY=1e5,
             COLLISIONMODEL='pairCollision')
    cloudFile = os.path.join('constant', 'kinematicCloudProperties')
    # (name, regex, replacement, expected fatal, words the log must contain)
    tests = [
        ('E = 0', r'(granularContactCoeffs\s*\{\s*E\s+)\S+;', r'\g<1>0;', True, ['E', 'E > 0']),
        ('E < 0', r'(granularContactCoeffs\s*\{\s*E\s+)\S+;', r'\g<1>-1e7;', True, ['E', 'E > 0']),
        ('nu = 0.5', r'(\n\s*nu\s+)0\.3;', r'\g<1>0.5;', True, ['nu', '-1 < nu < 0.5']),
        ('nu = -1', r'(\n\s*nu\s+)0\.3;', r'\g<1>-1;', True, ['nu', '-1 < nu < 0.5']),
        ('gamma < 0', r'(\n\s*gamma\s+)\S+;', r'\g<1>-1;', True, ['gamma', 'gamma >= 0']),
        ('kappa < 0', r'(\n\s*kappa\s+)\S+;', r'\g<1>-1;', True, ['kappa', 'kappa >= 0']),
        ('mu < 0', r'(\n\s*mu\s+)0;', r'\g<1>-0.1;', True, ['mu', 'mu >= 0']),
        ('omegaWet < 0', r'(\n\s*omegaWet\s+)\S+;', r'\g<1>-1;', True, ['omegaWet', 'omegaWet >= 0']),
        ('omegaDry < 0', r'(\n\s*omegaDry\s+)\S+;', r'\g<1>-1;', True, ['omegaDry', 'omegaDry >= 0']),
        ('gamma missing', r'\n\s*gamma\s+\S+;[^\n]*', '', True, ['Missing', 'gamma']),
        ('unknown pair model', r'pairModel granularContact;', 'pairModel granularContacts;', True, ['granularContacts', 'granularContact']),
        ('omegaWet > omegaDry warns', r'(\n\s*omegaWet\s+)\S+;', r'\g<1>2e5;', False, ['Warning', 'omegaWet']),
        ('under-resolved warns', r'(\n\s*collisionResolutionSteps\s+)\S+;', r'\g<1>10;', False, ['Warning', 'under-resolved']),
    ]
    out = []
    for name, pat, rep, fatal, words in tests:
        case = os.path.join(work, 'badInput_' + re.sub(r'\W+', '_', name))
        if os.path.exists(case):
            shutil.rmtree(case)
        shutil.copytree(base, case, ignore=shutil.ignore_patterns('[1-9]*', '0.*', 'log.*'))
        path = os.path.join(case, cloudFile)
        text = open(path).read()
        new = re.sub(pat, rep, text, count=1)
        if new == text:
            out.append((name, False, 'pattern not found', 0.0))
            continue
        open(path, 'w').write(new)
        t0 = time.time()
        r = subprocess.run(['sprayGranuleFoam', '-case', case],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True)
        runtime = time.time() - t0
        log = r.stdout
        isFatal = 'FOAM FATAL IO ERROR' in log
        hasFile = 'kinematicCloudProperties' in log
        missing = [w for w in words if w not in log]
        if fatal:
            ok = isFatal and r.returncode != 0 and hasFile and not missing
        else:
            ok = r.returncode == 0 and not missing
        detail = ('exit %d, %s, file %s, missing words %s'
                  % (r.returncode, 'FatalIOError' if isFatal else 'no FatalIOError',
                     'named' if hasFile else 'not named', missing or 'none'))
        out.append((name, ok, detail, runtime))
    return out
