#!/usr/bin/env python3
"""Total momentum of fluid + particles in a case at every written time.

Fluid: sum over cells of rho*U*V with rho = alpha*rho_l + (1-alpha)*rho_g (the
mixture of the VoF), V from a uniform blockMesh box (cells of equal volume).
Particles: sum of m*v with m = rho_p*pi*d^3/6. Prints one line per time:
  t  Pfluid(x y z)  Pparticles(x y z)  nParticles  KEparticles  sum_i m_i |v_i|
"""
import os, sys, re, math
sys.path.insert(0, os.path.join(os.environ.get("SPRAYGRANULE_DIR", "../.."), "bin"))
import foamField

case, rhoL, rhoG, rhoP, V = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])


def lagr(path):
    txt = open(path).read()
    i = txt.index("FoamFile")
    j = txt.index("}", i)
    m = re.search(r"\n(\d+)\s*\{\s*([^}]*)\}", txt[j:])   # uniform list n{value}
    if m:
        n, v = int(m.group(1)), m.group(2).strip()
        if v.startswith("("):
            return [[float(x) for x in v.strip("()").split()]] * n
        return [float(v)] * n
    m = re.search(r"\n(\d+)\s*\n?\(", txt[j:])
    if not m:
        return None
    n = int(m.group(1))
    body = txt[j + m.end():]
    if body.lstrip().startswith("("):
        out = [[float(x) for x in vm.group(1).split()] for vm in re.finditer(r"\(([^()]*)\)", body)][:n]
    else:
        out = [float(x) for x in body.split(None, n)[:n]]
    return out


times = sorted((t for t in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", t)), key=float)
for t in times:
    d = os.path.join(case, t)
    if not os.path.isfile(os.path.join(d, "U")):
        continue
    U = foamField.read_internal(os.path.join(d, "U"))
    a = foamField.read_internal(os.path.join(d, "alpha.water"))
    n = len(U) if not isinstance(U, tuple) else (len(a) if not isinstance(a, tuple) else 0)
    if isinstance(U, tuple):
        U = [U[1]] * n
    if isinstance(a, tuple):
        a = [a[1]] * n
    Pf = [0.0, 0.0, 0.0]
    for ui, ai in zip(U, a):
        rho = ai * rhoL + (1 - ai) * rhoG
        for k in range(3):
            Pf[k] += rho * ui[k] * V
    Pp = [0.0, 0.0, 0.0]
    ke = 0.0
    gross = 0.0
    nP = 0
    ld = os.path.join(d, "lagrangian", "kinematicCloud")
    if os.path.isfile(os.path.join(ld, "U")) and os.path.isfile(os.path.join(ld, "d")):
        Up = lagr(os.path.join(ld, "U"))
        dp = lagr(os.path.join(ld, "d"))
        if Up and dp:
            nP = len(Up)
            for u, dd in zip(Up, dp):
                m = rhoP * math.pi * dd**3 / 6
                for k in range(3):
                    Pp[k] += m * u[k]
                ke += 0.5 * m * sum(x * x for x in u)
                gross += m * math.sqrt(sum(x * x for x in u))
    print(t, *("%.10e" % x for x in Pf), *("%.10e" % x for x in Pp), nP, "%.6e" % ke, "%.6e" % gross)
