#include "window.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace swf {

AnalysisWindow analysisWindow(double xGauge, double groupCelerity, double period, double rampDuration,
                              double reflectorDistance, double marginPeriods, double tEnd, double minPeriods)
{
    if (!(groupCelerity > 0.0) || !(period > 0.0))
        throw std::invalid_argument("swf analysis: analysisWindow needs c_g > 0 and T > 0");
    if (!(xGauge >= 0.0) || !(reflectorDistance > xGauge))
        throw std::invalid_argument("swf analysis: the gauge must lie between the wavemaker (x = 0) and the reflector");

    AnalysisWindow w;
    const double travel = xGauge / groupCelerity;
    const double margin = marginPeriods * period;
    w.t0 = rampDuration + travel + margin;
    const double tReflect = (2.0 * reflectorDistance - xGauge) / groupCelerity;
    w.t1 = std::min(tReflect, tEnd);
    w.periods = (w.t1 - w.t0) / period;
    w.valid = w.periods >= minPeriods;

    char buffer[640];
    std::snprintf(buffer, sizeof buffer,
                  "t0 = ramp %.4g s + travel x_g/c_g = %.4g/%.4g = %.4g s + %.3g periods %.4g s = %.4g s; "
                  "t1 = %s = %.4g s; %.3g periods%s",
                  rampDuration, xGauge, groupCelerity, travel, marginPeriods, margin, w.t0,
                  tReflect <= tEnd ? "return of the reflection (2 L_reflect - x_g)/c_g" : "end of the record",
                  w.t1, w.periods,
                  w.valid ? "" : ": too short, the reflection arrives before the waves are developed "
                                 "(or the record ends); lengthen the tank or the record");
    w.reason = buffer;
    return w;
}

IndexRange trimToWholePeriods(std::span<const double> t, double t0, double t1, double period)
{
    if (!(period > 0.0)) throw std::invalid_argument("swf analysis: the period must be positive");
    IndexRange r;
    if (t.size() < 2) return r;
    const auto first = std::lower_bound(t.begin(), t.end(), t0);
    if (first == t.end()) return r;
    r.begin = static_cast<std::size_t>(first - t.begin());
    r.end = r.begin;
    const double tb = t[r.begin];
    // The last sample stands for the interval up to t.back() + dt.
    const double available = std::min(t1, t.back() + (t.back() - t[t.size() - 2])) - tb;
    // The 1e-9 absorbs round-off in t1 - tb = n T.
    r.periods = static_cast<int>(std::floor(available / period + 1e-9));
    if (r.periods <= 0) { r.periods = 0; return r; }
    const double length = r.periods * period;
    // Keep t_i with t_i - t_b < n T - dt_i/2, i.e. round(n T / dt) samples when uniform.
    std::size_t i = r.begin;
    while (i < t.size()) {
        const double dtLocal = i > 0 ? t[i] - t[i - 1] : t[1] - t[0];
        if (!(t[i] - tb < length - 0.5 * dtLocal)) break;
        ++i;
    }
    r.end = i;
    return r;
}

} // namespace swf
