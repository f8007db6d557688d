#!/usr/bin/python3
"""Make a demContact case from cases/pair: particles given as
(x y z) (u v w) d triples, contact coefficients as keyword=value.

Usage: makeCase.py <caseDir> <application> <endTime> <deltaT> <particles> key=value ...
  particles: 'x,y,z:u,v,w:d;...'  (SI units)
"""
import os
import shutil
import sys

here = os.path.dirname(os.path.abspath(__file__))
template = os.path.join(here, '..', 'cases', 'pair')

defaults = dict(E='1e7', NU='0.3', GAMMA='0', KAPPA='0', MU='0',
                OMEGAWET='0', OMEGADRY='0', STEPS='50', WALLMODEL='noWall',
                ALPHA='uniform 0', GRAVITY='0', FORCES='', WRITEINTERVAL='1',
                COLLISIONMODEL='pairCollision', ROTATION='free',
                ADAPTIVE='no', DAMPINGSTEPS='1.25', PATCHMODEL='none',
                WALLINTERACTION='rebound')


def make(case, app, endTime, deltaT, parts, *keyValues):
    values = dict(defaults)
    for kv in keyValues:
        k, v = kv.split('=', 1)
        values[k.upper()] = v
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(template, case)

    # One manualInjection per particle: each has its own U0
    inj = []
    for i, p in enumerate(parts.split(';')):
        x, u, d = p.split(':')
        pos = '(' + x.replace(',', ' ') + ')'
        vel = '(' + u.replace(',', ' ') + ')'
        name = 'positions%d' % i
        with open(os.path.join(case, 'constant', name), 'w') as f:
            f.write('FoamFile\n{\n    version 2.0;\n    format ascii;\n'
                    '    class vectorField;\n    object %s;\n}\n\n1\n(\n%s\n)\n'
                    % (name, pos))
        inj.append(
            '        particle%d\n        {\n'
            '            type            manualInjection;\n'
            '            massTotal       0;\n'
            '            parcelBasisType fixed;\n'
            '            nParticle       1;\n'
            '            SOI             0;\n'
            '            positionsFile   "%s";\n'
            '            U0              %s;\n'
            '            sizeDistribution\n            {\n'
            '                type fixedValue;\n'
            '                fixedValueDistribution { value %s; }\n'
            '            }\n        }' % (i, name, vel, d))
    values['INJECTORS'] = '\n'.join(inj)
    # The engine's walls: the flat wall patches as planes, with the
    # particle-wall coefficients = the pair ones, as granularWall here
    values['WALLS'] = 'planes' if values['WALLMODEL'] == 'granularWall' else 'none'

    src = os.path.join(case, 'constant', 'kinematicCloudProperties.template')
    text = open(src).read()
    for k, v in values.items():
        text = text.replace('@%s@' % k, v)
    open(os.path.join(case, 'constant', 'kinematicCloudProperties'), 'w').write(text)
    os.remove(src)

    for f in [os.path.join(case, '0', 'alpha.water'),
              os.path.join(case, 'constant', 'g')]:
        text = open(f).read()
        for k, v in values.items():
            text = text.replace('@%s@' % k, v)
        open(f, 'w').write(text)

    cd = os.path.join(case, 'system', 'controlDict')
    text = open(cd).read()
    text = text.replace('@APPLICATION@', app).replace('@ENDTIME@', endTime)
    text = text.replace('@DELTAT@', deltaT)
    text = text.replace('@WRITEINTERVAL@', values['WRITEINTERVAL'])
    open(cd, 'w').write(text)


def main():
    make(*sys.argv[1:])


if __name__ == '__main__':
    main()
