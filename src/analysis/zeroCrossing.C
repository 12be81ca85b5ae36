#include "zeroCrossing.H"

#include "bandPass.H"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace swf {

namespace {

// Vertex value of the parabola through three points (t_i, y_i): refines a
// sampled extremum to O(dt^3) (a sine sampled 20x per period: ~1e-4 a).
double parabolicExtremum(double t0, double y0, double t1, double y1, double t2, double y2)
{
    const double d0 = (y1 - y0) / (t1 - t0);
    const double d1 = (y2 - y1) / (t2 - t1);
    const double curvature = (d1 - d0) / (t2 - t0);   // y'' / 2
    if (curvature == 0.0) return y1;
    // Slope at t1 of the interpolating parabola; vertex = y1 - s^2 / (4 c) (with s the slope at t1).
    const double slope = d0 + curvature * (t1 - t0);
    return y1 - slope * slope / (4.0 * curvature);
}

double sampleStd(const std::vector<double>& v, double mean)
{
    if (v.size() < 2) return 0.0;
    double s = 0;
    for (double x : v) s += (x - mean) * (x - mean);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

} // namespace

ZeroCrossingStatistics zeroUpCrossing(std::span<const double> t, std::span<const double> eta, bool removeMean,
                                      double hysteresis)
{
    if (!(hysteresis >= 0.0)) throw std::invalid_argument("swf analysis: the hysteresis must not be negative");
    if (t.size() != eta.size()) throw std::invalid_argument("swf analysis: time and elevation series differ in length");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1])) throw std::invalid_argument("swf analysis: times must be strictly increasing");

    ZeroCrossingStatistics st;
    const std::size_t n = eta.size();
    if (n < 3) return st;
    st.reference = removeMean ? std::accumulate(eta.begin(), eta.end(), 0.0) / static_cast<double>(n) : 0.0;
    auto y = [&](std::size_t i) { return eta[i] - st.reference; };

    // Up-crossing between i and i+1: y_i < 0 <= y_{i+1}. A sample exactly at 0
    // is counted once (as the end of the interval that reaches it).
    std::vector<std::size_t> index;    // i of each crossing
    std::vector<double> tCross;
    auto crossingTime = [&](std::size_t i) { return t[i] + (t[i + 1] - t[i]) * (-y(i)) / (y(i + 1) - y(i)); };
    if (hysteresis == 0.0) {
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (y(i) < 0.0 && y(i + 1) >= 0.0) {
                index.push_back(i);
                tCross.push_back(crossingTime(i));
            }
        }
    } else {
        // Schmitt trigger: a wave starts only when the record, having been below -h,
        // rises above +h; its start is the last up-crossing of 0 on the way. Noise that
        // wiggles across 0 by less than h makes no extra waves.
        bool below = false;
        std::size_t lastUp = n;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (y(i) < -hysteresis) below = true;
            if (y(i) < 0.0 && y(i + 1) >= 0.0) lastUp = i;
            if (below && y(i + 1) > hysteresis && lastUp < n) {
                index.push_back(lastUp);
                tCross.push_back(crossingTime(lastUp));
                below = false;
            }
        }
    }

    for (std::size_t w = 0; w + 1 < index.size(); ++w) {
        const std::size_t first = index[w] + 1, last = index[w + 1];   // samples inside the wave
        std::size_t iMax = first, iMin = first;
        for (std::size_t i = first; i <= last; ++i) {
            if (y(i) > y(iMax)) iMax = i;
            if (y(i) < y(iMin)) iMin = i;
        }
        auto refine = [&](std::size_t i) {
            if (i == 0 || i + 1 >= n) return y(i);
            return parabolicExtremum(t[i - 1], y(i - 1), t[i], y(i), t[i + 1], y(i + 1));
        };
        IndividualWave wave;
        wave.tStart = tCross[w];
        wave.period = tCross[w + 1] - tCross[w];
        wave.crest = refine(iMax) + st.reference;
        wave.trough = refine(iMin) + st.reference;
        wave.height = wave.crest - wave.trough;
        st.waves.push_back(wave);
    }

    st.count = st.waves.size();
    if (st.count == 0) return st;
    std::vector<double> H, T;
    for (const auto& w : st.waves) { H.push_back(w.height); T.push_back(w.period); }
    const double c = static_cast<double>(st.count);
    st.meanHeight = std::accumulate(H.begin(), H.end(), 0.0) / c;
    st.meanPeriod = std::accumulate(T.begin(), T.end(), 0.0) / c;
    st.stdHeight = sampleStd(H, st.meanHeight);
    st.stdPeriod = sampleStd(T, st.meanPeriod);
    st.rmsHeight = std::sqrt(std::inner_product(H.begin(), H.end(), H.begin(), 0.0) / c);
    st.maxHeight = *std::max_element(H.begin(), H.end());
    std::sort(H.begin(), H.end(), std::greater<>());
    const std::size_t third = std::max<std::size_t>(st.count / 3, 1);
    st.significantHeight = std::accumulate(H.begin(), H.begin() + static_cast<std::ptrdiff_t>(third), 0.0)
                         / static_cast<double>(third);
    return st;
}

ZeroCrossingStatistics zeroUpCrossing(std::span<const double> eta, double dt, bool removeMean, double tStart,
                                      double hysteresis)
{
    if (!(dt > 0.0)) throw std::invalid_argument("swf analysis: the time step must be positive");
    std::vector<double> t(eta.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = tStart + dt * static_cast<double>(i);
    return zeroUpCrossing(t, eta, removeMean, hysteresis);
}

ZeroCrossingStatistics robustZeroUpCrossing(std::span<const double> eta, double dt, const RobustZeroCrossing& o,
                                            double tStart)
{
    if (!(o.hysteresisFraction >= 0.0)) throw std::invalid_argument("swf analysis: the hysteresis must not be negative");
    std::vector<double> y(eta.begin(), eta.end());
    if (o.fHigh > o.fLow) y = bandPass(eta, dt, o.fLow, o.fHigh);
    const double mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(std::max<std::size_t>(y.size(), 1));
    double var = 0;
    for (double v : y) var += (v - mean) * (v - mean);
    const double sigma = y.size() > 1 ? std::sqrt(var / static_cast<double>(y.size() - 1)) : 0.0;
    return zeroUpCrossing(y, dt, true, tStart, o.hysteresisFraction * sigma);
}

} // namespace swf
