#!/usr/bin/python3
"""Verification of the DEM contact law (issue 3) through OpenFOAM's real cloud.

Every case is a small box with a few particles and no fluid force, run by
the project's solver sprayGranuleFoam (the cloud is sprayGranuleCloud, the
pair model granularContact, the wall model granularWall or noWall). The
numbers are read back from the lagrangian fields each fluid step writes,
and compared with analytic values or with an independent fine-step
integration of the same law (reference.py, pure Python).

Usage: demContact.py [--quick] [--out DIR]
  --quick  the short set for Alltest (a few runs at 50 steps per contact)
Writes DIR/results.csv (quantity,value,target,unit,runtime_s), DIR/*.png
and prints one PASS/FAIL line per target; exits 1 when one fails.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time

import reference as ref
import makeCase

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', '..', 'bin'))
import sgResults  # noqa: E402  (the validation kit: rows and verdict lines)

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

def head_on(work, v, gamma, steps):
    """Two equal spheres approaching at relative speed v along x.

    The contact starts and ends where the free flights before and after
    (fitted to two written steps each) reach a centre distance 2r, so
    the measured duration does not depend on the write interval."""
    tc = ref.hertz_contact_time(0.5 * MASS, 0.5 * R, EBAR, v)
    deltaT = tc / 2.5
    # Six written steps of free flight before the contact
    gap = 6 * deltaT * v
    xa = 0.5 * BOX[0] - R - 0.5 * gap
    xb = 0.5 * BOX[0] + R + 0.5 * gap
    t_touch = gap / v
    endTime = t_touch + 3 * tc + 8 * deltaT
    case = os.path.join(work, 'headOn_v%g_g%g_N%d' % (v, gamma, steps))
    runtime = run_case(
        case,
        [((xa, Y0, Z0), (0.5 * v, 0, 0), D), ((xb, Y0, Z0), (-0.5 * v, 0, 0), D)],
        endTime, deltaT, GAMMA=gamma, STEPS=steps)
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


def rolling(work, v0=0.01, mu=0.3, kappa=1e3, steps=50):
    """A sphere launched sliding without spin on the floor under gravity.

    Sliding friction mu m g decelerates it and spins it up until it rolls
    at 5/7 v0 after t = 2 v0/(7 mu g) (solid sphere); from then on the
    contact sticks (v = omega r) and no more energy is lost.

    The injector moves a new parcel once under gravity before its first
    collision, so it lands with g dt = 1e-4 m/s; gamma = 20 Pa s damps that
    bounce within ~2% of the sliding time (with less the sphere hops and
    slides only part of the time)."""
    g = 9.81
    rhoGas = 1.0
    gEff = g * (1 - rhoGas / RHO)   # OpenFOAM's gravity force has buoyancy
    Fn = MASS * gEff
    hs = (Fn / ((2.0 / 3.0) * EBAR * math.sqrt(R)))**(2.0 / 3.0)
    tRoll = 2 * v0 / (7 * mu * gEff)
    deltaT = 1e-5
    case = os.path.join(work, 'rolling')
    runtime = run_case(
        case, [((20e-6, Y0, R - hs), (v0, 0, 0), D)],
        2.5 * tRoll, deltaT, GAMMA=20.0, KAPPA=kappa, MU=mu,
        WALLMODEL='granularWall', GRAVITY=-g, FORCES='gravity;',
        STEPS=steps, WRITEINTERVAL=5)
    h = history(case)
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
    sl = [(t, vv - wr) for t, vv, wr in series if vv - wr > 0.05 * v0]
    n = len(sl)
    mt = sum(t for t, _ in sl) / n
    md = sum(d for _, d in sl) / n
    slope = (sum((t - mt) * (d - md) for t, d in sl)
             / sum((t - mt)**2 for t, _ in sl))
    tMeet = v0 / -slope
    return dict(v=v, wr=w * R, v0=v0, keRatio=ke / ke0, tRoll=tRoll,
                tMeet=tMeet, runtime=runtime, series=series, mu=mu, g=gEff)


def sliding(work, v0=0.01, mu=0.3, kappa=1e3, steps=50):
    """The rolling case with the engine's rotation none (eq. 6 as the paper
    prints it: translation only). Nothing spins the sphere up, so friction
    mu m g decelerates it until it stops, after t = v0/(mu g) and a
    distance v0^2/(2 mu g); its angular momentum stays zero."""
    g = 9.81
    gEff = g * (1 - 1.0 / RHO)
    Fn = MASS * gEff
    hs = (Fn / ((2.0 / 3.0) * EBAR * math.sqrt(R)))**(2.0 / 3.0)
    tStop = v0 / (mu * gEff)
    case = os.path.join(work, 'sliding')
    x0 = 20e-6
    runtime = run_case(
        case, [((x0, Y0, R - hs), (v0, 0, 0), D)],
        1.5 * tStop, 1e-5, GAMMA=20.0, KAPPA=kappa, MU=mu,
        WALLMODEL='granularWall', GRAVITY=-g, FORCES='gravity;',
        STEPS=steps, WRITEINTERVAL=5, ROTATION='none')
    h = history(case)
    series = [(t, cc['U'][0][0]) for t, cc in h]
    # the deceleration: a line through the samples well inside the slide
    sl = [(t, v) for t, v in series if 0.1 * v0 < v < 0.9 * v0]
    n = len(sl)
    mt = sum(t for t, _ in sl) / n
    mv = sum(v for _, v in sl) / n
    slope = (sum((t - mt) * (v - mv) for t, v in sl)
             / sum((t - mt)**2 for t, _ in sl))
    c = h[-1][1]
    return dict(decel=-slope, muG=mu * gEff,
                distance=c['positions'][0][0] - x0,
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
    per contact only warn. Returns (name, ok, detail) triples."""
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
            out.append((name, False, 'pattern not found'))
            continue
        open(path, 'w').write(new)
        r = subprocess.run(['sprayGranuleFoam', '-case', case],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True)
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
        out.append((name, ok, detail))
    return out


# --------------------------------------------------------------------------
# Reporting
# --------------------------------------------------------------------------

class Report:
    """The run's rows and lines, through the validation kit
    (bin/sgResults.py): DIR/results.csv, one line per check"""

    def __init__(self, out):
        self.res = sgResults.Results(os.path.join(out, 'results.csv'),
                                     value='%.10g', target='%.10g',
                                     runtime='%.3f')

    @property
    def failed(self):
        return self.res.failed

    def check(self, name, value, target, tol, unit, runtime, rel=True,
              what=''):
        """value against a reference target within tol (relative or
        absolute); the row's target is the reference"""
        err = abs(value - target) / abs(target) if rel else abs(value - target)
        ok = err <= tol
        tol_s = ('%g%%' % (100 * tol)) if rel else ('%g %s' % (tol, unit))
        return self.res.verdict(
            name, ok, '%.6g %s against %.6g (error %s, tolerance %s)%s'
            % (value, unit, target,
               ('%.3g%%' % (100 * err)) if rel else '%.3g' % err, tol_s,
               (' ' + what) if what else ''),
            value=value, target=target, unit=unit, runtime=float(runtime))

    def verdict(self, name, ok, text):
        """A check that is not one number against a reference (row 1/0)"""
        return self.res.verdict(name, ok, text, value=int(ok), target='>0.5',
                                unit='pass')

    def record(self, name, value, target, unit, runtime):
        """A figure without a verdict"""
        self.res.row(name, value, target, unit, float(runtime))


def plots(out, sweep, damped, blend, roll):
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        print('demContact: python3-matplotlib missing, no plots')
        return
    if sweep:
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        n = [s['stepsPerContact'] for s in sweep]
        ax[0].loglog(n, [abs(s['duration'] / s['tc'] - 1) for s in sweep],
                     'o-', label='|contact time / t_c - 1|')
        ax[0].loglog(n, [abs(s['keRatio'] - 1) for s in sweep], 's-',
                     label='|KE after / before - 1|')
        ax[0].axhline(0.01, color='k', ls='--', lw=0.8, label='1% target')
        # The formula's 2.868 is 2.86817 rounded: the floor at large N
        ax[0].axhline(2.86817 / 2.868 - 1, color='gray', ls=':', lw=0.8,
                      label='2.86817/2.868 - 1')
        ax[0].set_xlabel('collision steps per contact')
        ax[0].set_ylabel('relative error')
        ax[0].legend()
        ax[0].set_title('head-on elastic pair, v = 0.2 m/s')
        rt = [s['runtime'] for s in sweep]
        ax[1].semilogy(rt, [abs(s['duration'] / s['tc'] - 1) for s in sweep],
                       'o', label='contact time')
        ax[1].semilogy(rt, [abs(s['keRatio'] - 1) for s in sweep], 's',
                       label='energy')
        for s_, x in zip(sweep, rt):
            ax[1].annotate('%.0f' % s_['stepsPerContact'],
                           (x, abs(s_['keRatio'] - 1)), fontsize=7)
        ax[1].set_title('two particles: start-up dominates the run time')
        ax[1].set_xlabel('wall-clock time of sprayGranuleFoam [s]')
        ax[1].set_ylabel('relative error')
        ax[1].legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, 'headOnElastic.png'), dpi=120)
        plt.close(fig)
    if damped:
        fig, ax = plt.subplots(figsize=(5, 4))
        vs = [d['v'] for d in damped]
        ax.semilogx(vs, [d['eRef'] for d in damped], 'k-', label='reference (fine step)')
        ax.semilogx(vs, [d['eSer'] for d in damped], 'k--',
                    label='Ramirez et al. series')
        ax.semilogx(vs, [d['e'] for d in damped], 'o', label='sprayGranuleFoam, 50 steps')
        ax.set_xlabel('impact speed [m/s]')
        ax.set_ylabel('restitution coefficient e')
        ax.legend()
        ax.set_title('damped pair, gamma = %g Pa s' % damped[0]['gamma'])
        fig.tight_layout()
        fig.savefig(os.path.join(out, 'dampedRestitution.png'), dpi=120)
        plt.close(fig)
    if blend:
        fig, ax = plt.subplots(figsize=(5, 4))
        a = [b['alpha'] for b in blend]
        ax.plot(a, [b['h'] / R for b in blend], 'o', label='sprayGranuleFoam')
        aa = [i / 200.0 for i in range(201)]
        ax.plot(aa, [ref.cohesive_equilibrium(
            EBAR, R, R, ref.effective_cohesion(x, x, blend[0]['wet'],
                                               blend[0]['dry'])) / R
            for x in aa], 'k-', label='h_eq(omega_eff(alpha))')
        ax.set_xlabel('alpha at both particles')
        ax.set_ylabel('equilibrium overlap h / r')
        ax.legend()
        ax.set_title('wet/dry cohesion, eqs. 15-16 corrected')
        fig.tight_layout()
        fig.savefig(os.path.join(out, 'wetDryBlend.png'), dpi=120)
        plt.close(fig)
    if roll:
        fig, ax = plt.subplots(figsize=(5, 4))
        t = [s[0] * 1e3 for s in roll['series']]
        ax.plot(t, [s[1] / roll['v0'] for s in roll['series']], label='v / v0')
        ax.plot(t, [s[2] / roll['v0'] for s in roll['series']], label='omega r / v0')
        ax.axhline(5.0 / 7.0, color='k', ls='--', lw=0.8, label='5/7')
        ax.axvline(roll['tRoll'] * 1e3, color='gray', ls=':', lw=0.8,
                   label='2 v0/(7 mu g)')
        ax.set_xlabel('t [ms]')
        ax.legend()
        ax.set_title('sphere sliding on a wall (granularWall)')
        fig.tight_layout()
        fig.savefig(os.path.join(out, 'rolling.png'), dpi=120)
        plt.close(fig)


def plotAgglomerate(out, sweep):
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    n = [q['n'] for q in sweep]
    for a, x in ((ax[0], n), (ax[1], [q['runtime'] for q in sweep])):
        a.loglog(x, [q['dx'] for q in sweep], 'o-', label='max position error / d')
        a.loglog(x, [abs(q['dke']) for q in sweep], 's-',
                 label='|kinetic energy error|')
        a.set_ylabel('error against 400 steps per contact')
        a.legend()
    ax[0].set_xlabel('collisionResolutionSteps')
    ax[1].set_xlabel('wall-clock time of sprayGranuleFoam [s]')
    ax[0].set_title('compressed cohesive agglomerate, 360 particles, 10 us')
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'agglomerateConvergence.png'), dpi=120)
    plt.close(fig)


def verification(a, work, rep, out, engine):
    """Cases 1-6 with the pair model (engine False) or the fast engine
    granularCollision (engine True: the same targets and tolerances, the
    quantities prefixed 'engine ')."""
    global MODEL
    MODEL = 'granularCollision' if engine else 'pairCollision'
    pre = 'engine ' if engine else ''
    work = os.path.join(work, 'engine') if engine else work
    os.makedirs(work, exist_ok=True)

    # 1. Head-on elastic pair: contact time and energy against steps
    steps = [50] if a.quick else [10, 20, 50, 100, 200]
    sweep = []
    for n in steps:
        r = head_on(work, 0.2, 0.0, n)
        sweep.append(r)
        tag = 'N%d' % n
        rep.record(pre.replace(' ', '_') + 'headOn_stepsPerContact_' + tag, r['stepsPerContact'], None,
                   '-', r['runtime'])
        rep.record(pre.replace(' ', '_') + 'headOn_contactTime_' + tag, r['duration'], r['tc'], 's',
                   r['runtime'])
        rep.record(pre.replace(' ', '_') + 'headOn_energyRatio_' + tag, r['keRatio'], 1.0, '-',
                   r['runtime'])
        print('    head-on N = %3d: %6.1f steps/contact, contact time error '
              '%+.3e, energy error %+.3e, run time %.2f s'
              % (n, r['stepsPerContact'], r['duration'] / r['tc'] - 1,
                 r['keRatio'] - 1, r['runtime']))
    r50 = next(s for s, n in zip(sweep, steps) if n == 50)
    rep.check(pre + 'headOn contact time at %.0f steps/contact' % r50['stepsPerContact'],
              r50['duration'], r50['tc'], 0.01, 's', r50['runtime'],
              what='(Hertz t_c = 2.868 (m*^2/(rBar E*^2 v))^(1/5))')
    rep.check(pre + 'headOn kinetic energy after/before', r50['keRatio'], 1.0, 0.01,
              '-', r50['runtime'])

    # 2. Damped pair: restitution against impact speed, reference by a
    #    fine-step integration of the same law (reference.py)
    gamma = 1.0
    speeds = [0.2] if a.quick else [0.05, 0.1, 0.2, 0.5, 1.0]
    damped = []
    for v in speeds:
        r = head_on(work, v, gamma, 50)
        t0 = time.time()
        eRef = ref.restitution(MASS, R, EBAR, gamma, v, steps=20000)
        tRef = time.time() - t0
        eSer, x = ref.restitution_series(MASS, R, EBAR, gamma, v)
        damped.append(dict(v=v, e=r['e'], eRef=eRef, eSer=eSer, gamma=gamma))
        rep.check(pre + 'damped e at v = %g m/s' % v, r['e'], eRef, 0.01, '-',
                  r['runtime'], what='(reference: 20000 steps/contact, %.2f s)'
                  % tRef)
        rep.check(pre + 'damped e at v = %g m/s vs series' % v, r['e'], eSer, 0.01,
                  '-', r['runtime'],
                  what='(Ramirez et al. 1999 series, x = %.3f)' % x)
    if len(damped) > 1:
        mono = all(damped[i + 1]['e'] < damped[i]['e']
                   for i in range(len(damped) - 1))
        rep.verdict(pre + 'damped e falls with impact speed', mono,
                    ', '.join('%.4f' % d['e'] for d in damped))

    # 3. Cohesive pair at rest (dry, alpha = 0), and the pull-off force
    wet, dry = 20e3, 150e3
    r = cohesive_rest(work, 0.0, wet, dry)
    rep.check(pre + 'cohesive equilibrium overlap (omega = %g)' % r['omega'],
              r['h'], r['heq'], 0.01, 'm', r['runtime'],
              what='(solves (2/3) Ebar sqrt(rBar) h^1.5 = omega A(h))')
    if not engine:
        # The law's own pull-off force: no run, the same for both models
        Fpull, hpull = ref.pull_off(EBAR, R, R, dry)
        hstar = (2 * math.pi * dry * math.sqrt(0.5 * R) / EBAR)**2
        Fan = 2.0 / 3.0 * math.pi * dry * 0.5 * R * hstar
        rep.check('pull-off force of the law (omega = %g)' % dry, Fpull, Fan,
                  0.01, 'N', 0.0,
                  what='(small-overlap analytic (2/3) pi omega rBar h*)')

    # 4. Friction: sliding to rolling on a wall
    roll = None
    if not a.quick:
        roll = rolling(work)
        rep.check(pre + 'rolling speed after sliding', roll['v'], 5.0 / 7.0 * roll['v0'],
                  0.01, 'm/s', roll['runtime'])
        rep.check(pre + 'rolling: v = omega r (contact sticks)', roll['wr'], roll['v'],
                  0.01, 'm/s', roll['runtime'])
        rep.check(pre + 'energy left after sliding', roll['keRatio'], 5.0 / 7.0, 0.01,
                  '-', roll['runtime'])
        rep.check(pre + 'time to rolling from the slip deceleration', roll['tMeet'],
                  roll['tRoll'], 0.01, 's', roll['runtime'],
                  what='(2 v0/(7 mu g))')

    # 4b. The engine's rotation none: the sphere slides to a stop
    if engine:
        s = sliding(work)
        rep.check(pre + 'rotation none: sliding deceleration', s['decel'], s['muG'],
                  0.01, 'm/s^2', s['runtime'], what='(mu g: nothing spins it up)')
        rep.check(pre + 'rotation none: distance to the stop', s['distance'],
                  s['distanceRef'], 0.02, 'm', s['runtime'], what='(v0^2/(2 mu g))')
        rep.verdict(pre + 'rotation none: no angular momentum', s['Lmax'] == 0,
                    'largest |L| component %g kg m^2/s' % s['Lmax'])

    # 5. Wet/dry blend: alpha at the particles from the field
    alphas = [0.25] if a.quick else [1.0, 0.5, 0.4, 0.25, 0.1, 0.0]
    blend = []
    for al in alphas:
        r = cohesive_rest(work, al, wet, dry)
        blend.append(dict(alpha=al, h=r['h'], heq=r['heq'], wet=wet, dry=dry))
        rep.check(pre + 'wet/dry: overlap at alpha = %g (omega_eff = %g)'
                  % (al, r['omega']), r['h'], r['heq'], 0.01, 'm', r['runtime'])

    # 6. Parallel: the agglomerate on 1 and on 2 processors. Quick: its
    # start on 2 ranks only (two DEM steps of 1e-6 s): the liquid's edge
    # lies on the processor patch, where the positions check once took the
    # gas half for outside the drop and refused 180 of 360 particles
    if a.quick and not engine:
        try:
            ser, nSer, tSer, n0, _ = agglomerate(work, 1, 50, 2e-6, 1)
            par, nPar, tPar, _, _ = agglomerate(work, 2, 50, 2e-6, 1)
            dev = max(sep(ser[m], par[m]) for m in ser if m in par) / 1e-5
            N0 = len(n0)
            ok = nSer == N0 and nPar == N0 and len(par) == N0 and dev < 1e-6
            text = ('%d/%d particles serial, %d/%d on 2 processors after 2 '
                    'steps, largest position difference %.3g d (tolerance '
                    '1e-6 d; liquid edge on the processor patch)'
                    % (nSer, N0, nPar, N0, dev))
        except RuntimeError as e:
            ok, text = False, str(e)
        rep.verdict('parallel agglomerate start', ok, text)
    if not a.quick:
        ser, nSer, tSer, n0, _ = agglomerate(work, 1)
        par, nPar, tPar, _, _ = agglomerate(work, 2)
        moved = max(sep(ser[m], n0[m]) for m in ser) / 1e-5
        dev = max(sep(ser[m], par[m]) for m in ser if m in par) / 1e-5
        N0 = len(n0)
        ok = nSer == N0 and nPar == N0 and len(par) == N0 and dev < 1e-6
        rep.verdict(pre + 'parallel agglomerate',
                    ok, '%d/%d particles serial, %d/%d on 2 processors, '
                    'largest position difference %.3g d (tolerance 1e-6 d; '
                    'particles moved up to %.3g d), run time %.2f s serial, '
                    '%.2f s on 2' % (nSer, N0, nPar, N0, dev, moved, tSer, tPar))
        rep.record(pre.replace(' ', '_') + 'agglomerate_particles_np2', nPar, N0, '-', tPar)
        rep.record(pre.replace(' ', '_') + 'agglomerate_maxDisplacement', moved, None, 'd', tSer)

        # Error against steps per contact and run time for many bodies:
        # the agglomerate after 10 us against a 400-steps-per-contact run
        ref_, _, tRef, _, keRef = agglomerate(work, 1, 400, 1e-5)
        aggSweep = []
        for n in (10, 20, 50, 100, 200):
            x, _, t, _, ke = agglomerate(work, 1, n, 1e-5)
            dx = max(sep(x[m], ref_[m]) for m in ref_) / 1e-5
            aggSweep.append(dict(n=n, dx=dx, dke=ke / keRef - 1, runtime=t))
            rep.record(pre.replace(' ', '_') + 'agglomerate_positionError_N%d' % n, dx, 0, 'd', t)
            rep.record(pre.replace(' ', '_') + 'agglomerate_kineticEnergyError_N%d' % n, ke / keRef - 1,
                       0, '-', t)
            print('    agglomerate N = %3d: position error %.3e d, kinetic '
                  'energy error %+.3e, run time %.2f s (reference N = 400: '
                  '%.2f s)' % (n, dx, ke / keRef - 1, t, tRef))
        # A compressed start (2% overlaps): resolved from the first step only
        # because granularContact checks the initial overlaps (without that
        # check the error at 50 steps was 4e-2 d and 1.6e-2 in energy)
        a50 = next(q for q in aggSweep if q['n'] == 50)
        rep.check(pre + 'agglomerate kinetic energy at 50 steps/contact',
                  1 + a50['dke'], 1.0, 0.01, '-', a50['runtime'],
                  what='(against 400 steps/contact, 360 particles, 10 us)')
        if not engine:
            plotAgglomerate(out, aggSweep)
        rep.record(pre.replace(' ', '_') + 'agglomerate_maxPositionDifference_np2', dev, 0, 'd', tPar)

    return sweep, damped, blend, roll


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--out', default=os.path.join(HERE, '..'))
    ap.add_argument('--work', default=None)
    ap.add_argument('--model', default='both', choices=('pair', 'both'),
                    help='pair: the pair model only; both: also the engine')
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    work = a.work or os.path.join(out, 'run' + ('Quick' if a.quick else ''))
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    rep = Report(out)

    # A case that fails to run is a FAIL line, not a traceback (the rest of
    # that model's cases is then left out)
    sweep, damped, blend, roll = [], [], [], None
    for engine in (False, True) if a.model in ('both', 'engine') else (False,):
        try:
            got = verification(a, work, rep, out, engine)
        except RuntimeError as e:
            rep.verdict('engine cases' if engine else 'cases', False, str(e))
            continue
        if not engine:
            sweep, damped, blend, roll = got

    # Bad input: a FatalIOError naming the keyword and the file, or a warning
    try:
        for name, ok, detail in bad_input(work):
            rep.verdict('bad input ' + name, ok, detail)
    except RuntimeError as e:
        rep.verdict('bad input', False, str(e))

    plots(out, sweep if len(sweep) > 1 else None,
          damped if len(damped) > 1 else None,
          blend if len(blend) > 1 else None, roll)
    print('demContact: %d target(s) missed' % rep.failed if rep.failed
          else 'demContact: all targets met')
    return 1 if rep.failed else 0


if __name__ == '__main__':
    sys.exit(main())
