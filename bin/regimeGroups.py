#!/usr/bin/env python3
"""regimeGroups: the dimensionless groups that decide a drying granule's morphology.

    python3 bin/regimeGroups.py [--markdown]

The morphology comes from one competition (paper, section 4): the strength of
the wet particle network against the compression of the receding surface.
These groups say in which regime a run sits (r, m the particle's radius and
mass, U_s the surface speed, mu_d the drag viscosity, F_cap = pi r sigma
(1 + cos Theta) the largest capillary pull):

- Pi_v = 6 mu_d U_s / (sigma (1 + cos Theta)): viscous drag on a particle the
  surface carries against the largest capillary pull (= 4 Ca). Small: the
  surface compresses the shell with its full pull.
- zeta = 6 pi mu_d r / (2 sqrt(2 pi sigma m)): the damping ratio of a particle
  in the capillary well (stiffness 2 pi sigma); the Stokes number of the snap
  is St = 1/(2 zeta). zeta << 1: the snap's energy rattles the packing.
- Gamma = bond pull-off / F_cap: the wet bond's strength against the pull.
  With eq. 9 on the present intersection a bond pulls off at (4/27) F_eq,
  F_eq = 18 pi^3 rBar^2 omega^3 / Ebar^2 (cohesive equilibrium); with the
  largest intersection (cohesionArea maximum) at omega A(h_load), h_load the
  Hertz overlap under one capillary pull.
- h_eq/r = (3 pi omega sqrt(rBar)/Ebar)^2/r: the cohesive equilibrium overlap
  (Hertz and eq. 9 hold for h << r; the solver stops at 0.2).
- t_dry/t_snap: the drying time rho_l R0^2/(2 D dc) against the capillary
  relaxation time (overdamped 3 mu_d r/sigma, else the period
  2 pi sqrt(m/(2 pi sigma))).
- omega_i l/sigma (fig. 10, l the granule diameter, taken as 0.8 of the drop's).
- e_snap: the restitution coefficient of eq. 7-8's contact (gamma) at the
  speed the capillary force gives a particle against the drag (or, drag off,
  the speed of the capillary well's energy); a wet collision at St < 10
  does not rebound (lubrication), so e_snap should be small.
- Lambda_dry = W_bond / U_load: the work to pull a dry bond (omega_o) apart
  against the elastic energy a contact stores under one capillary pull.
  Below 1 a dried shell springs apart when the surface that pressed it
  has passed (present area; with the largest area the bond keeps the area
  of its load, W = omega A(h_load) h_load).

Every figure comes from the parameters below; nothing is fitted.
"""
import math
import sys

# Table 1 and the paper's case (SI units)
r = 10e-6            # particle radius
rho_p = 2000.0       # particle density
rho_l = 1000.0       # liquid density
nu_l = 1e-4          # liquid kinematic viscosity (the suspension's)
sigma0 = 7.07e-3     # surface tension
theta = math.radians(60)
D = 2.07e-5          # vapour diffusivity
R0 = 250e-6          # drop radius
nu_p = 0.3           # Poisson's ratio (chosen)
dc_real = 2.4        # film concentration at 150 degC, dry air [kg/m^3]

m = 4.0/3.0*math.pi*r**3*rho_p
rBar = r/2
Fcap0 = math.pi*r*sigma0*(1 + math.cos(theta))


def restitution(gamma, E, v0):
    """Restitution of two equal particles at approach speed v0 (Hertz + eq. 8)"""
    Es = E/(2*(1 - nu_p**2))
    kh = 4.0/3.0*Es*math.sqrt(rBar)
    me = m/2
    h, v = 0.0, v0
    dt = 2e-3*(me**2/(rBar*Es**2*v0))**0.2
    while True:
        a = (-kh*max(h, 0)**1.5 - gamma*math.sqrt(rBar*max(h, 0))*v)/me
        v += a*dt
        h += v*dt
        if h < 0:
            return max(0.0, -v/v0)
        if v < 0 and abs(v) < 1e-6*v0 and h > 0:
            return 0.0


def dry_bond_ratio(E, omega_o, Fcap, area):
    """Lambda_dry: pull-off work of a dry bond / elastic energy under Fcap"""
    Es = E/(2*(1 - nu_p**2))
    kh = 4.0/3.0*Es*math.sqrt(rBar)
    h_load = (Fcap/kh)**(2.0/3.0)
    U_load = 0.4*kh*h_load**2.5
    if area == 'current':
        # net attraction 2 pi rBar omega h - kh h^1.5 between 0 and h_eq
        h_eq = (2*math.pi*rBar*omega_o/kh)**2
        W = math.pi*rBar*omega_o*h_eq**2 - 0.4*kh*h_eq**2.5
    else:
        W = omega_o*2*math.pi*rBar*h_load*h_load
    return W/U_load


def wet_bond_ratio(E, omega, sigma, radius=r, contact_angle=theta, poisson=nu_p):
    """Gamma on the present area: the pull-off force of a bond at its cohesive
    equilibrium, (4/27) 18 pi^3 rBar^2 omega^3/Ebar^2, against the largest
    capillary pull pi r sigma (1 + cos Theta); two equal particles of radius r"""
    Ebar = E/(1 - poisson**2)
    rb = radius/2
    F_bond = (4.0/27.0)*18*math.pi**3*rb**2*omega**3/Ebar**2
    return F_bond/(math.pi*radius*sigma*(1 + math.cos(contact_angle)))


def groups(mu_d, dc, E, omega, sigma_factor=1.0, area='current', gamma=5.0,
           omega_o=150e3):
    sigma = sigma0*sigma_factor
    Fcap = math.pi*r*sigma*(1 + math.cos(theta))
    Ebar = E/(1 - nu_p**2)
    Us = D*dc/(rho_l*R0)                      # at the start; grows as 1/R
    t_dry = rho_l*R0**2/(2*D*dc)
    k = 2*math.pi*sigma
    zeta = 6*math.pi*mu_d*r/(2*math.sqrt(k*m)) if mu_d > 0 else 0.0
    Pi_v = 6*mu_d*Us/(sigma*(1 + math.cos(theta)))
    if zeta >= 1:
        t_snap = 6*math.pi*mu_d*r/k
    else:
        t_snap = 2*math.pi*math.sqrt(m/k)
    h_eq = (3*math.pi*omega*math.sqrt(rBar)/Ebar)**2
    if area == 'current':
        Gamma = wet_bond_ratio(E, omega, sigma)
    else:
        h_load = (3*Fcap/(2*Ebar*math.sqrt(rBar)))**(2.0/3.0)
        Gamma = omega*2*math.pi*rBar*h_load/Fcap
    l = 0.8*2*R0
    v_snap = Fcap/(6*math.pi*mu_d*r) if mu_d > 0 else math.sqrt(Fcap*r/m)
    return {
        'U_s [mm/s]': 1e3*Us, 't_dry [ms]': 1e3*t_dry, 'Pi_v': Pi_v,
        'zeta': zeta, 'St': (1/(2*zeta) if zeta > 0 else float('inf')),
        'Gamma': Gamma, 'h_eq/r': h_eq/r,
        't_dry/t_snap': t_dry/t_snap, 'omega_i l/sigma': omega*l/sigma,
        'e_snap': restitution(gamma, E, min(v_snap, 1.0)),
        'Lambda_dry': dry_bond_ratio(E, omega_o, Fcap, area),
    }


def row(name, g):
    def f(v):
        if v == float('inf'):
            return 'inf'
        return ('%.3g' % v)
    return '| ' + name + ' | ' + ' | '.join(f(v) for v in g.values()) + ' |'


def main(argv):
    cases = [
        # name, mu_d, dc, E, omega_i, sigma factor, area, gamma
        # the paper gives no E: its rows take the one chosen here
        ('paper, Table 1, water at 150 degC (drag off)', 0.0, dc_real, CHOSEN_E, 75e3, 1, 'current', 5),
        ('same with the suspension\'s Stokes drag (mu = 0.1 Pa s)', 0.1, dc_real, CHOSEN_E, 75e3, 1, 'current', 5),
        ('tutorial before (drag of the mixture, dc 150, maximum area)', 0.1, 150, 1e7, 75e3, 1, 'maximum', 5),
    ]
    cases += [tuple(c) for c in CHOSEN]
    keys = list(groups(0.1, 150, 1e7, 75e3).keys())
    print('| case | ' + ' | '.join(keys) + ' |')
    print('|' + '---|'*(len(keys) + 1))
    for c in cases:
        print(row(c[0], groups(*c[1:])))
    print()
    print('Gamma over the wet cohesions of the studies (E = %.3g Pa, sigma0, present area):' % CHOSEN_E)
    for w in (5e3, 15e3, 25e3, 75e3, 150e3, 175e3, 350e3):
        g = groups(CHOSEN_MU, CHOSEN_DC, CHOSEN_E, w)
        gm = groups(CHOSEN_MU, CHOSEN_DC, CHOSEN_E, w, 1, 'maximum')
        print('  omega_i = %6.0f N/m^2: Gamma %.3g (maximum area %.3g), h_eq/r %.3g, omega_i l/sigma %.3g'
              % (w, g['Gamma'], gm['Gamma'], g['h_eq/r'], g['omega_i l/sigma']))
    print()
    lo, hi = young_modulus_window()
    print('E window: Lambda_dry >= 1 at omega_o = 150 kN/m^2, sigma0 needs E <= %.3g Pa; '
          'h_eq/r <= %.2g at omega = 350 kN/m^2 needs E >= %.3g Pa; chosen %.3g Pa'
          % (hi, H_EQ_MAX, lo, CHOSEN_E))
    return 0


def young_modulus_window():
    """The E that keeps a dried shell bonded at Table 1's omega_o (Lambda_dry
    >= 1 at sigma0) and Hertz's overlaps small at the studies' largest
    cohesion (h_eq/r <= H_EQ_MAX at 350 kN/m^2): (lowest, highest) [Pa].
    Lambda_dry falls as E^(-10/3), h_eq as E^-2: bisect each on a log scale."""
    def bisect(f, a, b):
        for _ in range(100):
            c = math.sqrt(a*b)
            if f(a)*f(c) <= 0:
                b = c
            else:
                a = c
        return math.sqrt(a*b)
    hi = bisect(lambda E: groups(CHOSEN_MU, CHOSEN_DC, E, 150e3)['Lambda_dry'] - 1, 1e5, 1e10)
    lo = bisect(lambda E: groups(CHOSEN_MU, CHOSEN_DC, E, 350e3)['h_eq/r'] - H_EQ_MAX, 1e5, 1e10)
    return lo, hi


# The largest cohesive equilibrium overlap the contact law is trusted with
# (Hertz and eq. 9 are small-overlap laws; the solver stops at 0.2)
H_EQ_MAX = 0.1

# The choice (tutorials/singleGranule/README.md says why); below sigma0 the
# studies dry at c_f = CHOSEN_DC sigma/sigma0 (validation/paperStudies/
# runGranule), which keeps Pi_v at its sigma0 value
CHOSEN_MU = 6.5e-3
CHOSEN_DC = 150.0
CHOSEN_E = 7e6
CHOSEN_GAMMA = 20.0
CHOSEN = [
    ('chosen, sigma0', CHOSEN_MU, CHOSEN_DC, CHOSEN_E, 75e3, 1, 'current', CHOSEN_GAMMA),
    ('chosen, sigma0/10 at the tutorial\'s speed', CHOSEN_MU, CHOSEN_DC, CHOSEN_E, 75e3, 0.1, 'current',
     CHOSEN_GAMMA),
    ('chosen, sigma0/10 (the studies: c_f in proportion to sigma)', CHOSEN_MU, CHOSEN_DC*0.1, CHOSEN_E, 75e3, 0.1,
     'current', CHOSEN_GAMMA),
    ('chosen, 10 sigma0', CHOSEN_MU, CHOSEN_DC, CHOSEN_E, 75e3, 10, 'current', CHOSEN_GAMMA),
    ('chosen, sigma0, cohesionArea maximum', CHOSEN_MU, CHOSEN_DC, CHOSEN_E, 75e3, 1, 'maximum',
     CHOSEN_GAMMA),
]

if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
