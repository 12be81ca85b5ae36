// Linear dispersion relation, celerities and their limits (dispersion.H).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dispersion.H"

using namespace swf;
using std::numbers::pi;

namespace {
constexpr double g = 9.81;
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }
}

// kd = 2 pi (physics.md: d = lambda): tanh(2 pi) = 1 - 7.0e-6, so omega^2 = g k to 7e-6.
TEST(Dispersion, DeepWaterLimitAtKdTwoPi)
{
    const double lambda = 0.5, d = lambda, k = 2 * pi / lambda;
    const double omega = angularFrequency(k, d);
    EXPECT_LT(rel(omega * omega, g * k), 7e-6);
    EXPECT_GT(rel(omega * omega, g * k), 6e-6);   // and it is the tanh, not a deep-water shortcut
    EXPECT_LT(rel(waveNumber(omega, d), deepWaterWaveNumber(omega)), 7e-6);
}

// kd = 0.01: c = sqrt(g d) (1 - (kd)^2/6 + ...), i.e. 1.7e-5 below sqrt(g d).
TEST(Dispersion, ShallowWaterLimit)
{
    const double d = 0.2, k = 0.01 / d;
    EXPECT_LT(rel(phaseCelerity(k, d), shallowWaterCelerity(d)), 1e-4);
    EXPECT_LT(phaseCelerity(k, d), shallowWaterCelerity(d));
    const double omega = angularFrequency(k, d);
    EXPECT_LT(rel(waveNumber(omega, d), shallowWaterWaveNumber(omega, d)), 1e-4);
}

// Newton must converge everywhere from kd = 1e-6 (tidal) to kd = 1e4 (capillary-short, deep).
TEST(Dispersion, RoundTripKToOmegaToK)
{
    for (double d : {0.05, 1.0, 30.0}) {
        for (double kd = 1e-6; kd < 2e4; kd *= 1.7) {
            const double k = kd / d;
            const double omega = angularFrequency(k, d);
            EXPECT_LT(rel(waveNumber(omega, d), k), 1e-12) << "kd = " << kd << ", d = " << d;
        }
    }
}

// The root is converged to round-off: residual of omega^2 = g k tanh kd below 1e-14 relative.
TEST(Dispersion, ResidualAtRoundOff)
{
    for (double T : {0.1, 0.4002, 1.0, 5.0, 20.0, 300.0}) {
        for (double d : {0.01, 0.25, 1.0, 100.0}) {
            const double omega = 2 * pi / T;
            const double k = waveNumber(omega, d);
            EXPECT_LT(std::fabs(g * k * std::tanh(k * d) - omega * omega) / (omega * omega), 1e-14)
                << "T = " << T << ", d = " << d;
        }
    }
}

// physics.md §2 table: d = lambda, f = sqrt(g/(2 pi lambda)) (deep) and the finite-depth T.
TEST(Dispersion, PhysicsTable)
{
    const double lambdas[] = {0.25, 0.50, 0.75, 1.00};
    const double periods[] = {0.4002, 0.5659, 0.6931, 0.8003};
    const double freqs[] = {2.4990, 1.7671, 1.4428, 1.2495};
    const double omegas[] = {15.702, 11.103, 9.066, 7.851};
    for (int i = 0; i < 4; ++i) {
        const double lambda = lambdas[i], d = lambda;
        const double T = periodFromWavelength(lambda, d);
        EXPECT_NEAR(T, periods[i], 5e-5) << lambda;
        EXPECT_NEAR(1 / T, freqs[i], 5e-5) << lambda;
        EXPECT_NEAR(2 * pi / T, omegas[i], 5e-4) << lambda;
        // The deep-water value the table's f column uses (physics.md §4).
        const double fDeep = 1 / std::sqrt(2 * pi * lambda / g);
        EXPECT_NEAR(fDeep, freqs[i], 5e-5) << lambda;
        EXPECT_LT(rel(deepWaterWavelength(1 / fDeep), lambda), 1e-14);
        EXPECT_LT(rel(wavelengthFromPeriod(T, d), lambda), 1e-12);
        EXPECT_NEAR(lambda / T, lambda * freqs[i], 1e-4);   // c_d column
    }
    EXPECT_NEAR(1 / periodFromWavelength(0.25, 0.25), 2.49905, 2e-5);
}

TEST(Dispersion, GroupVelocityLimits)
{
    // Deep: c_g = c/2 (2kd/sinh 2kd = 40/sinh 40 ~ 3e-16 at kd = 20).
    EXPECT_NEAR(groupToPhaseRatio(20.0), 0.5, 1e-15);
    const double d = 1.0;
    EXPECT_LT(rel(groupCelerity(20.0, d), 0.5 * phaseCelerity(20.0, d)), 1e-14);
    EXPECT_LT(rel(groupCelerity(20.0, d), 0.5 * deepWaterCelerity(2 * pi / angularFrequency(20.0, d))), 1e-12);
    // Shallow: c_g = c (n = 1 - (kd)^2/3 + ...).
    EXPECT_NEAR(groupToPhaseRatio(1e-3), 1.0, 1e-6);
    EXPECT_LT(rel(groupCelerity(1e-3, d), shallowWaterCelerity(d)), 1e-6);
    // No overflow far in deep water, no 0/0 at tiny kd.
    EXPECT_EQ(groupToPhaseRatio(1e4), 0.5);
    EXPECT_NEAR(groupToPhaseRatio(1e-10), 1.0, 1e-15);
}

// The exp/expm1 form against the textbook sinh form where the latter is safe.
TEST(Dispersion, GroupRatioMatchesTextbookForm)
{
    for (double kd : {1e-5, 5e-5, 1.01e-4, 1e-3, 0.1, 0.5, 1.0, 2 * pi, 10.0, 50.0}) {
        const double direct = 0.5 * (1 + 2 * kd / std::sinh(2 * kd));
        EXPECT_LT(rel(groupToPhaseRatio(kd), direct), 1e-13) << kd;
    }
    // Paper case kd = 2 pi: n = 0.5 + 4.4e-5.
    EXPECT_NEAR(groupToPhaseRatio(2 * pi) - 0.5, 2 * pi / std::sinh(4 * pi), 1e-15);
}

TEST(Dispersion, RejectsInvalidInput)
{
    EXPECT_THROW(waveNumber(0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(waveNumber(1.0, -1.0), std::invalid_argument);
    EXPECT_THROW(waveNumber(std::nan(""), 1.0), std::invalid_argument);
    EXPECT_THROW(angularFrequency(-1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(periodFromWavelength(0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(groupToPhaseRatio(0.0), std::invalid_argument);
}
