// Second-order Stokes harmonic and linear energy density (stokes.H).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dispersion.H"
#include "stokes.H"
#include "waveLimits.H"

using namespace swf;
using std::numbers::pi;

namespace {
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }
double a2Textbook(double a, double k, double d)
{
    const double x = k * d;
    return k * a * a / 4 * std::cosh(x) * (2 + std::cosh(2 * x)) / std::pow(std::sinh(x), 3);
}
}

TEST(Stokes, DeepWaterLimit)
{
    const double a = 0.05, k = 2 * pi;
    EXPECT_LT(rel(stokesSecondHarmonicAmplitude(a, k, 20.0 / k), k * a * a / 2), 1e-14);
    EXPECT_DOUBLE_EQ(stokesSecondHarmonicAmplitudeDeepWater(a, k), k * a * a / 2);
    // kd = 2 pi: within 2.8e-5 of the deep-water value (sech^2/2 + 3 (1 - tanh) = 8 e^{-4 pi}).
    EXPECT_LT(rel(stokesSecondHarmonicAmplitude(a, k, 1.0), k * a * a / 2), 8 * std::exp(-4 * pi) * 1.01);
    EXPECT_GT(rel(stokesSecondHarmonicAmplitude(a, k, 1.0), k * a * a / 2), 8 * std::exp(-4 * pi) * 0.99);
    // No overflow where cosh^3 would.
    EXPECT_LT(rel(stokesSecondHarmonicAmplitude(a, k, 1000.0), k * a * a / 2), 1e-15);
}

TEST(Stokes, MatchesTextbookForm)
{
    for (double kd : {0.1, 0.5, 1.0, 2.0, 2 * pi, 15.0})
        EXPECT_LT(rel(stokesSecondHarmonicAmplitude(0.1, 2.0, kd / 2.0), a2Textbook(0.1, 2.0, kd / 2.0)), 1e-13) << kd;
}

// The same wave (a, k) has a much larger second harmonic in shallow water;
// shallow limit a2 = 3 a^2 / (4 k^2 d^3), i.e. a2/a = 3 U / (32 pi^2) (Dingemans 1997).
TEST(Stokes, SmallInDeepLargeInShallow)
{
    const double a = 0.01, k = 2 * pi;
    const double deep = stokesSecondHarmonicAmplitude(a, k, 1.0);
    const double shallow = stokesSecondHarmonicAmplitude(a, k, 0.3 / k);
    EXPECT_GT(shallow / deep, 50.0);
    EXPECT_LT(deep / a, 0.04);   // k a / 2 = 0.031
    const double d = 1e-3 / k;
    EXPECT_LT(rel(stokesSecondHarmonicAmplitude(a, k, d), 3 * a * a / (4 * k * k * d * d * d)), 1e-5);
    const double lambda = 2 * pi / k;
    EXPECT_LT(rel(stokesSecondHarmonicAmplitude(a, k, d) / a, 3 * ursellNumber(2 * a, lambda, d) / (32 * pi * pi)), 1e-5);
}

TEST(Stokes, SecondOrderElevation)
{
    const double a = 0.05, k = 2 * pi, d = 1.0;
    const double a2 = stokesSecondHarmonicAmplitude(a, k, d);
    EXPECT_DOUBLE_EQ(stokesSecondOrderElevation(a, k, d, 0.0), a + a2);      // sharper crest
    EXPECT_NEAR(stokesSecondOrderElevation(a, k, d, pi), -a + a2, 1e-15);    // flatter trough
}

// physics.md §4: E = rho g H^2 / 8 with H = lambda / 10 gives 0.76641, 3.06563, 6.89766, 12.2625 J/m^2.
TEST(Stokes, LinearEnergyDensityTable)
{
    const double expected[] = {0.76641, 3.06563, 6.89766, 12.2625};
    int i = 0;
    for (double lambda : {0.25, 0.5, 0.75, 1.0}) {
        EXPECT_NEAR(linearEnergyDensity(lambda / 10), expected[i], 1e-5) << lambda;
        ++i;
    }
    EXPECT_DOUBLE_EQ(linearEnergyDensity(2.0, 1025.0, 9.80665), 1025.0 * 9.80665 * 4 / 8);
}
