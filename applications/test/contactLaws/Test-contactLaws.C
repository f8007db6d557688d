/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    Test-contactLaws

Description
    GoogleTest unit tests of the pure contact laws (contactLaws/), eqs. 7-10
    and 15-16 of Breinlinger et al. (2015). Every test compares with an
    analytic number and a stated tolerance. Dynamic tests integrate two
    spheres with velocity Verlet (half kick, drift, force, half kick: the
    scheme of OpenFOAM's CollidingCloud) using only the pure functions.

\*---------------------------------------------------------------------------*/

#include "symmTensor.H"
#include "tensor.H"
#include "Random.H"
#include <gtest/gtest.h>

#include "contactLaw.H"

using namespace Foam;
using namespace Foam::contactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

const scalar pi = constant::mathematical::pi;

// Base parameters: the paper's scale (r = 10 um, rho = 2000 kg/m^3) with a
// soft modulus (paper-notes.md)
const scalar r0 = 1e-5;
const scalar rho0 = 2000;
const scalar E0 = 1e7;
const scalar nu0 = 0.3;

struct body
{
    vector x;
    vector v;
    vector w;
    scalar r;
    scalar m;
    scalar I;
    vector f;
    vector t;
};


body makeBody(const vector& x, const vector& v, const scalar r)
{
    body b;
    b.x = x;
    b.v = v;
    b.w = Zero;
    b.r = r;
    b.m = rho0*4.0/3.0*pi*r*r*r;
    b.I = 0.4*b.m*r*r;
    b.f = Zero;
    b.t = Zero;
    return b;
}


contactParameters makeParameters
(
    const scalar gamma,
    const scalar kappa,
    const scalar mu,
    const scalar omega
)
{
    contactParameters p;
    p.Ebar = effectiveModulus(E0, nu0);
    p.gamma = gamma;
    p.kappa = kappa;
    p.mu = mu;
    p.omega = omega;
    p.cohesionAreaMaximum = false;
    return p;
}


//- Contact forces of the pair on both bodies (third law, torques), with
//  the pair's largest-overlap history (used by cohesionArea maximum)
contactForce applyContact
(
    body& a,
    body& b,
    const contactParameters& p,
    const scalar dt,
    vector& xi,
    scalar& hMax
)
{
    const contactGeometry g =
        makeContactGeometry(a.x, b.x, a.r, b.r, a.v, b.v, a.w, b.w);
    const contactForce cf = contactLaw(g, p, dt, xi, hMax);
    const vector F(cf.total());
    a.f = F;
    b.f = -F;
    a.t = (-a.r*g.n) ^ cf.Ft;
    b.t = (b.r*g.n) ^ (-cf.Ft);
    return cf;
}


//- Without an overlap history (the present-area cohesion)
contactForce applyContact
(
    body& a,
    body& b,
    const contactParameters& p,
    const scalar dt,
    vector& xi
)
{
    scalar hMax = 0;
    return applyContact(a, b, p, dt, xi, hMax);
}


scalar overlap(const body& a, const body& b)
{
    return a.r + b.r - mag(a.x - b.x);
}


//- Result of one head-on collision
struct impact
{
    scalar duration;
    scalar restitution;
    scalar energyRatio;
    scalar maxEnergyError;
    scalar maxOverlap;
};


//- Head-on impact of two equal spheres at relative speed v, nSteps per
//  Hertz contact time; contact start and end found by linear
//  interpolation of the overlap through zero
impact headOn(const scalar v, const scalar gamma, const scalar nSteps)
{
    body a = makeBody(vector(-r0 - 0.01*r0, 0, 0), vector(0.5*v, 0, 0), r0);
    body b = makeBody(vector(r0 + 0.01*r0, 0, 0), vector(-0.5*v, 0, 0), r0);

    const contactParameters p = makeParameters(gamma, 0, 0, 0);
    const scalar mStar = 0.5*a.m;
    const scalar rBar = 0.5*r0;
    const scalar tc = hertzContactTime(mStar, rBar, p.Ebar, v);
    const scalar dt = tc/nSteps;

    const scalar KE0 = 0.5*a.m*magSqr(a.v) + 0.5*b.m*magSqr(b.v);

    vector xi(Zero);
    scalar t = 0;
    scalar tStart = -1;
    scalar tEnd = -1;
    scalar maxErr = 0;
    scalar hOld = overlap(a, b);
    scalar hPeak = 0;

    for (label step = 0; step < 100*nSteps && tEnd < 0; ++step)
    {
        a.v += 0.5*dt*a.f/a.m;
        b.v += 0.5*dt*b.f/b.m;
        a.x += dt*a.v;
        b.x += dt*b.v;
        t += dt;

        const scalar h = overlap(a, b);
        hPeak = Foam::max(hPeak, h);
        if (hOld <= 0 && h > 0)
        {
            tStart = t - dt*h/(h - hOld);
        }
        else if (hOld > 0 && h <= 0)
        {
            tEnd = t - dt*h/(h - hOld);
        }
        hOld = h;

        applyContact(a, b, p, dt, xi);
        a.v += 0.5*dt*a.f/a.m;
        b.v += 0.5*dt*b.f/b.m;

        if (gamma == 0)
        {
            const scalar E =
                0.5*a.m*magSqr(a.v) + 0.5*b.m*magSqr(b.v)
              + hertzEnergy(p.Ebar, rBar, h);
            maxErr = Foam::max(maxErr, mag(E - KE0)/KE0);
        }
    }

    impact res;
    res.duration = tEnd - tStart;
    res.restitution = -(a.v.x() - b.v.x())/v;
    res.energyRatio =
        (0.5*a.m*magSqr(a.v) + 0.5*b.m*magSqr(b.v))/KE0;
    res.maxEnergyError = maxErr;
    res.maxOverlap = hPeak;
    return res;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Single laws * * * * * * * * * * * * * * * * //

TEST(hertzNormal, impactOverlap)
{
    // The energy identity, and the largest overlap of an elastic impact
    // integrated at 400 steps per contact (sampled: below the peak by
    // O(1/nSteps^2))
    const body a = makeBody(Zero, Zero, r0);
    const scalar mStar = 0.5*a.m;
    const scalar rBar = 0.5*r0;
    const scalar Ebar = makeParameters(0, 0, 0, 0).Ebar;
    const scalar v = 0.2;
    const scalar hI = hertzImpactOverlap(mStar, rBar, Ebar, v);
    EXPECT_NEAR(hertzEnergy(Ebar, rBar, hI)/(0.5*mStar*v*v), 1, 1e-12);
    EXPECT_NEAR(headOn(v, 0, 400).maxOverlap/hI, 1, 1e-4);
}


TEST(viscousDamping, largestEigenvalueBound)
{
    // Exact for one contact and for an isotropic tensor, above the largest
    // eigenvalue (and within 2x of it) for sums of contacts
    const vector n1(vector(1, 2, -2)/3);
    EXPECT_NEAR(largestEigenvalueBound(5*sqr(n1)), 5, 1e-12);
    EXPECT_NEAR(largestEigenvalueBound(symmTensor(3, 0, 0, 3, 0, 3)), 3, 1e-12);

    Random rnd(7);
    for (label k = 0; k < 200; ++k)
    {
        symmTensor D(Zero);
        const label nC = 1 + k % 12;
        for (label c = 0; c < nC; ++c)
        {
            vector n(rnd.sample01<vector>() - vector::uniform(0.5));
            n /= mag(n) + VSMALL;
            D += rnd.sample01<scalar>()*sqr(n);
        }
        const scalar exact = cmptMax(eigenValues(D));
        const scalar bound = largestEigenvalueBound(D);
        EXPECT_GE(bound, exact*(1 - 1e-12));
        EXPECT_LE(bound, 2*exact);
    }
}


TEST(intersectionArea, equalSpheres)
{
    // r = 1, d = 1.5: a^2 = r^2 - (d/2)^2 = 0.4375
    EXPECT_NEAR(intersectionArea(1, 1, 1.5), pi*0.4375, 1e-12);
}


TEST(intersectionArea, unequalSpheres)
{
    // rI = 2, rJ = 1, d = 2.5: plane at x = (d^2 + rI^2 - rJ^2)/(2d) = 1.85
    // from i, a^2 = rI^2 - x^2 = 0.5775
    EXPECT_NEAR(intersectionArea(2, 1, 2.5), pi*0.5775, 1e-12);
    // Symmetric in the radii
    EXPECT_DOUBLE_EQ(intersectionArea(2, 1, 2.5), intersectionArea(1, 2, 2.5));
}


TEST(intersectionArea, limits)
{
    // Small overlap: A -> 2 pi rBar h (relative error O(h/r))
    const scalar rI = 1e-5;
    const scalar rJ = 3e-5;
    const scalar h = 1e-10;
    const scalar rBar = rI*rJ/(rI + rJ);
    EXPECT_NEAR
    (
        intersectionArea(rI, rJ, rI + rJ - h)/(2*pi*rBar*h),
        1.0,
        1e-4
    );
    // Apart, touching inside and wholly inside: no circle
    EXPECT_EQ(intersectionArea(1, 1, 2.1), 0);
    EXPECT_EQ(intersectionArea(2, 1, 1.0), 0);
    EXPECT_EQ(intersectionArea(2, 1, 0.5), 0);
    // Largest circle, radius of the small sphere at d = sqrt(rI^2 - rJ^2)
    EXPECT_NEAR(intersectionArea(2, 1, std::sqrt(3.0)), pi, 1e-12);
}


TEST(intersectionArea, wall)
{
    // The disc a plane cuts from a sphere: pi (r^2 - d^2), the limit of the
    // sphere-sphere circle for an infinite second radius
    EXPECT_NEAR(wallIntersectionArea(1, 0.6), pi*0.64, 1e-12);
    EXPECT_EQ(wallIntersectionArea(1, 1.2), 0);
    EXPECT_NEAR
    (
        intersectionArea(1, 1e6, 1e6 + 0.6)/wallIntersectionArea(1, 0.6),
        1.0,
        1e-5
    );

    // Wall geometry: normal from the wall to the centre, rBar = r, the
    // wall's velocity subtracted, rotation at the contact point
    const contactGeometry g = makeWallContactGeometry
    (
        vector(0, 0, 0.9), vector(0, 0, 0), 1,
        vector(1, 0, -0.5), vector(0, 2, 0), vector(0.25, 0, 0)
    );
    EXPECT_NEAR(g.h, 0.1, 1e-15);
    EXPECT_NEAR(g.rBar, 1, 1e-15);
    EXPECT_NEAR(g.n.z(), 1, 1e-15);
    // v - Uwall - (r w) x n = (0.75, 0, -0.5) - (2, 0, 0)
    EXPECT_NEAR(g.vRel.x(), -1.25, 1e-15);
    EXPECT_NEAR(g.vRel.z(), -0.5, 1e-15);
    EXPECT_NEAR(g.area, pi*(1 - 0.81), 1e-12);
}


TEST(hertz, forceAndEnergy)
{
    const scalar Ebar = effectiveModulus(E0, nu0);
    EXPECT_NEAR(Ebar, 1e7/0.91, 1e-6);

    // (2/3) Ebar sqrt(rBar) h^{3/2} at rBar = 5e-6, h = 1e-7
    const scalar F = hertzForceMag(Ebar, 5e-6, 1e-7);
    const scalar expected =
        2.0/3.0*(1e7/0.91)*std::sqrt(5e-6)*std::pow(1e-7, 1.5);
    EXPECT_NEAR(F/expected, 1.0, 1e-12);

    // The energy is the integral of the force: central difference
    const scalar dh = 1e-12;
    const scalar dEdh =
        (hertzEnergy(Ebar, 5e-6, 1e-7 + dh) - hertzEnergy(Ebar, 5e-6, 1e-7 - dh))
       /(2*dh);
    EXPECT_NEAR(dEdh/F, 1.0, 1e-6);

    EXPECT_EQ(hertzForceMag(Ebar, 5e-6, -1e-7), 0);
}


TEST(hertz, rayleighTime)
{
    // pi r sqrt(rho/G)/(0.1631 nu + 0.8766) by hand for the base set:
    // G = 1e7/2.6, sqrt(2000/G) = 0.0228035, times pi*1e-5 over 0.92553
    EXPECT_NEAR(rayleighTime(r0, rho0, E0, nu0)/7.7404e-7, 1.0, 1e-3);
}


TEST(damping, opposesNormalVelocity)
{
    contactGeometry g = makeContactGeometry
    (
        vector(0, 0, 0), vector(1.9, 0, 0), 1, 1,
        vector(1, 0.3, 0), vector(0, 0, 0), Zero, Zero
    );
    // Approaching along -n (n = -x): F = -gamma sqrt(rBar h) (v.n) n
    const vector F = dampingForce(g, 2.0);
    const scalar expected = 2.0*std::sqrt(0.5*0.1)*1.0;
    EXPECT_NEAR(F.x(), -expected, 1e-12);
    EXPECT_NEAR(F.y(), 0, 1e-15);
}


TEST(effectiveCohesion, rule)
{
    const scalar wet = 20e3;
    const scalar dry = 150e3;
    EXPECT_DOUBLE_EQ(effectiveCohesion(1, 1, wet, dry), wet);
    EXPECT_DOUBLE_EQ(effectiveCohesion(0.5, 0.5, wet, dry), wet);
    EXPECT_DOUBLE_EQ(effectiveCohesion(1, 0, wet, dry), wet);
    EXPECT_DOUBLE_EQ(effectiveCohesion(0, 0, wet, dry), dry);
    EXPECT_DOUBLE_EQ(effectiveCohesion(-0.01, 0, wet, dry), dry);
    EXPECT_NEAR(effectiveCohesion(0.25, 0.25, wet, dry), 0.5*(wet + dry), 1e-9);
    EXPECT_NEAR(effectiveCohesion(0.1, 0.2, wet, dry), dry + 0.3*(wet - dry), 1e-9);
}


TEST(effectiveCohesion, sweepIsContinuous)
{
    // alpha swept from 1 to 0 (plus overshoots); the largest jump between
    // samples must not exceed the slope 2 |wet - dry| times the step
    const scalar wet = 20e3;
    const scalar dry = 150e3;
    const label n = 10000;
    const scalar da = 1.2/n;
    scalar prev = effectiveCohesion(1.1, 1.1, wet, dry);
    scalar maxJump = 0;
    for (label i = 1; i <= n; ++i)
    {
        const scalar a = 1.1 - i*da;
        const scalar w = effectiveCohesion(a, a, wet, dry);
        maxJump = Foam::max(maxJump, mag(w - prev));
        EXPECT_GE(w, wet - 1e-9);
        EXPECT_LE(w, dry + 1e-9);
        prev = w;
    }
    EXPECT_LE(maxJump, 2*(dry - wet)*da*(1 + 1e-9));
}


// * * * * * * * * * * * * * * * Friction * * * * * * * * * * * * * * * * * //

TEST(friction, stickFollowsKappa)
{
    // Fixed overlap, tangential slip below the Coulomb limit
    const contactGeometry g = makeContactGeometry
    (
        vector(0, 0, 0), vector(0, 0, -1.99e-5), 1e-5, 1e-5,
        vector(1e-3, 0, 0), Zero, Zero, Zero
    );
    const scalar kappa = 100;
    const scalar mu = 0.5;
    const scalar Fn = 1e-3;
    vector xi(Zero);
    bool sliding = true;
    const scalar dt = 1e-6;
    vector F(Zero);
    for (label i = 0; i < 10; ++i)
    {
        F = tangentialForce(g, kappa, mu, Fn, dt, xi, sliding);
    }
    const scalar kT = kappa*std::sqrt(g.h/g.rBar);
    EXPECT_FALSE(sliding);
    EXPECT_NEAR(xi.x(), 1e-8, 1e-20);
    EXPECT_NEAR(F.x(), -kT*1e-8, 1e-12*kT*1e-8);
}


TEST(friction, slipAtCoulombLimit)
{
    const contactGeometry g = makeContactGeometry
    (
        vector(0, 0, 0), vector(0, 0, -1.99e-5), 1e-5, 1e-5,
        vector(0, 1, 0), Zero, Zero, Zero
    );
    const scalar kappa = 100;
    const scalar mu = 0.5;
    const scalar Fn = 1e-6;
    vector xi(Zero);
    bool sliding = false;
    vector F(Zero);
    for (label i = 0; i < 100; ++i)
    {
        F = tangentialForce(g, kappa, mu, Fn, 1e-6, xi, sliding);
    }
    EXPECT_TRUE(sliding);
    EXPECT_NEAR(mag(F)/(mu*Fn), 1.0, 1e-12);
    EXPECT_LT(F.y(), 0);
    // The spring holds exactly the Coulomb force, no more
    const scalar kT = kappa*std::sqrt(g.h/g.rBar);
    EXPECT_NEAR(kT*mag(xi)/(mu*Fn), 1.0, 1e-12);
}


TEST(friction, historyStaysTangent)
{
    // Store a history, then turn the normal by 90 degrees: the history is
    // rotated into the new tangent plane with its length kept
    vector xi(2e-9, 0, 1e-9);
    const vector n(1, 0, 0);
    const vector xiT = projectToTangentPlane(xi, n);
    EXPECT_NEAR(xiT & n, 0, 1e-25);
    EXPECT_NEAR(mag(xiT), mag(xi), 1e-20);
}


TEST(contact, antisymmetric)
{
    // Evaluate a rotating, sliding, cohesive pair from both sides for many
    // steps, each side with its own history: forces exactly opposite
    contactParameters p = makeParameters(0.05, 50, 0.4, 1e5);
    vector xiIJ(Zero);
    vector xiJI(Zero);
    for (label i = 0; i < 200; ++i)
    {
        const scalar phi = 0.01*i;
        const vector xI(0, 0, 0);
        const vector xJ(1.98e-5*std::cos(phi), 1.98e-5*std::sin(phi), 0);
        const vector vI(0.01, -0.02*std::sin(phi), 0.003);
        const vector vJ(-0.004, 0.001, 0.02*std::cos(phi));
        const vector wI(10, 200, -50);
        const vector wJ(-30, 5, 100);
        const contactGeometry gIJ =
            makeContactGeometry(xI, xJ, 1e-5, 1e-5, vI, vJ, wI, wJ);
        const contactGeometry gJI =
            makeContactGeometry(xJ, xI, 1e-5, 1e-5, vJ, vI, wJ, wI);
        const contactForce fIJ = contactLaw(gIJ, p, 1e-8, xiIJ);
        const contactForce fJI = contactLaw(gJI, p, 1e-8, xiJI);
        ASSERT_EQ(fIJ.total(), -fJI.total());
        ASSERT_EQ(xiIJ, -xiJI);
    }
}


// * * * * * * * * * * * * * * * Dynamics * * * * * * * * * * * * * * * * * //

TEST(headOnElastic, contactTimeAndEnergy)
{
    // 50 steps per Hertz contact time: duration within 1% of t_c, kinetic
    // energy after the contact within 1e-3 of before, total energy during
    // the contact within 1%
    const impact res = headOn(0.2, 0, 50);
    const scalar mStar = 0.5*rho0*4.0/3.0*pi*std::pow(r0, 3);
    const scalar tc =
        hertzContactTime(mStar, 0.5*r0, effectiveModulus(E0, nu0), 0.2);
    EXPECT_NEAR(res.duration/tc, 1.0, 0.01);
    EXPECT_NEAR(res.energyRatio, 1.0, 1e-3);
    EXPECT_LT(res.maxEnergyError, 0.01);
    std::cout
        << "    head-on elastic, 50 steps: duration/t_c - 1 = "
        << res.duration/tc - 1
        << ", KE after/before - 1 = " << res.energyRatio - 1
        << ", max energy error = " << res.maxEnergyError << std::endl;
}


TEST(headOnElastic, convergesToExactCoefficient)
{
    // The exact coefficient is 2.9432 (15/16)^{2/5} = 2.86817; at 1000
    // steps per contact the duration must be within 0.05% of it
    const impact res = headOn(0.2, 0, 1000);
    const scalar mStar = 0.5*rho0*4.0/3.0*pi*std::pow(r0, 3);
    const scalar tc =
        hertzContactTime(mStar, 0.5*r0, effectiveModulus(E0, nu0), 0.2)
       *2.86817/2.868;
    EXPECT_NEAR(res.duration/tc, 1.0, 5e-4);
}


TEST(headOnDamped, restitutionConvergedAndSpeedDependent)
{
    // gamma = 0.3 Pa s gives e of about 0.94 at 0.2 m/s. At 50 steps e is
    // within 1% of a 5000-step reference; e falls as v rises
    const scalar gamma = 0.3;
    const impact coarse = headOn(0.2, gamma, 50);
    const impact fine = headOn(0.2, gamma, 5000);
    EXPECT_LT(fine.restitution, 0.99);
    EXPECT_GT(fine.restitution, 0.3);
    EXPECT_NEAR(coarse.restitution/fine.restitution, 1.0, 0.01);

    // Against the series for viscoelastic spheres (Ramirez, Poeschel,
    // Brilliantov, Schwager, PRE 60, 4465, 1999; continued by Schwager and
    // Poeschel 2008): e = 1 + sum h_k x^k, x = (3 gamma/(2 Ebar))
    // (rho/m*)^{2/5} v^{1/5}, rho = (2/3) Ebar sqrt(rBar); x = 0.05 here,
    // where four terms are good to ~1e-6
    {
        const scalar Ebar = effectiveModulus(E0, nu0);
        const scalar mStar = 0.5*rho0*4.0/3.0*pi*std::pow(r0, 3);
        const scalar rhoH = 2.0/3.0*Ebar*std::sqrt(0.5*r0);
        const scalar x =
            1.5*gamma/Ebar*std::pow(rhoH/mStar, 0.4)*std::pow(0.2, 0.2);
        const scalar eSeries =
            1 - 1.15344*x + 0.79826*x*x - 0.483582*x*x*x
          + 0.285279*x*x*x*x;
        EXPECT_NEAR(fine.restitution/eSeries, 1.0, 1e-4);
    }

    const impact fast = headOn(2.0, gamma, 2000);
    EXPECT_LT(fast.restitution, fine.restitution);
    std::cout
        << "    damped: e(0.2 m/s) = " << fine.restitution
        << " (50 steps: " << coarse.restitution << "), e(2 m/s) = "
        << fast.restitution << std::endl;
}


TEST(cohesion, equilibriumOverlap)
{
    // A cohesive, damped pair at rest in contact settles where
    // (2/3) Ebar sqrt(rBar) h^{3/2} = omega A(h); solve that by bisection
    const scalar omega = 1.5e5;
    const contactParameters p = makeParameters(0.5, 0, 0, omega);
    const scalar rBar = 0.5*r0;

    auto net = [&](const scalar h)
    {
        return
            hertzForceMag(p.Ebar, rBar, h)
          - omega*intersectionArea(r0, r0, 2*r0 - h);
    };
    scalar lo = 1e-12*r0;
    scalar hi = 0.5*r0;
    for (label i = 0; i < 200; ++i)
    {
        const scalar mid = 0.5*(lo + hi);
        (net(mid) < 0 ? lo : hi) = mid;
    }
    const scalar hEq = 0.5*(lo + hi);

    // Small-overlap estimate: h = (3 pi omega sqrt(rBar)/Ebar)^2
    const scalar hEst = sqr(3*pi*omega*std::sqrt(rBar)/p.Ebar);
    EXPECT_NEAR(hEq/hEst, 1.0, 0.02);

    body a = makeBody(vector(-r0, 0, 0), Zero, r0);
    body b = makeBody(vector(r0, 0, 0), Zero, r0);
    const scalar tc = hertzContactTime(0.5*a.m, rBar, p.Ebar, 0.01);
    const scalar dt = tc/100;
    vector xi(Zero);
    // Touching exactly gives no force: start with a tiny overlap
    a.x.x() += 1e-3*hEq;
    for (label step = 0; step < 200000; ++step)
    {
        a.v += 0.5*dt*a.f/a.m;
        b.v += 0.5*dt*b.f/b.m;
        a.x += dt*a.v;
        b.x += dt*b.v;
        applyContact(a, b, p, dt, xi);
        a.v += 0.5*dt*a.f/a.m;
        b.v += 0.5*dt*b.f/b.m;
    }
    EXPECT_NEAR(overlap(a, b)/hEq, 1.0, 1e-3);
    std::cout
        << "    cohesive equilibrium: h_eq/r = " << hEq/r0
        << ", simulated/h_eq - 1 = " << overlap(a, b)/hEq - 1 << std::endl;
}


TEST(cohesion, pullOffForce)
{
    // Largest tensile load the contact holds: the maximum over h of
    // omega A(h) - F_e(h). Small-overlap analytic value:
    // h* = (2 pi omega sqrt(rBar)/Ebar)^2, F = (2/3) pi omega rBar h*
    const scalar omega = 1.5e5;
    const scalar Ebar = effectiveModulus(E0, nu0);
    const scalar rBar = 0.5*r0;
    scalar Fmax = 0;
    const label n = 200000;
    for (label i = 1; i <= n; ++i)
    {
        const scalar h = 0.05*r0*i/n;
        Fmax = Foam::max
        (
            Fmax,
            omega*intersectionArea(r0, r0, 2*r0 - h)
          - hertzForceMag(Ebar, rBar, h)
        );
    }
    const scalar hStar = sqr(2*pi*omega*std::sqrt(rBar)/Ebar);
    EXPECT_NEAR(Fmax/(2.0/3.0*pi*omega*rBar*hStar), 1.0, 0.01);

    // The library's closed form (intersectionCohesion.H) is the same value
    EXPECT_NEAR(cohesionPullOff(omega, Ebar, rBar)/Fmax, 1.0, 0.01);

    // It grows as omega^3: at the paper's omega_o = 50 / 350 kN/m^2 the
    // bond of the present-area law is far below the capillary pull
    // pi r sigma (1 + cos 60 deg) = 3.3e-7 N at sigma0 = 7.07 mN/m
    const scalar Fcap = pi*r0*7.07e-3*1.5;
    EXPECT_NEAR
    (
        cohesionPullOff(3.5e5, Ebar, rBar)/cohesionPullOff(5e4, Ebar, rBar),
        343.0, 1e-9
    );
    EXPECT_LT(cohesionPullOff(5e4, Ebar, rBar), 0.01*Fcap);
    std::cout
        << "    pull-off (present area, E = 1e7 Pa, r = 10 um): "
        << cohesionPullOff(5e4, Ebar, rBar) << " / "
        << cohesionPullOff(1.5e5, Ebar, rBar) << " / "
        << cohesionPullOff(3.5e5, Ebar, rBar)
        << " N at omega = 50 / 150 / 350 kN/m^2; capillary pull " << Fcap
        << " N" << std::endl;
}


TEST(cohesion, maximumAreaKeepsTheLargestIntersection)
{
    // Static geometry: the cohesion of cohesionArea maximum is omega A at
    // the largest overlap since the contact formed; the present-area law
    // follows the overlap down; apart, the history is cleared
    const scalar omega = 5e4;
    contactParameters pMax = makeParameters(0, 0, 0, omega);
    pMax.cohesionAreaMaximum = true;
    const contactParameters pNow = makeParameters(0, 0, 0, omega);

    auto cohesionAt = [&](const scalar h, const contactParameters& p, scalar& hMax)
    {
        const contactGeometry g = makeContactGeometry
        (
            vector(-r0 + 0.5*h, 0, 0), vector(r0 - 0.5*h, 0, 0), r0, r0,
            Zero, Zero, Zero, Zero
        );
        vector xi(Zero);
        return contactLaw(g, p, 1e-9, xi, hMax).Fc.x();
    };

    const scalar h1 = 0.01*r0;
    scalar hMax = 0;
    scalar hUnused = 0;
    // Loading: both laws agree (F_c on i points towards j: +x for i at -x)
    EXPECT_NEAR
    (
        cohesionAt(h1, pMax, hMax)/cohesionAt(h1, pNow, hUnused), 1.0, 1e-12
    );
    EXPECT_NEAR(hMax/h1, 1.0, 1e-12);

    // Unloading to a tenth of the overlap: maximum keeps A(h1)
    const scalar A1 = intersectionArea(r0, r0, 2*r0 - h1);
    EXPECT_NEAR(cohesionAt(0.1*h1, pMax, hMax)/(omega*A1), 1.0, 1e-12);
    EXPECT_NEAR(hMax/h1, 1.0, 1e-12);
    const scalar A01 = intersectionArea(r0, r0, 2*r0 - 0.1*h1);
    EXPECT_NEAR(cohesionAt(0.1*h1, pNow, hUnused)/(omega*A01), 1.0, 1e-12);

    // Reloading beyond h1 raises the history
    cohesionAt(2*h1, pMax, hMax);
    EXPECT_NEAR(hMax/(2*h1), 1.0, 1e-12);

    // Apart: no force and a cleared history; a new contact starts afresh
    EXPECT_EQ(cohesionAt(-0.1*h1, pMax, hMax), 0);
    EXPECT_EQ(hMax, 0);
    EXPECT_NEAR
    (
        cohesionAt(0.1*h1, pMax, hMax)/(omega*A01), 1.0, 1e-12
    );

    // The overload without a history is the present-area law
    const contactGeometry g = makeContactGeometry
    (
        vector(-r0 + 0.05*h1, 0, 0), vector(r0 - 0.05*h1, 0, 0), r0, r0,
        Zero, Zero, Zero, Zero
    );
    vector xi(Zero);
    EXPECT_NEAR(contactLaw(g, pMax, 1e-9, xi).Fc.x()/(omega*A01), 1.0, 1e-12);
}


TEST(cohesion, pressedBondHoldsWhatItsAreaCarries)
{
    // Dynamics: a damped pair is pressed together by an external load P
    // (a capillary-sized 3.3e-7 N), which is then turned into a pull T.
    // The present-area bond lets go above cohesionPullOff (2e-9 N at 50
    // kN/m^2); the maximum-area bond holds a pull up to omega A(h_max)
    const scalar omega = 5e4;
    const scalar P = 3.3e-7;
    const scalar rBar = 0.5*r0;

    // Returns the centre gap at the end (> 0: apart) and h_max
    auto run = [&](const bool maximum, const scalar T, scalar& hMaxOut)
    {
        contactParameters p = makeParameters(2, 0, 0, omega);
        p.cohesionAreaMaximum = maximum;
        body a = makeBody(vector(-r0, 0, 0), Zero, r0);
        body b = makeBody(vector(r0, 0, 0), Zero, r0);
        a.x.x() += 1e-6*r0;
        const scalar tc = hertzContactTime(0.5*a.m, rBar, p.Ebar, 0.01);
        const scalar dt = tc/50;
        vector xi(Zero);
        scalar hMax = 0;
        const label nLoad = 40000;
        for (label step = 0; step < 3*nLoad; ++step)
        {
            // External load on a (+x pushes it into b), opposite on b:
            // pressed, then turned slowly (800 contact times) into the
            // pull, which is then held
            const scalar s = min(max(scalar(step - nLoad)/nLoad, 0.0), 1.0);
            const scalar Fx = (1 - s)*P - s*T;
            a.v += 0.5*dt*(a.f + vector(Fx, 0, 0))/a.m;
            b.v += 0.5*dt*(b.f - vector(Fx, 0, 0))/b.m;
            a.x += dt*a.v;
            b.x += dt*b.v;
            applyContact(a, b, p, dt, xi, hMax);
            a.v += 0.5*dt*(a.f + vector(Fx, 0, 0))/a.m;
            b.v += 0.5*dt*(b.f - vector(Fx, 0, 0))/b.m;
            if (step == nLoad - 1)
            {
                hMaxOut = hMax;
            }
        }
        return -overlap(a, b);
    };

    const scalar Ebar = effectiveModulus(E0, nu0);
    const scalar Fpull = cohesionPullOff(omega, Ebar, rBar);
    scalar hMax = 0;

    // The present area: holds half its pull-off, lets go at twice it
    EXPECT_LT(run(false, 0.5*Fpull, hMax), 0);
    EXPECT_GT(run(false, 2*Fpull, hMax), 0);

    // The pressed maximum-area bond: omega A(h_max) with h_max from P
    run(true, 0, hMax);
    const scalar Fhold = omega*intersectionArea(r0, r0, 2*r0 - hMax);
    EXPECT_GT(Fhold, 10*Fpull);
    EXPECT_LT(run(true, 0.8*Fhold, hMax), 0);
    EXPECT_GT(run(true, 1.25*Fhold, hMax), 0);
    std::cout
        << "    pressed by " << P << " N to h_max/r = " << hMax/r0
        << ": the maximum-area bond holds " << Fhold
        << " N, the present-area one " << Fpull << " N" << std::endl;
}


TEST(friction, slidingSphereRollsAtFiveSevenths)
{
    // A sphere pressed on a (nearly) flat fixed body with a constant
    // overlap, launched sliding without spin: friction brings it to
    // rolling at v = 5/7 v0 (angular momentum about the contact point is
    // conserved) and dissipates at least 2/7 of the kinetic energy
    const scalar v0 = 0.05;
    body a = makeBody(vector(0, 0, 0), vector(v0, 0, 0), r0);
    const scalar rWall = 1e3*r0;
    const scalar h0 = 1e-3*r0;
    const contactParameters p = makeParameters(0, 1e3, 0.3, 0);
    const scalar tc = hertzContactTime(a.m, r0, p.Ebar, v0);
    const scalar dt = tc/200;
    vector xi(Zero);
    const scalar KE0 = 0.5*a.m*v0*v0;
    scalar vSum = 0;
    label nSum = 0;
    const label nSteps = 400000;
    scalar Espring = 0;
    for (label step = 0; step < nSteps; ++step)
    {
        a.v += 0.5*dt*a.f/a.m;
        a.w += 0.5*dt*a.t/a.I;
        a.x += dt*a.v;

        // The wall centre follows the sphere so the overlap stays h0 and
        // the normal stays z; only the tangential law acts
        const vector xWall(a.x.x(), 0, -(r0 + rWall - h0));
        const contactGeometry g = makeContactGeometry
        (
            a.x, xWall, a.r, rWall, a.v, Zero, a.w, Zero
        );
        const contactForce cf = contactLaw(g, p, dt, xi);
        a.f = vector(cf.Ft.x(), cf.Ft.y(), 0);
        a.t = (-a.r*g.n) ^ cf.Ft;
        Espring = 0.5*tangentialStiffness(g, p.kappa)*magSqr(xi);

        a.v += 0.5*dt*a.f/a.m;
        a.w += 0.5*dt*a.t/a.I;
        if (step > nSteps/2)
        {
            vSum += a.v.x();
            ++nSum;
        }
    }
    const scalar vMean = vSum/nSum;
    const scalar Efinal =
        0.5*a.m*magSqr(a.v) + 0.5*a.I*magSqr(a.w) + Espring;
    EXPECT_NEAR(vMean/(5.0/7.0*v0), 1.0, 0.01);
    EXPECT_LT(Efinal/KE0, 1.0 - 2.0/7.0 + 0.01);
    EXPECT_GT(Efinal/KE0, 5.0/7.0 - 0.01);
    std::cout
        << "    rolling: v/(5/7 v0) - 1 = " << vMean/(5.0/7.0*v0) - 1
        << ", E/E0 = " << Efinal/KE0 << " (5/7 = " << 5.0/7.0 << ")"
        << std::endl;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}


// ************************************************************************* //
