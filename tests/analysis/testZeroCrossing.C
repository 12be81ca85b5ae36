// Zero-up-crossing analysis (zeroCrossing.H).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "zeroCrossing.H"

using namespace swf;

namespace {
constexpr double pi = std::numbers::pi;
}

// A sine: every wave has H = 2a and T = 1/f (to 0.1 %), also on an offset (mean removed).
TEST(ZeroCrossing, Sine)
{
    const double a = 0.5, f = 0.7, dt = 1 / (f * 40), offset = 0.2;
    std::vector<double> eta(static_cast<std::size_t>(10.3 / (f * dt)));
    for (std::size_t i = 0; i < eta.size(); ++i) eta[i] = offset + a * std::sin(2 * pi * f * double(i) * dt + 0.3);
    const ZeroCrossingStatistics s = zeroUpCrossing(eta, dt);
    EXPECT_GE(s.count, 9u);
    EXPECT_LE(s.count, 10u);
    EXPECT_NEAR(s.meanHeight, 2 * a, 1e-3 * 2 * a);
    EXPECT_NEAR(s.meanPeriod, 1 / f, 1e-3 / f);
    EXPECT_NEAR(s.rmsHeight, 2 * a, 1e-3 * 2 * a);
    EXPECT_LT(s.stdHeight, 1e-3 * a);
    EXPECT_LT(s.stdPeriod, 1e-3 / f);
    for (const auto& w : s.waves) {
        EXPECT_NEAR(w.crest, offset + a, 1e-3 * a);
        EXPECT_NEAR(w.trough, offset - a, 1e-3 * a);
    }
    // Without removing the mean, crossings of 0 of an offset sine are not the wave's:
    // the periods stay right (symmetry) but the count of crossings still works.
    const ZeroCrossingStatistics raw = zeroUpCrossing(eta, dt, false);
    EXPECT_EQ(raw.reference, 0.0);
    EXPECT_NEAR(raw.meanPeriod, 1 / f, 1e-3 / f);
}

// Crossing times are interpolated: consecutive crossings of an exact sine are T apart
// at the crossing of the mean level.
TEST(ZeroCrossing, CrossingTimesInterpolated)
{
    const double f = 1.0, dt = 0.037;
    std::vector<double> eta(400);
    for (std::size_t i = 0; i < eta.size(); ++i) eta[i] = std::sin(2 * pi * f * (double(i) * dt - 0.1));
    const ZeroCrossingStatistics s = zeroUpCrossing(eta, dt, false);
    ASSERT_GE(s.count, 2u);
    // Up-crossings at t = 0.1 + n; linear interpolation error ~ (2 pi dt)^2 small at the zero.
    EXPECT_NEAR(s.waves[0].tStart, 0.1, 1e-4);
    EXPECT_NEAR(s.waves[1].tStart, 1.1, 1e-4);
}

// Stokes-like wave: eta = a cos(theta) + a2 cos(2 theta). Crest a + a2, trough -a + a2, H = 2a.
TEST(ZeroCrossing, SineWithSecondHarmonic)
{
    const double a = 1.0, a2 = 0.15, f = 0.5, dt = 1 / (f * 60);
    std::vector<double> t, eta;
    for (double ti = 0; ti < 12.2 / f; ti += dt) {
        t.push_back(ti);
        const double th = 2 * pi * f * ti + 1.0;
        eta.push_back(a * std::cos(th) + a2 * std::cos(2 * th));
    }
    const ZeroCrossingStatistics s = zeroUpCrossing(t, eta, false);
    EXPECT_GE(s.count, 11u);
    EXPECT_NEAR(s.meanHeight, 2 * a, 1e-3 * 2 * a);
    EXPECT_NEAR(s.meanPeriod, 1 / f, 1e-3 / f);
    for (const auto& w : s.waves) {
        EXPECT_NEAR(w.crest, a + a2, 2e-3 * a);
        EXPECT_NEAR(w.trough, -a + a2, 2e-3 * a);
    }
}

// Waves of known heights: mean, rms, std, max and H_1/3.
TEST(ZeroCrossing, StatisticsOfKnownHeights)
{
    const std::vector<double> amps = {1.0, 0.5, 0.8, 0.2, 0.6, 0.9};
    const double T = 2.0, dt = T / 200, ts = 0.1 * T;
    std::vector<double> eta;
    for (double t = 0; t < ts + 6.2 * T; t += dt) {
        const double j = std::floor((t - ts) / T);
        const int idx = j < 0 ? 0 : int(j) % 6;
        eta.push_back(amps[idx] * std::sin(2 * pi * (t - ts) / T));
    }
    const ZeroCrossingStatistics s = zeroUpCrossing(eta, dt, false);
    ASSERT_EQ(s.count, 6u);
    std::vector<double> H;
    for (double a : amps) H.push_back(2 * a);
    double mean = 0, sq = 0;
    for (double h : H) { mean += h / 6; sq += h * h / 6; }
    double var = 0;
    for (double h : H) var += (h - mean) * (h - mean) / 5;
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(s.waves[i].height, H[i], 1e-4) << i;
    EXPECT_NEAR(s.meanHeight, mean, 1e-4);
    EXPECT_NEAR(s.rmsHeight, std::sqrt(sq), 1e-4);
    EXPECT_NEAR(s.stdHeight, std::sqrt(var), 1e-4);
    EXPECT_NEAR(s.maxHeight, 2.0, 1e-4);
    EXPECT_NEAR(s.significantHeight, (2.0 + 1.8) / 2, 1e-4);   // the highest 6/3 = 2
    EXPECT_NEAR(s.meanPeriod, T, 1e-6);
}

TEST(ZeroCrossing, TooShortGivesNoWaves)
{
    std::vector<double> eta = {-1, 1, 0.5};
    EXPECT_EQ(zeroUpCrossing(eta, 0.1).count, 0u);
}
