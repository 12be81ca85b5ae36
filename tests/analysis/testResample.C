// Resampling onto a uniform grid (resample.H).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "resample.H"
#include "spectrum.H"

using namespace swf;

namespace {
// Times 0, dt, 2dt, ... with +-20 % jitter on each sample.
std::vector<double> jitteredTimes(std::size_t n, double dt, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = dt * (double(i) + (i == 0 ? 0.0 : u(rng)));
    return t;
}
}

// Linear interpolation is exact for linear data.
TEST(Resample, ExactForLinearData)
{
    const auto t = jitteredTimes(200, 0.01, 1u);
    std::vector<double> y(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) y[i] = 3.0 - 2.0 * t[i];
    const UniformSeries u = resampleUniform(t, y, 0.004);
    EXPECT_EQ(u.tStart, t.front());
    EXPECT_EQ(u.values.size(), std::size_t(std::floor((t.back() - t.front()) / 0.004)) + 1);
    for (std::size_t i = 0; i < u.values.size(); ++i) EXPECT_NEAR(u.values[i], 3.0 - 2.0 * u.time(i), 1e-13);
}

// Default step: the median step; a jittered sine keeps its amplitude after resampling.
TEST(Resample, MedianStepAndSine)
{
    const double dt = 0.005, f = 1.3;
    const auto t = jitteredTimes(4000, dt, 7u);
    std::vector<double> y(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) y[i] = std::sin(2 * std::numbers::pi * f * t[i]);
    EXPECT_NEAR(medianTimeStep(t), dt, 0.02 * dt);
    EXPECT_FALSE(isUniform(t));
    const UniformSeries u = resampleUniform(t, y);
    EXPECT_DOUBLE_EQ(u.dt, medianTimeStep(t));
    const SpectralPeak p = dominantFrequency(u.values, u.dt);
    EXPECT_NEAR(p.frequency, f, 1e-4 * f);
    EXPECT_NEAR(p.amplitude, 1.0, 1e-3);   // interpolation error ~ (2 pi f dt)^2 / 8 ~ 2e-4
}

TEST(Resample, UniformInputIsKept)
{
    std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4}, y = {1, 2, 3, 5, 8};
    EXPECT_TRUE(isUniform(t));
    const UniformSeries u = resampleUniform(t, y, 0.1);
    ASSERT_EQ(u.values.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(u.values[i], y[i], 1e-14);
}

TEST(Resample, RejectsBadInput)
{
    std::vector<double> t = {0.0, 0.2, 0.1}, y = {1, 2, 3};
    EXPECT_THROW(resampleUniform(t, y), std::invalid_argument);
    std::vector<double> t2 = {0.0, 0.1}, y2 = {1, 2, 3};
    EXPECT_THROW(resampleUniform(t2, y2), std::invalid_argument);
}
