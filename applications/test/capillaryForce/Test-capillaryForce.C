/*---------------------------------------------------------------------------*\
  sprayGranuleFoam: drying of a single droplet of ceramic suspension
  Copyright (C) 2026 sprayGranuleFoam developers
  License: GNU General Public License v3 or later (see LICENSE)

Application
    Test-capillaryForce

Description
    GoogleTest unit tests of the capillary force law of eq. 14
    (contactLaws/capillaryForce.H) in the corrected reading of
    paper-notes.md: zero where the surface leaves the sphere (d = -r, +r) and
    at the equilibrium depth r cos(Theta); the largest pull
    pi r sigma (1 + cos Theta) at d = -r sin(Theta/2); the sign (into the
    liquid above the equilibrium, out below); continuity; the stiffness
    2 pi sigma; the depth from alpha. For Theta = 30, 60, 90, 120 degrees.

    The expected numbers are written out (not taken from the header's own
    helpers) so that a wrong helper fails as well as a wrong law.

\*---------------------------------------------------------------------------*/

#include "capillaryLaw.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace Foam;
using namespace Foam::contactLaws;

namespace
{

const scalar pi = constant::mathematical::pi;

// Paper's values: 20 um particles, sigma0 = 7.07 mN/m
const scalar r = 10e-6;
const scalar sigma = 7.07e-3;

// Scale of the force, 2 pi r sigma [N]
const scalar F0 = 2*pi*r*sigma;

scalar deg(const scalar a)
{
    return a*pi/180;
}


//- Expected values per contact angle, written out by hand
struct lawCase
{
    scalar thetaDeg;
    //- r cos(Theta)/r
    scalar eqDepth;
    //- (1 + cos Theta)/2: largest pull over 2 pi r sigma
    scalar maxPull;
    //- -sin(Theta/2): depth of the largest pull over r
    scalar maxPullDepth;
    //- (1 - cos Theta)/2: largest push over 2 pi r sigma
    scalar maxPush;
    //- cos(Theta/2): depth of the largest push over r
    scalar maxPushDepth;
};

const lawCase cases[] =
{
    {30,   0.8660254037844386, 0.9330127018922193, -0.2588190451025208,
           0.0669872981077807, 0.9659258262890683},
    {60,   0.5,                0.75,               -0.5,
           0.25,               0.8660254037844386},
    {90,   0.0,                0.5,                -0.7071067811865476,
           0.5,                0.7071067811865476},
    {120, -0.5,                0.25,               -0.8660254037844386,
           0.75,               0.5}
};


//- Readable parameter in failure messages
void PrintTo(const lawCase& c, std::ostream* os)
{
    *os << "Theta = " << c.thetaDeg << " deg";
}


class capillaryLaw
:
    public ::testing::TestWithParam<lawCase>
{
protected:

    scalar theta() const
    {
        return deg(GetParam().thetaDeg);
    }

    scalar F(const scalar d) const
    {
        return capillaryForceMag(r, sigma, theta(), d);
    }
};

} // End anonymous namespace


TEST_P(capillaryLaw, zeroWhereTheSurfaceLeavesTheSphere)
{
    EXPECT_NEAR(F(-r), 0, 1e-12*F0);
    EXPECT_NEAR(F(r), 0, 1e-12*F0);
    EXPECT_EQ(F(-1.001*r), 0);
    EXPECT_EQ(F(1.001*r), 0);
    EXPECT_EQ(F(-GREAT), 0);
    EXPECT_EQ(F(GREAT), 0);
}


TEST_P(capillaryLaw, zeroAtTheEquilibriumDepth)
{
    const scalar dEq = GetParam().eqDepth*r;
    EXPECT_NEAR(capillaryEquilibriumDepth(r, theta()), dEq, 1e-12*r);
    EXPECT_NEAR(F(dEq), 0, 1e-12*F0);
}


TEST_P(capillaryLaw, signIntoTheLiquidAboveOutBelow)
{
    const scalar dEq = GetParam().eqDepth*r;
    const label n = 1000;
    for (label i = 1; i < n; ++i)
    {
        const scalar d = -r + 2*r*i/n;
        if (d < dEq - 1e-9*r)
        {
            EXPECT_GT(F(d), 0) << "d/r = " << d/r;
        }
        else if (d > dEq + 1e-9*r)
        {
            EXPECT_LT(F(d), 0) << "d/r = " << d/r;
        }
    }
}


TEST_P(capillaryLaw, largestPullValueAndDepth)
{
    // Scan finely rather than trusting the helper's formula
    const label n = 200000;
    scalar FMax = -GREAT, dMax = 0, FMin = GREAT, dMin = 0;
    for (label i = 0; i <= n; ++i)
    {
        const scalar d = -r + 2*r*i/n;
        const scalar f = F(d);
        if (f > FMax) { FMax = f; dMax = d; }
        if (f < FMin) { FMin = f; dMin = d; }
    }

    const lawCase& c = GetParam();
    EXPECT_NEAR(FMax/F0, c.maxPull, 1e-8);
    EXPECT_NEAR(dMax/r, c.maxPullDepth, 1e-4);
    EXPECT_NEAR(FMin/F0, -c.maxPush, 1e-8);
    EXPECT_NEAR(dMin/r, c.maxPushDepth, 1e-4);

    // The header's helpers agree with the scan
    EXPECT_NEAR(capillaryMaxForce(r, sigma, theta())/F0, c.maxPull, 1e-12);
    EXPECT_NEAR
    (
        capillaryMaxForceDepth(r, theta())/r, c.maxPullDepth, 1e-12
    );
}


TEST_P(capillaryLaw, continuousAcrossTheContactRange)
{
    // F is only Hoelder-1/2 at d = -r and +r (sin(omega) ~ sqrt(1 - d/r)),
    // so bound the jump between neighbours, not the slope:
    // |dF| <= 2 pi r sigma (sqrt(2 h/r) + h/r sin-terms) with margin
    const label n = 4000000;
    const scalar h = 3*r/n;
    const scalar bound = 4*std::sqrt(2*h/r)*F0;
    scalar worst = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar d = -1.5*r + h*i;
        worst = max(worst, mag(F(d + h) - F(d)));
    }
    EXPECT_LT(worst, bound);
    EXPECT_GT(worst, 0);
}


TEST_P(capillaryLaw, stiffnessAtEquilibriumIsTwoPiSigma)
{
    const scalar dEq = GetParam().eqDepth*r;
    const scalar h = 1e-6*r;
    const scalar dFdd = (F(dEq + h) - F(dEq - h))/(2*h);
    EXPECT_NEAR(dFdd/(2*pi*sigma), -1, 1e-6);
    EXPECT_NEAR(capillaryStiffness(sigma), 2*pi*sigma, 1e-12);
}


TEST_P(capillaryLaw, vectorAlongTheNormalIntoTheLiquid)
{
    const vector n(0, 0, -1);
    const scalar d = -0.9*r;
    const vector f = capillaryForce(r, sigma, theta(), d, n);
    EXPECT_NEAR(f.x(), 0, VSMALL);
    EXPECT_NEAR(f.y(), 0, VSMALL);
    // Touching from the gas: pulled into the liquid, i.e. along n
    EXPECT_LT(f.z(), 0);
    EXPECT_NEAR(f & n, F(d), 1e-12*F0);
}


INSTANTIATE_TEST_SUITE_P
(
    contactAngles,
    capillaryLaw,
    ::testing::ValuesIn(cases),
    [](const ::testing::TestParamInfo<lawCase>& info)
    {
        return "theta" + std::to_string(int(info.param.thetaDeg));
    }
);


TEST(capillaryForce, paperCaseNumbers)
{
    // Theta = 60 deg (Table 1): largest pull 1.5 pi r sigma = 3.332e-7 N
    // at d = -r/2; at d = 0, omega = 90 deg, F = 2 pi r sigma sin(150 deg)
    EXPECT_NEAR(capillaryForceMag(r, sigma, deg(60), -0.5*r), 3.3319e-7, 1e-10);
    EXPECT_NEAR(capillaryForceMag(r, sigma, deg(60), 0), 0.5*F0, 1e-12*F0);
    EXPECT_NEAR(capillaryOmega(r, 0), 0.5*pi, 1e-14);
    EXPECT_NEAR(capillaryOmega(r, -r), 0, 1e-14);
    EXPECT_NEAR(capillaryOmega(r, r), pi, 1e-14);
}


TEST(capillaryForce, depthFromAlpha)
{
    // alpha = 0.75 with |grad alpha| = 1/(40 um) lies 10 um inside
    EXPECT_NEAR(capillaryDepth(0.75, 1/40e-6), 10e-6, 1e-18);
    EXPECT_NEAR(capillaryDepth(0.25, 1/40e-6), -10e-6, 1e-18);
    EXPECT_EQ(capillaryDepth(0.5, 1/40e-6), 0);

    // No gradient: far from the surface, deep in the liquid or the gas
    EXPECT_EQ(capillaryDepth(1, 0), GREAT);
    EXPECT_EQ(capillaryDepth(0, 0), -GREAT);
    EXPECT_EQ(capillaryForceMag(r, sigma, deg(60), capillaryDepth(1, 0)), 0);
}


TEST(capillaryForce, depthFromDistance)
{
    // Inside the band the interpolated distance is the depth
    EXPECT_EQ(distanceDepth(-3e-6, 1), -3e-6);
    EXPECT_EQ(distanceDepth(4e-6, 1), 4e-6);

    // A flat tet among the far cells keeps the phase's sign: a particle far
    // out in the gas is neither cut nor immersed
    EXPECT_EQ(distanceDepth(-GREAT, 0), -GREAT);
    EXPECT_EQ(distanceDepth(GREAT, 0), GREAT);
    EXPECT_FALSE(capillaryDepthKnown(distanceDepth(-GREAT, 0)));
    EXPECT_EQ(immersedFraction(r, distanceDepth(-GREAT, 0)), 0);
    EXPECT_EQ(immersedFraction(r, distanceDepth(GREAT, 0)), 1);
}


TEST(capillaryForce, immersedFraction)
{
    // The cap of height r + d of a sphere: (r + d)^2 (2r - d)/(4 r^3);
    // half at d = 0, 5/32 at d = -r/2, 27/32 at d = r/2, bounded by 0 and 1
    EXPECT_EQ(immersedFraction(r, -r), 0);
    EXPECT_EQ(immersedFraction(r, -2*r), 0);
    EXPECT_EQ(immersedFraction(r, r), 1);
    EXPECT_EQ(immersedFraction(r, 3*r), 1);
    EXPECT_NEAR(immersedFraction(r, 0), 0.5, 1e-15);
    EXPECT_NEAR(immersedFraction(r, -0.5*r), 5.0/32.0, 1e-15);
    EXPECT_NEAR(immersedFraction(r, 0.5*r), 27.0/32.0, 1e-15);

    // Against a numerical integral of the disc areas below the surface
    const label n = 20000;
    for (const scalar d : {-0.8*r, -0.3*r, 0.1*r, 0.7*r})
    {
        scalar V = 0;
        for (label k = 0; k < n; ++k)
        {
            // height z above the sphere's bottom, the liquid below z = r + d
            const scalar z = (k + 0.5)*2*r/n;
            if (z < r + d)
            {
                V += pi*(r*r - sqr(z - r))*2*r/n;
            }
        }
        EXPECT_NEAR(immersedFraction(r, d), V/(4.0/3.0*pi*r*r*r), 1e-6);
    }
}


TEST(capillaryForce, timeScales)
{
    // m = 4/3 pi r^3 rho with rho = 2000 kg/m^3: 8.378e-12 kg;
    // k = 2 pi sigma = 0.04442 N/m; period 2 pi sqrt(m/k) = 86.3 us
    const scalar m = 4.0/3.0*pi*r*r*r*2000;
    EXPECT_NEAR(capillaryPeriod(m, sigma), 86.29e-6, 0.01e-6);

    // Stokes drag in nu = 1e-4 m^2/s water: c = 6 pi mu r = 1.885e-5 kg/s;
    // tau = c/k = 3 mu r/sigma = 424 us
    const scalar c = 6*pi*0.1*r;
    EXPECT_NEAR(capillaryRelaxationTime(c, sigma), 3*0.1*r/sigma, 1e-12);
}


int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}


// ************************************************************************* //
