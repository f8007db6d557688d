#!/usr/bin/python3
"""The figures of the DEM contact-law verification (demContact.py)."""
import os

import reference as ref
from demCases import EBAR, R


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
