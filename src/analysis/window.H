#pragma once
// The part of a gauge record that holds fully developed, not yet
// contaminated regular waves, and its trimming to whole periods.

#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace swf {

struct AnalysisWindow
{
    double t0 = 0;        // start [s]
    double t1 = 0;        // end [s]
    double periods = 0;   // (t1 - t0) / T
    bool valid = false;   // at least minPeriods whole periods fit
    std::string reason;   // how t0 and t1 were chosen, with the numbers
};

// Wavemaker at x = 0, gauge at xGauge, reflecting beach at reflectorDistance;
// energy travels at the group celerity c_g (Dean & Dalrymple 1991, ch. 4):
//   t0 = T_ramp + x_g / c_g + marginPeriods T    (front of the developed wave train has passed)
//   t1 = (2 L_reflect - x_g) / c_g               (front of the beach reflection arrives)
// t1 is clipped to tEnd (end of the record). valid if t1 - t0 >= minPeriods T.
AnalysisWindow analysisWindow(double xGauge, double groupCelerity, double period, double rampDuration,
                              double reflectorDistance, double marginPeriods = 2.0,
                              double tEnd = std::numeric_limits<double>::infinity(), double minPeriods = 1.0);

struct IndexRange
{
    std::size_t begin = 0;   // first sample
    std::size_t end = 0;     // one past the last sample
    int periods = 0;         // whole periods covered
    std::size_t size() const { return end - begin; }
};

// Samples of t (increasing) in [t_b, t_b + n T) with t_b the first sample at or
// after t0 and n the largest number of whole periods with t_b + n T <= min(t1, t.back() + dt):
// for uniform sampling the count is round(n T / dt), so the record spans n periods
// exactly up to one sample and the DFT sees a periodic signal. periods = 0 if none fits.
IndexRange trimToWholePeriods(std::span<const double> t, double t0, double t1, double period);

} // namespace swf
