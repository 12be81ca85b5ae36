#pragma once
// Amplitude spectrum (FFTW r2c) and harmonic analysis of a uniformly sampled
// real series: dominant frequency to << 0.1 % and the amplitudes of its harmonics.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "windowedDtft.H"

namespace swf {

struct SpectrumOptions
{
    WindowType window = WindowType::hann;
    bool removeMean = true;
    // FFT length = zeroPadFactor * N (>= 1). Padding only interpolates the
    // spectrum; it makes the coarse peak of dominantFrequency() land within a
    // fraction of the window's main lobe.
    std::size_t zeroPadFactor = 4;
    // The peak search looks only inside [minFrequency, maxFrequency] and
    // always above the main lobe of DC, f >= 2/(N dt) (Hann lobe half-width).
    double minFrequency = 0.0;
    double maxFrequency = std::numeric_limits<double>::infinity();
};

struct AmplitudeSpectrum
{
    std::vector<double> frequency;   // f_k = k / (M dt), k = 0..M/2, M = padded length
    std::vector<double> amplitude;   // amplitude-corrected: a sine of amplitude a on a bin gives a
    double df = 0;                   // 1 / (M dt)
};

// |X_k| of the windowed, zero-padded series, scaled by 2/sum(w) (1/sum(w) at
// DC and Nyquist) so that a sine of amplitude a gives a peak of a (coherent
// gain correction of the window, Harris 1978).
AmplitudeSpectrum amplitudeSpectrum(std::span<const double> x, double dt, const SpectrumOptions& options = {});

struct SpectralPeak
{
    double frequency = 0;   // [Hz]
    double amplitude = 0;   // of x ~ a cos(2 pi f t + phase)
    double phase = 0;       // [rad], t = 0 at the first sample
};

// Dominant frequency: the largest bin of amplitudeSpectrum(), then refined by
// maximizing the windowed least-squares sinusoid fit (WindowedSeries::fit,
// the windowed DTFT with its image correction) over +-1 padded bin with a
// golden-section search (Kiefer 1953) to 1e-12 relative. Recovers f to
// ~1e-8 relative for a clean sine of >= 5 periods (the bin width 1/(N dt) is 20 %),
// and to ~2e-4 (a to ~0.6 %) with white noise of 10 % of a over 20 periods (see the tests).
SpectralPeak dominantFrequency(std::span<const double> x, double dt, const SpectrumOptions& options = {});

struct HarmonicAmplitudes
{
    double fundamental = 0;            // f1 [Hz]
    std::vector<double> amplitude;     // amplitude[n-1] of harmonic n (at n f1)
    std::vector<double> phase;         // phase[n-1] [rad], t = 0 at the first sample
};

// Amplitudes/phases of harmonics 1..count (at most 8) at n * f1, from one joint
// windowed least-squares fit of all of them (WindowedSeries::fitHarmonics: the
// amplitude-corrected windowed DTFT without leakage between harmonics).
HarmonicAmplitudes harmonicAmplitudesAt(std::span<const double> x, double dt, double fundamental,
                                        int count = 3, const SpectrumOptions& options = {});

// Same with f1 = dominantFrequency(x), refined by maximizing the joint fit
// (exact for a noise-free periodic signal). Harmonics at or above Nyquist get amplitude 0.
HarmonicAmplitudes harmonicAmplitudes(std::span<const double> x, double dt, int count = 3,
                                      const SpectrumOptions& options = {});

} // namespace swf
