#pragma once
// Variance density spectrum of an irregular gauge record by Welch's averaged, modified
// periodogram (Welch 1967, IEEE Trans. Audio Electroacoust. 15(2)), and the spectral
// wave parameters of the IAHR/PIANC (1986) list (Goda 2000, ch. 2):
//
//   m_n  = sum_k f_k^n S(f_k) df            (over the analysis band, DC excluded)
//   Hm0  = 4 sqrt(m0),  Tm01 = m0 / m1,  Tm02 = sqrt(m0 / m2),  Tp = 1 / f_p
//
// with f_p the bin of the largest S in the band. Welch: segments of L samples with a
// periodic Hann window w_n = 1/2 (1 - cos(2 pi n / L)) (whose 50 %-overlapped copies sum
// to a constant, so every sample weighs the same), each segment's mean removed, one-sided
//   S_k = c |X_k|^2 / (f_s sum_n w_n^2),  c = 2 (1 at DC and Nyquist),
// averaged over the segments: sum_k S_k df is the variance of the record (Parseval).

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace swf {

struct WelchOptions
{
    // Samples per segment; 0: the length that gives `segments` segments at `overlap`.
    std::size_t segmentLength = 0;
    std::size_t segments = 8;   // used when segmentLength = 0 (Welch's and MATLAB's default)
    double overlap = 0.5;       // fraction of a segment shared with the next, in [0, 1)
};

struct VarianceSpectrum
{
    std::vector<double> frequency;   // f_k = k df, k = 0 .. L/2 [Hz]
    std::vector<double> density;     // S(f_k) [m^2/Hz] (units of the record squared per Hz)
    double df = 0;                   // 1 / (L dt)
    std::size_t segmentLength = 0;   // L
    std::size_t segments = 0;        // averaged
    double overlap = 0;
};

// Throws std::invalid_argument for fewer than 16 samples, dt <= 0, a segment longer
// than the record or shorter than 8 samples, or overlap outside [0, 1).
VarianceSpectrum welchSpectrum(std::span<const double> x, double dt, const WelchOptions& options = {});

// Periodogram of one segment length with its segment start indices, shared by the
// single-gauge spectrum and the multi-gauge reflection analysis.
std::vector<std::size_t> welchSegmentStarts(std::size_t n, const WelchOptions& options, std::size_t& segmentLength);
std::vector<double> periodicHann(std::size_t n);

struct SpectralParameters
{
    double m0 = 0, m1 = 0, m2 = 0;   // spectral moments over the band
    double Hm0 = 0;                  // 4 sqrt(m0) [m]
    double Tm01 = 0, Tm02 = 0;       // [s]
    std::size_t peakBin = 0;         // k of the largest S in the band
    double fp = 0, Tp = 0;           // peakBin df and its inverse (the bin itself)
    // Vertex of the parabola through the peak bin and its neighbours (inside the band):
    // a sub-bin estimate, reported beside the bin, never instead of it.
    double fpRefined = 0, TpRefined = 0;
    double fLow = 0, fHigh = 0;      // band actually used [Hz]
};

// Moments over the bins with fLow <= f_k <= fHigh and k >= 1 (the mean is not a wave).
// Throws std::invalid_argument when no bin lies in the band or m0 = 0.
SpectralParameters spectralParameters(const VarianceSpectrum& s, double fLow = 0.0,
                                      double fHigh = std::numeric_limits<double>::infinity());

// Same moments from a tabulated spectrum (f_i, S_i), f increasing, by the trapezoidal rule
// over [fLow, fHigh] (a target spectrum of a wave model); Tp from the largest S_i.
SpectralParameters spectralParameters(std::span<const double> f, std::span<const double> S, double fLow = 0.0,
                                      double fHigh = std::numeric_limits<double>::infinity());

// S at f by linear interpolation in a tabulated spectrum; 0 outside [f.front(), f.back()].
double interpolateSpectrum(std::span<const double> f, std::span<const double> S, double at);

} // namespace swf
