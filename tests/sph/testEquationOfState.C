// Tait equation of state (equationOfState.H, physics.md eq. 4): inverse, reference
// state, local sound speed c = sqrt(dp/drho), hydrostatic start density.

#include <gtest/gtest.h>

#include <cmath>

#include "equationOfState.H"

using namespace swf;

namespace {
// The paper's lambda = 0.25 m case: c0 = 40 c_d = 24.99 m/s (physics.md §2).
const double rho0 = 1000, c0 = 24.99;
} // namespace

TEST(TaitEquationOfState, pressureAndDensityAreInverse)
{
    // gamma = 7 takes the multiplication path of pressure(), gamma = 3 the pow() path;
    // density() always uses pow(), so a wrong fast path fails the round trip.
    for (double gamma : {7.0, 3.0})
    {
        const TaitEquationOfState eos(rho0, c0, gamma);
        EXPECT_DOUBLE_EQ(eos.B, rho0 * c0 * c0 / gamma);
        for (double s = 0.8; s <= 1.2001; s += 0.01)
        {
            const double rho = s * rho0;
            // rho -> p -> rho: the pow(.., 1/gamma) and a few products, ~1e-15 relative;
            // 1e-13 allows for the cancellation in p near rho0 (p/B = s^gamma - 1).
            EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-13 * rho) << "gamma " << gamma << ", rho " << rho;
        }
        for (double p : {-0.5 * eos.B, -1e3, 0.0, 1.0, 2452.5, 0.7 * eos.B, 3 * eos.B})
        {
            // p -> rho -> p: the error of rho (1e-16 relative) is amplified by
            // dp/drho rho / B = gamma s^gamma: 1e-12 B is well above that, and below any
            // formula error (which would be a fraction of B).
            EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-12 * eos.B) << "gamma " << gamma << ", p " << p;
        }
    }
}

TEST(TaitEquationOfState, referenceState)
{
    const TaitEquationOfState eos(rho0, c0);
    EXPECT_EQ(eos.pressure(rho0), 0.0);        // no background pressure: exactly zero
    EXPECT_EQ(eos.density(0.0), rho0);
    EXPECT_DOUBLE_EQ(eos.soundSpeed(rho0), c0);
    EXPECT_LT(eos.pressure(0.99 * rho0), 0.0); // tension below rho0 (no clipping, physics.md eq. 4)
}

TEST(TaitEquationOfState, soundSpeedIsSqrtOfDpDrho)
{
    // c = c0 (rho/rho0)^((gamma-1)/2) = sqrt(dp/drho) (physics.md eq. 4).
    for (double gamma : {7.0, 3.0})
    {
        const TaitEquationOfState eos(rho0, c0, gamma);
        for (double s : {0.9, 0.98, 1.0, 1.004, 1.03, 1.15})
        {
            const double rho = s * rho0, d = 1e-4 * rho0;
            const double dpdrho = (eos.pressure(rho + d) - eos.pressure(rho - d)) / (2 * d);
            // Central difference: truncation (d/rho)^2 gamma^2 / 6 ~ 1e-7 relative in
            // dp/drho, round-off eps B / (d c^2) ~ 1e-12: 1e-6 on c is above both and far
            // below a wrong exponent (e.g. gamma/2 instead of (gamma-1)/2 is 1.5 % at 1.03).
            EXPECT_NEAR(eos.soundSpeed(rho), std::sqrt(dpdrho), 1e-6 * eos.soundSpeed(rho))
                << "gamma " << gamma << ", rho/rho0 " << s;
        }
    }
}

TEST(TaitEquationOfState, hydrostaticDensityGivesRhoGDepth)
{
    const TaitEquationOfState eos(rho0, c0);
    const double g = 9.81;
    for (double depth : {0.0, 0.001, 0.1, 0.25, 1.0})
    {
        const double rho = eos.hydrostaticDensity(depth, g);
        // p(rho(p)) round trip again (see above): 1e-12 B.
        EXPECT_NEAR(eos.pressure(rho), rho0 * g * depth, 1e-12 * eos.B) << "depth " << depth;
    }
    // Above the still-water level (negative depth): the reference density, no tension.
    EXPECT_EQ(eos.hydrostaticDensity(-0.05, g), rho0);
    // physics.md §2: at the bottom of the lambda = 0.25 tank (d = lambda) the density
    // excess is about rho0 g d / (rho0 c0^2) = 0.39 %; the Tait law gives slightly less
    // ((1 + gamma x)^(1/gamma) = 1 + x - 3 x^2 ...), so 0.38-0.40 %.
    const double excess = eos.hydrostaticDensity(0.25, g) / rho0 - 1;
    EXPECT_GT(excess, 0.0038);
    EXPECT_LT(excess, 0.0040);
}
