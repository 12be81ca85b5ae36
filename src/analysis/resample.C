#include "resample.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swf {

namespace {

void requireIncreasing(std::span<const double> t)
{
    if (t.size() < 2) throw std::invalid_argument("swf analysis: a time series needs at least 2 samples");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            throw std::invalid_argument("swf analysis: times must be strictly increasing (sample "
                                        + std::to_string(i) + ")");
}

} // namespace

double medianTimeStep(std::span<const double> t)
{
    requireIncreasing(t);
    std::vector<double> steps(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
    const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
    std::nth_element(steps.begin(), mid, steps.end());
    return *mid;
}

bool isUniform(std::span<const double> t, double relTolerance)
{
    const double dt = medianTimeStep(t);
    for (std::size_t i = 1; i < t.size(); ++i)
        if (std::fabs(t[i] - t[i - 1] - dt) > relTolerance * dt) return false;
    return true;
}

UniformSeries resampleUniform(std::span<const double> t, std::span<const double> y, double dt)
{
    if (t.size() != y.size()) throw std::invalid_argument("swf analysis: time and value series differ in length");
    requireIncreasing(t);
    if (!(dt > 0.0)) dt = medianTimeStep(t);

    UniformSeries out;
    out.tStart = t.front();
    out.dt = dt;
    // The 1e-9 keeps the last sample when (t.back() - t.front())/dt is an integer up to round-off.
    const auto n = static_cast<std::size_t>(std::floor((t.back() - t.front()) / dt + 1e-9)) + 1;
    out.values.resize(n);
    std::size_t j = 0;   // t[j] <= ti < t[j+1]; advances monotonically
    for (std::size_t i = 0; i < n; ++i) {
        const double ti = std::min(out.time(i), t.back());
        while (j + 2 < t.size() && t[j + 1] <= ti) ++j;
        const double s = (ti - t[j]) / (t[j + 1] - t[j]);
        out.values[i] = y[j] + s * (y[j + 1] - y[j]);
    }
    return out;
}

UniformSeries resampleUniformCubic(std::span<const double> t, std::span<const double> y, double dt)
{
    UniformSeries out = resampleUniform(t, y, dt);   // checks, grid, and the linear values
    if (t.size() < 4) return out;
    std::size_t j = 0;
    for (std::size_t i = 0; i < out.values.size(); ++i) {
        const double ti = std::min(out.time(i), t.back());
        while (j + 2 < t.size() && t[j + 1] <= ti) ++j;
        if (j == 0 || j + 2 >= t.size()) continue;   // first or last interval: keep linear
        const double* tt = &t[j - 1];
        const double* yy = &y[j - 1];
        double v = 0;
        for (int a = 0; a < 4; ++a) {
            double l = 1;
            for (int b = 0; b < 4; ++b)
                if (b != a) l *= (ti - tt[b]) / (tt[a] - tt[b]);
            v += l * yy[a];
        }
        out.values[i] = v;
    }
    return out;
}

} // namespace swf
