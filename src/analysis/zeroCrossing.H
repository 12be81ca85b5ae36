#pragma once
// Zero-up-crossing analysis of a surface elevation record eta(t)
// (IAHR/PIANC 1986 wave-parameter list; Goda 2000, ch. 2): a wave runs from one
// up-crossing to the next; its height is crest - trough inside it.

#include <cstddef>
#include <span>
#include <vector>

namespace swf {

struct IndividualWave
{
    double tStart = 0;   // up-crossing time (linear interpolation between samples)
    double period = 0;   // to the next up-crossing
    double crest = 0;    // highest elevation in the wave (parabolic interpolation at the top sample)
    double trough = 0;   // lowest elevation
    double height = 0;   // crest - trough
};

struct ZeroCrossingStatistics
{
    std::vector<IndividualWave> waves;
    std::size_t count = 0;
    double reference = 0;          // the level the crossings are counted at (the mean, or 0)
    double meanHeight = 0, meanPeriod = 0;
    double stdHeight = 0, stdPeriod = 0;   // sample standard deviations (n - 1); 0 for one wave
    double rmsHeight = 0;          // H_rms = sqrt(mean H^2)
    double maxHeight = 0;
    double significantHeight = 0;  // H_1/3: mean of the highest third (at least one wave)
};

// eta(t) with strictly increasing t (any spacing). removeMean: crossings of the
// record's mean (default) instead of 0. Fewer than two up-crossings give count 0.
ZeroCrossingStatistics zeroUpCrossing(std::span<const double> t, std::span<const double> eta,
                                      bool removeMean = true);

// Uniform sampling: t_i = tStart + i dt.
ZeroCrossingStatistics zeroUpCrossing(std::span<const double> eta, double dt, bool removeMean = true,
                                      double tStart = 0.0);

} // namespace swf
