/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    Test-rollingResistance

Description
    GoogleTest unit tests of the rolling resistance (contactLaws/
    rollingResistance.H, a model extension of the engine, not a law of the
    paper): against the constant-torque law, its viscous tail and the
    explicit step's cap.

\*---------------------------------------------------------------------------*/

#include "Random.H"
#include <gtest/gtest.h>

#include "rollingResistance.H"

using namespace Foam;
using namespace Foam::contactLaws;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

// The paper's particle: r = 10 um, rho = 2000 kg/m^3
const scalar r0 = 1e-5;
const scalar rho0 = 2000;

//- A sphere's angular velocity and moment of inertia
struct sphere
{
    vector w;
    scalar I;

    explicit sphere(const scalar r)
    :
        w(Zero),
        I(0.4*rho0*4.0/3.0*constant::mathematical::pi*r*r*r*r*r)
    {}
};

} // End anonymous namespace

TEST(rollingResistance, twistIsNotResisted)
{
    const vector n(0, 0, 1);
    const vector wR(rollingVelocity(n, vector(1, 2, 3), vector(0, 0, -4)));
    EXPECT_DOUBLE_EQ(wR.x(), 1);
    EXPECT_DOUBLE_EQ(wR.y(), 2);
    EXPECT_DOUBLE_EQ(wR.z(), 0);

    // Pure twist about n: no torque
    const vector M
    (
        rollingTorque(n, vector(0, 0, 50), Zero, r0/2, 1e-6, 0.1, 100, GREAT)
    );
    EXPECT_EQ(mag(M), 0);
}


TEST(rollingResistance, constantTorqueAboveTheViscousSpeed)
{
    // |M| = mu_r rBar L against w_r above w0; mu_r rBar L |w_r|/w0 below;
    // continuous at w0; no load, no torque
    const vector n(1, 0, 0);
    const scalar rBar = r0/2, L = 3e-7, muR = 0.2, w0 = 100;
    const scalar limit = muR*rBar*L;
    for (const scalar w : {1e3, 2e2, 1e2, 50.0, 1.0})
    {
        const vector M
        (
            rollingTorque(n, vector(0, w, 0), Zero, rBar, L, muR, w0, GREAT)
        );
        const scalar expected = limit*min(w/w0, 1.0);
        EXPECT_NEAR(mag(M)/expected, 1, 1e-12) << "w = " << w;
        EXPECT_LT(M.y(), 0);
        EXPECT_NEAR(M.x(), 0, 1e-30);
        EXPECT_NEAR(M.z(), 0, 1e-30);
    }
    EXPECT_EQ
    (
        mag(rollingTorque(n, vector(0, 10, 0), Zero, rBar, 0, muR, w0, GREAT)),
        0
    );

    // The load's sign does not matter (a compressive bond)
    EXPECT_DOUBLE_EQ
    (
        mag(rollingTorque(n, vector(0, 500, 0), Zero, rBar, -L, muR, w0, GREAT)),
        limit
    );
}


TEST(rollingResistance, antisymmetricAndCapped)
{
    // Swapping i and j (n flips) gives exactly -M; cMax caps the viscous
    // coefficient
    Random rnd(7);
    for (label k = 0; k < 100; ++k)
    {
        vector n(rnd.sample01<vector>() - vector::uniform(0.5));
        n /= mag(n);
        const vector wI(1e3*(rnd.sample01<vector>() - vector::uniform(0.5)));
        const vector wJ(1e3*(rnd.sample01<vector>() - vector::uniform(0.5)));
        const vector Mij(rollingTorque(n, wI, wJ, r0/2, 1e-6, 0.1, 100, GREAT));
        const vector Mji(rollingTorque(-n, wJ, wI, r0/2, 1e-6, 0.1, 100, GREAT));
        EXPECT_LT(mag(Mij + Mji), 1e-14*mag(Mij));
    }
    const vector n(0, 0, 1);
    const scalar cMax = 1e-18;
    const vector M
    (
        rollingTorque(n, vector(20, 0, 0), Zero, r0/2, 1e-6, 0.1, 100, cMax)
    );
    EXPECT_NEAR(mag(M)/(cMax*20), 1, 1e-12);
}


TEST(rollingResistance, rollingStopsAtTheConstantTorquesRate)
{
    // A sphere rolling on a fixed one under a constant load: w falls at
    // M/I (M = mu_r rBar L) down to w0, then decays viscously, never
    // reversing, with the explicit step's cap (0.1 I/dt, as the engine's)
    sphere a(r0);
    const vector n(0, 0, 1);
    const scalar rBar = r0/2, L = 3e-7, muR = 0.1, w0 = 100;
    const scalar M = muR*rBar*L;
    const scalar wStart = 2e4;
    a.w = vector(wStart, 0, 0);
    const scalar tExpected = (wStart - w0)*a.I/M;
    const scalar dt = tExpected/2e4;
    const scalar cMax = 0.1*a.I/dt;
    scalar t = 0, tReach = -1;
    bool reversed = false;
    for (label step = 0; step < 40000; ++step)
    {
        const vector T(rollingTorque(n, a.w, Zero, rBar, L, muR, w0, cMax));
        a.w += dt*T/a.I;
        t += dt;
        if (tReach < 0 && a.w.x() <= w0)
        {
            tReach = t;
        }
        reversed = reversed || a.w.x() < 0;
    }
    EXPECT_NEAR(tReach/tExpected, 1, 1e-3);
    EXPECT_FALSE(reversed);

    // Viscous below w0: w0 exp(-(M/(w0 I)) (t - tReach))
    const scalar wEnd = w0*std::exp(-M/(w0*a.I)*(t - tReach));
    EXPECT_LT(a.w.x(), 1.05*wEnd + 1e-12);
    EXPECT_GT(a.w.x(), 0.95*wEnd - 1e-12);

    // With a step too long for the viscous law the cap keeps w from
    // reversing (the share 0.1 per step)
    sphere b(r0);
    b.w = vector(50, 0, 0);
    const scalar dtLong = 1e3*w0*b.I/M;
    const scalar cLong = 0.1*b.I/dtLong;
    for (label step = 0; step < 100; ++step)
    {
        b.w += dtLong*rollingTorque(n, b.w, Zero, rBar, L, muR, w0, cLong)/b.I;
        EXPECT_GT(b.w.x(), 0);
    }
    EXPECT_NEAR(b.w.x()/(50*std::pow(0.9, 100)), 1, 1e-9);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}


// ************************************************************************* //
