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
import shutil
import sys
import time

import reference as ref
import demCases
from demCases import (BOX, EBAR, HERE, MASS, R, agglomerate, bad_input, wall_hit, cohesive_rest, head_on,
                      overdamped, rolling, sep, sliding)
from demPlots import plots, plotAgglomerate

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', '..', 'bin'))
import sgResults  # noqa: E402  (the validation kit: rows and verdict lines)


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

    def verdict(self, name, ok, text, runtime):
        """A check that is not one number against a reference (row 1/0);
        runtime: the wall-clock s of the run(s) it judges"""
        return self.res.verdict(name, ok, text, value=int(ok), target='>0.5',
                                unit='pass', runtime=float(runtime))

    def record(self, name, value, target, unit, runtime):
        """A figure without a verdict"""
        self.res.row(name, value, target, unit, float(runtime))


def verification(a, work, rep, out, engine):
    """Cases 1-6 with the pair model (engine False) or the fast engine
    granularCollision (engine True: the same targets and tolerances, the
    quantities prefixed 'engine ')."""
    # the collision model run_case gives every case
    demCases.MODEL = 'granularCollision' if engine else 'pairCollision'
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
        damped.append(dict(v=v, e=r['e'], eRef=eRef, eSer=eSer, gamma=gamma,
                           runtime=r['runtime']))
        rep.check(pre + 'damped e at v = %g m/s' % v, r['e'], eRef, 0.01, '-',
                  r['runtime'], what='(reference: 20000 steps/contact, %.2f s)'
                  % tRef)
        rep.check(pre + 'damped e at v = %g m/s vs series' % v, r['e'], eSer, 0.01,
                  '-', r['runtime'],
                  what='(Ramirez et al. 1999 series, x = %.3f)' % x)
    if engine:
        # The adaptive step across fluid steps: a contact that separates
        # at the start of a fluid step once got a first sub-step sized by
        # the free particles (e 0.965 instead of 0.824)
        r = head_on(work, 0.2, gamma, 50, adaptive=True)
        eRef = ref.restitution(MASS, R, EBAR, gamma, 0.2, steps=20000)
        rep.check(pre + 'damped e at v = 0.2 m/s, adaptive step', r['e'], eRef,
                  0.01, '-', r['runtime'],
                  what='(reference: 20000 steps/contact)')
    if len(damped) > 1:
        mono = all(damped[i + 1]['e'] < damped[i]['e']
                   for i in range(len(damped) - 1))
        rep.verdict(pre + 'damped e falls with impact speed', mono,
                    ', '.join('%.4f' % d['e'] for d in damped),
                    sum(d['runtime'] for d in damped))

    # 2b. Overdamped pair (gamma 3000 Pa s: the damping time is ~1/100 of
    #     the contact time; a step of t_c/50 made the explicit damping gain
    #     energy until the step was bounded by it): the overlap 3 contact
    #     times on against the fine-step reference. The fixed step resolves
    #     the damping time (6 c/m* at the impact's overlap: 1 %); the
    #     adaptive one at its default dampingResolutionSteps 1.25 keeps it
    #     stable, and the impact's transient is first order in the steps
    #     per damping time (16.7 / 9.2 / 4.8 / 2.5 / 1.3 % at 1.25 / 2.5 /
    #     5 / 10 / 20, measured): 20 % at 1.25, 2 % at 20
    variants = [(False, 1.25, 0.01)]
    if engine:
        variants += [(True, 1.25, 0.2), (True, 20, 0.02)]
    for adaptive, nDamp, tol in variants:
        r = overdamped(work, 0.2, 3000.0, adaptive, nDamp)
        tag = pre + 'overdamped%s' % (
            (' adaptive, %g steps per damping time' % nDamp) if adaptive
            else '')
        rep.check(tag + ' overlap after 3 t_c', r['h'], r['hRef'], tol, 'm',
                  r['runtime'], what='(reference: 20000 steps/contact)')
        rep.verdict(tag + ' kinetic energy never above the start',
                    r['keMaxRatio'] <= 1 + 1e-9,
                    'largest written/initial %.6g' % r['keMaxRatio'], r['runtime'])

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
                    'largest |L| component %g kg m^2/s' % s['Lmax'], s['runtime'])

    # 4c. A wall patch without a wall contact law: the patch interaction
    #     alone acts. The engine meets the wall when it moves a parcel to
    #     its DEM position; it once left the parcel at the face with its
    #     velocity into the wall, so that the ones behind it overlapped it
    #     without a contact force (the 10 sigma0 granules' overlap stops)
    rb = wall_hit(work, 'rebound')
    U = rb['cloud']['U'][0]
    x = rb['cloud']['positions'][0]
    xRef = 1.0 * (rb['t'] - 3 * R / 1.0)
    rep.check(pre + 'wall rebound: velocity after (e = 1)', U[0], 1.0, 1e-9,
              'm/s', rb['runtime'], rel=False,
              what='(standardWallInteraction rebound reflects -1 m/s)')
    rep.check(pre + 'wall rebound: distance from the wall', x[0], xRef, 2e-6,
              'm', rb['runtime'], rel=False,
              what='(v (t - 3r/v); tolerance two fluid steps of flight: the '
                   'stock pair path is 1e-6 m ahead as well)')
    rep.verdict(pre + 'wall rebound: no parcel held at the face',
                rb['nPinned'] == 0,
                '%d "hit a boundary face" warnings' % rb['nPinned'], rb['runtime'])
    if engine:
        # 2 ranks: it crosses the processor boundary on its way in and out
        x0 = 0.5 * BOX[0] + 3 * R
        ser = wall_hit(work, 'rebound', x0=x0, endTime=1.8e-4)
        par = wall_hit(work, 'rebound', x0=x0, endTime=1.8e-4, np_=2)
        dx = sep(ser['cloud']['positions'][0], par['cloud']['positions'][0])
        du = sep(ser['cloud']['U'][0], par['cloud']['U'][0])
        rep.verdict(pre + 'wall rebound: 2 ranks as serial',
                    dx < 1e-12 and du < 1e-12 and par['nPinned'] == 0
                    and ser['cloud']['U'][0][0] > 0,
                    'position difference %.3g m, velocity difference %.3g '
                    'm/s (tolerance 1e-12), x %.6g m, U %.6g m/s serial, '
                    '%d warnings' % (dx, du, ser['cloud']['positions'][0][0],
                                     ser['cloud']['U'][0][0], par['nPinned']),
                    ser['runtime'] + par['runtime'])
    es = wall_hit(work, 'escape')
    # The engine's rebound without wall planes is a step's end rebound: it
    # says so at the start (the stock path tracks the rebound itself)
    rep.verdict(pre + 'wall rebound, no wall law: %s' % (
                    'the engine warns that it reflects at the step end'
                    if engine else 'no warning on the stock path'),
                rb['warned'] == engine and not es['warned'],
                'warning in the rebound case: %s, in the escape case: %s'
                % (rb['warned'], es['warned']), rb['runtime'] + es['runtime'])
    rep.verdict(pre + 'wall escape: the parcel leaves',
                es['nEnd'] == 0 and es['nEscape'] == 1,
                '%d parcels at the end, escape count %d (expected 0 and 1)'
                % (es['nEnd'], es['nEscape']), es['runtime'])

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
        tSer = tPar = 0.0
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
        rep.verdict('parallel agglomerate start', ok, text, tSer + tPar)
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
                    '%.2f s on 2' % (nSer, N0, nPar, N0, dev, moved, tSer, tPar),
                    tSer + tPar)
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
        t0 = time.time()
        try:
            got = verification(a, work, rep, out, engine)
        except RuntimeError as e:
            rep.verdict('engine cases' if engine else 'cases', False, str(e),
                        time.time() - t0)
            continue
        if not engine:
            sweep, damped, blend, roll = got

    # Bad input: a FatalIOError naming the keyword and the file, or a warning
    t0 = time.time()
    try:
        for name, ok, detail, runtime in bad_input(work):
            rep.verdict('bad input ' + name, ok, detail, runtime)
    except RuntimeError as e:
        rep.verdict('bad input', False, str(e), time.time() - t0)

    plots(out, sweep if len(sweep) > 1 else None,
          damped if len(damped) > 1 else None,
          blend if len(blend) > 1 else None, roll)
    print('demContact: %d target(s) missed' % rep.failed if rep.failed
          else 'demContact: all targets met')
    return 1 if rep.failed else 0


if __name__ == '__main__':
    sys.exit(main())
