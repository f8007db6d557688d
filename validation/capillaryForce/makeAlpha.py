#!/usr/bin/env python3
"""Write 0/alpha.water of a flat liquid surface z = z0 (liquid below) on the
uniform column of system/blockMeshDict.template.

Profiles (cell averages, both exact for the plane):
  sharp   the volume fraction of liquid in each cell: the interface lies in
          one layer of cells, what a geometric initialisation gives;
  smooth  the cell average of 0.5*(1 - tanh((z - z0)/eps)), eps = dz/2:
          a band of about 2-3 cells, the width MULES keeps in interFoam.
Usage: makeAlpha.py caseDir nxy nz dz z0 sharp|smooth
"""
import math
import sys

case, nxy, nz, dz, z0, profile = sys.argv[1:7]
nxy, nz, dz, z0 = int(nxy), int(nz), float(dz), float(z0)


def alpha_layer(k):
    zb, zt = k*dz, (k + 1)*dz
    if profile == "sharp":
        return min(max((z0 - zb)/dz, 0.0), 1.0)
    eps = 0.5*dz
    # integral of tanh((z - z0)/eps) dz = eps*ln(cosh((z - z0)/eps))
    def lncosh(x):
        x = abs(x)
        return x + math.log1p(math.exp(-2*x)) - math.log(2)
    mean_tanh = eps*(lncosh((zt - z0)/eps) - lncosh((zb - z0)/eps))/dz
    return 0.5*(1 - mean_tanh)


values = []
for k in range(nz):
    a = alpha_layer(k)
    values.extend([a]*(nxy*nxy))

with open(case + "/0/alpha.water", "w") as f:
    f.write("""FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      alpha.water;
}
dimensions      [0 0 0 0 0 0 0];
""")
    f.write("internalField   nonuniform List<scalar>\n%d\n(\n" % len(values))
    f.write("\n".join("%.12g" % v for v in values))
    f.write("\n);\nboundaryField\n{\n    walls { type zeroGradient; }\n}\n")
