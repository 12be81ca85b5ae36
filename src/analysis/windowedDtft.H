#pragma once
// The windowed discrete-time Fourier transform (DTFT) of a uniformly sampled
// real series at an arbitrary frequency, and its least-squares refinement.
//
// Phase convention used throughout swfAnalysis: a series is represented as
//   x(t) = Re( Z e^{i 2 pi f t} ) = |Z| cos(2 pi f t + arg Z),
// with t = tStart + n dt for sample n (tStart = 0 by default).

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace swf {

enum class WindowType { rectangular, hann };

// Window weights w_n, n = 0..N-1. Hann (symmetric): w_n = 1/2 (1 - cos(2 pi n/(N-1)))
// (Harris 1978). Rectangular: w_n = 1.
std::vector<double> windowWeights(std::size_t n, WindowType type);

// Result of fitting one sinusoid at a fixed frequency.
struct SinusoidFit
{
    double frequency = 0;             // [Hz]
    std::complex<double> amplitude;   // Z: x ~ Re(Z e^{i 2 pi f t}) (+ mean)
    double mean = 0;                  // fitted constant (0 if the mean is not fitted)
    double explained = 0;             // beta^T b: larger = smaller weighted residual
    double magnitude() const { return std::abs(amplitude); }
    double phase() const { return std::arg(amplitude); }
};

// A series with its window applied once, evaluated at many frequencies
// (the peak search calls it ~60 times).
class WindowedSeries
{
public:
    // fitMean: fit a constant together with the sinusoid (removes the mean
    // without the bias of subtracting a plain average over a non-integer number of periods).
    WindowedSeries(std::span<const double> x, double dt, WindowType window = WindowType::hann,
                   bool fitMean = true, double tStart = 0.0);

    // Amplitude-corrected windowed DTFT: Z = 2 sum_n w_n x_n e^{-i 2 pi f t_n} / sum_n w_n
    // (x = a cos(2 pi f t + phi) gives Z ~ a e^{i phi}, exact up to leakage of the
    // negative-frequency image, which is O(1/periods^3) for Hann). The weighted
    // mean is subtracted first when fitMean.
    std::complex<double> dtft(double f) const;

    // Weighted least squares of x ~ c + A cos(wt) + B sin(wt) with the window
    // weights (Z = A - iB). Same as dtft() when the Gram matrix is diagonal, but
    // exact for a pure sinusoid at any record length: it accounts for the
    // negative-frequency image and the non-integer number of periods.
    SinusoidFit fit(double f) const;

    // Joint weighted least squares of x ~ c + sum_{n=1..count} Re(Z_n e^{i 2 pi n f t}):
    // exact for any periodic signal with those harmonics (no leakage between
    // them). Harmonics at or above Nyquist - 1/(N dt) are left out (Z_n = 0).
    // Returns one SinusoidFit per harmonic (frequency n f); `explained` and
    // `mean` are those of the joint fit, repeated in every entry.
    std::vector<SinusoidFit> fitHarmonics(double f, int count) const;

    std::size_t size() const { return x_.size(); }
    double dt() const { return dt_; }
    double duration() const { return dt_ * static_cast<double>(x_.size()); }
    double sumWeights() const { return sumW_; }

private:
    std::vector<double> x_;   // samples (weighted mean removed when fitMean_)
    std::vector<double> w_;   // window weights
    double dt_, tStart_, sumW_ = 0;
    double offset_ = 0;       // the weighted mean taken out of x_
    bool fitMean_;
};

} // namespace swf
