#pragma once
// Resampling of a gauge series with a slightly irregular time step onto a
// uniform grid, which the FFT and the windowed DTFT assume.

#include <cstddef>
#include <span>
#include <vector>

namespace swf {

struct UniformSeries
{
    double tStart = 0;            // time of values[0]
    double dt = 0;                // uniform step
    std::vector<double> values;   // values[i] at tStart + i dt
    double time(std::size_t i) const { return tStart + dt * static_cast<double>(i); }
};

// Median of t[i+1] - t[i]: robust against a few long or short steps (a
// restart, a write at an odd time).
double medianTimeStep(std::span<const double> t);

// Linear interpolation of (t, y) onto t0 + i dt, t0 = t.front(), covering
// [t.front(), t.back()]. dt <= 0 means "use medianTimeStep(t)". Requires
// t strictly increasing and t.size() == y.size() >= 2.
UniformSeries resampleUniform(std::span<const double> t, std::span<const double> y, double dt = 0.0);

// Same grid by the cubic through the four nearest samples (Lagrange, any spacing; linear
// in the first and last interval): error O(dt^4) instead of linear interpolation's
// O(dt^2), which lowers a crest between two samples by up to (pi dt / T)^2 / 2 of the
// amplitude (0.2 % at 50 samples per period).
UniformSeries resampleUniformCubic(std::span<const double> t, std::span<const double> y, double dt = 0.0);

// True if every step is within relTolerance of the median step (then resampling is unnecessary).
bool isUniform(std::span<const double> t, double relTolerance = 1e-6);

} // namespace swf
