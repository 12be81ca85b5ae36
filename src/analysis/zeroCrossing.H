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
// hysteresis h > 0 [units of eta]: a new wave begins only once the record has gone below
// -h and then above +h (a Schmitt trigger), at the last up-crossing of 0 between; noise
// smaller than h cannot split a wave. h = 0 counts every up-crossing.
ZeroCrossingStatistics zeroUpCrossing(std::span<const double> t, std::span<const double> eta,
                                      bool removeMean = true, double hysteresis = 0.0);

// Uniform sampling: t_i = tStart + i dt.
ZeroCrossingStatistics zeroUpCrossing(std::span<const double> eta, double dt, bool removeMean = true,
                                      double tStart = 0.0, double hysteresis = 0.0);

// Zero crossings that noise cannot split, on a uniform record: the record band-passed to
// [fLow, fHigh] (bandPass.H: zero phase, so crests and crossings do not move), then
// zeroUpCrossing with hysteresis h = hysteresisFraction x the standard deviation of the
// band-passed record. The waves' crests and troughs are those of the band-passed record,
// so out-of-band noise does not bias H either. waveEnergy uses fLow = 0.5 f, fHigh = 4.5 f
// (the fundamental or the spectral peak: its first four harmonics) and h = 0.1 sigma.
struct RobustZeroCrossing
{
    double fLow = 0.0, fHigh = 0.0;    // [Hz]; fHigh <= fLow: no band-pass
    double hysteresisFraction = 0.1;   // of the band-passed standard deviation
};
ZeroCrossingStatistics robustZeroUpCrossing(std::span<const double> eta, double dt, const RobustZeroCrossing& options,
                                            double tStart = 0.0);

} // namespace swf
