// Amplitude spectrum, dominant frequency and harmonics (spectrum.H, windowedDtft.H).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "spectrum.H"

using namespace swf;

namespace {
constexpr double pi = std::numbers::pi;
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// Sum of a_n cos(2 pi n f t + phi_n), t = i dt, over `periods` periods of f.
std::vector<double> harmonicSeries(double f, double dt, double periods, const std::vector<double>& a,
                                   const std::vector<double>& phi, double offset = 0.0)
{
    const auto n = static_cast<std::size_t>(periods / (f * dt));
    std::vector<double> x(n, offset);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t h = 0; h < a.size(); ++h)
            x[i] += a[h] * std::cos(2 * pi * double(h + 1) * f * double(i) * dt + phi[h]);
    return x;
}
}

// A sine exactly on a bin gives a peak of exactly a (coherent gain correction).
TEST(Spectrum, AmplitudeCorrectionOnBin)
{
    const double dt = 0.01, a = 0.37;
    const std::size_t n = 1000;   // df = 0.1 Hz, f = 2.5 Hz is bin 25
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = a * std::sin(2 * pi * 2.5 * double(i) * dt);
    SpectrumOptions rect;
    rect.window = WindowType::rectangular;
    rect.zeroPadFactor = 1;
    const AmplitudeSpectrum s = amplitudeSpectrum(x, dt, rect);
    EXPECT_DOUBLE_EQ(s.df, 0.1);
    EXPECT_NEAR(s.frequency[25], 2.5, 1e-12);
    EXPECT_NEAR(s.amplitude[25], a, 1e-12);
    EXPECT_LT(s.amplitude[24], 1e-12);
    SpectrumOptions hann = rect;
    hann.window = WindowType::hann;
    const AmplitudeSpectrum h = amplitudeSpectrum(x, dt, hann);
    // The symmetric Hann window of N samples is periodic over N-1: on-bin to O(1/N).
    EXPECT_NEAR(h.amplitude[25], a, 1e-3 * a);
    EXPECT_NEAR(h.amplitude[24], a / 2, 2e-3 * a);   // Hann: neighbours at half the peak
}

// Zero padding refines the grid; an off-bin sine's padded peak is closer to a
// (scalloping loss of Hann: up to 15 % without padding).
TEST(Spectrum, ZeroPadding)
{
    const double dt = 0.01, a = 1.0, f = 2.55;   // half-way between bins of the unpadded FFT
    std::vector<double> x(1000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = a * std::cos(2 * pi * f * double(i) * dt);
    SpectrumOptions o;
    o.zeroPadFactor = 1;
    const AmplitudeSpectrum s1 = amplitudeSpectrum(x, dt, o);
    o.zeroPadFactor = 8;
    const AmplitudeSpectrum s8 = amplitudeSpectrum(x, dt, o);
    EXPECT_EQ(s8.frequency.size(), 4001u);
    EXPECT_DOUBLE_EQ(s8.df * 8, s1.df);
    double p1 = 0, p8 = 0;
    for (double v : s1.amplitude) p1 = std::max(p1, v);
    for (double v : s8.amplitude) p8 = std::max(p8, v);
    EXPECT_LT(p1, 0.9 * a);
    EXPECT_NEAR(p8, a, 0.01 * a);
}

// Off-bin sine, 10.37 periods: frequency within 0.01 %, amplitude within 0.1 % (brief);
// the least-squares refinement is in fact exact to ~1e-9 for a clean sine.
TEST(Spectrum, DominantFrequencyOffBin)
{
    const double f = 1.2345, dt = 0.01, a = 0.7, phi = 0.3;
    const auto x = harmonicSeries(f, dt, 10.37, {a}, {phi}, 0.05);
    const SpectralPeak p = dominantFrequency(x, dt);
    EXPECT_LT(rel(p.frequency, f), 1e-4);
    EXPECT_LT(rel(p.amplitude, a), 1e-3);
    EXPECT_LT(rel(p.frequency, f), 1e-8);
    EXPECT_LT(rel(p.amplitude, a), 1e-7);
    EXPECT_NEAR(p.phase, phi, 1e-6);
}

// >= 5 periods: f to << 0.1 % (the FFT bin alone is 1/5.3 = 19 % of f wide).
TEST(Spectrum, DominantFrequencyFivePeriods)
{
    for (double periods : {5.0, 5.3, 5.75}) {
        const double f = 0.83, dt = 0.02;
        const auto x = harmonicSeries(f, dt, periods, {1.0}, {1.1});
        const SpectralPeak p = dominantFrequency(x, dt);
        EXPECT_LT(rel(p.frequency, f), 1e-5) << periods;
        EXPECT_LT(rel(p.amplitude, 1.0), 1e-4) << periods;
    }
}

// Stokes-like signal: three harmonics, amplitudes within 1 %.
TEST(Spectrum, ThreeHarmonics)
{
    const double f = 0.8, dt = 0.02;
    const std::vector<double> a = {1.0, 0.2, 0.05}, phi = {0.4, -1.0, 2.0};
    const auto x = harmonicSeries(f, dt, 12.3, a, phi);
    const HarmonicAmplitudes h = harmonicAmplitudes(x, dt, 3);
    EXPECT_LT(rel(h.fundamental, f), 1e-4);
    ASSERT_EQ(h.amplitude.size(), 3u);
    for (int n = 0; n < 3; ++n) {
        EXPECT_LT(rel(h.amplitude[n], a[n]), 0.01) << "harmonic " << n + 1;
        EXPECT_NEAR(std::remainder(h.phase[n] - phi[n], 2 * pi), 0.0, 0.02) << "harmonic " << n + 1;
        // The joint fit of all harmonics has no leakage between them: exact to round-off.
        EXPECT_LT(rel(h.amplitude[n], a[n]), 1e-7) << "harmonic " << n + 1;
    }
    EXPECT_LT(rel(h.fundamental, f), 1e-9);
}

// White noise of sigma = 10 % of a (fixed seed): f within 1 %, a within 3 %.
TEST(Spectrum, SineWithWhiteNoise)
{
    const double f = 1.5, dt = 0.01, a = 0.5;
    auto x = harmonicSeries(f, dt, 20.4, {a}, {0.0});
    std::mt19937 rng(20240601u);
    std::normal_distribution<double> noise(0.0, 0.1 * a);
    for (double& v : x) v += noise(rng);
    const SpectralPeak p = dominantFrequency(x, dt);
    EXPECT_LT(rel(p.frequency, f), 0.01);
    EXPECT_LT(rel(p.amplitude, a), 0.03);
    // The estimator is much better than the brief's bound (~sigma / (a sqrt(N)) scale).
    EXPECT_LT(rel(p.frequency, f), 1e-3);
}

// tanh ramp over the first periods: analysing only after the ramp recovers a and f;
// analysing everything underestimates a.
TEST(Spectrum, RampedStartWithWindowAfterRamp)
{
    const double f = 1.25, T = 1 / f, dt = T / 80, a = 0.05;
    const std::size_t n = static_cast<std::size_t>(30.0 * T / dt);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) * dt;
        x[i] = a * std::tanh(t / (2 * T)) * std::sin(2 * pi * f * t);
    }
    const std::size_t start = static_cast<std::size_t>(12.0 * T / dt);   // tanh(6) = 1 - 1.2e-5
    const std::span<const double> tail(x.data() + start, n - start);
    const SpectralPeak p = dominantFrequency(tail, dt);
    EXPECT_LT(rel(p.frequency, f), 1e-4);
    EXPECT_LT(rel(p.amplitude, a), 1e-3);
    // The whole record (Hann weights the ramp little) is biased low by more than that.
    const SpectralPeak all = dominantFrequency(x, dt);
    EXPECT_GT(rel(all.amplitude, a), 1e-3);
    EXPECT_LT(all.amplitude, a);
}

// Harmonics at or beyond Nyquist are reported as 0, not aliased.
TEST(Spectrum, HarmonicsBeyondNyquist)
{
    const double f = 10.0, dt = 0.02;   // Nyquist 25 Hz: harmonic 3 (30 Hz) is beyond it
    const auto x = harmonicSeries(f, dt, 20, {1.0, 0.1}, {0.0, 0.0});
    const HarmonicAmplitudes h = harmonicAmplitudesAt(x, dt, f, 3);
    EXPECT_NEAR(h.amplitude[0], 1.0, 1e-10);
    EXPECT_NEAR(h.amplitude[1], 0.1, 1e-10);
    EXPECT_EQ(h.amplitude[2], 0.0);
}

// The plain windowed DTFT and the least-squares fit agree for many periods; the
// fit is exact where the DTFT is biased by the negative-frequency image.
TEST(WindowedDtft, DtftAndFit)
{
    const double f = 2.0, dt = 0.01;
    const auto longX = harmonicSeries(f, dt, 40.3, {1.0}, {0.5});
    const WindowedSeries longS(longX, dt);
    EXPECT_NEAR(std::abs(longS.dtft(f)), 1.0, 1e-4);
    EXPECT_NEAR(std::arg(longS.dtft(f)), 0.5, 1e-4);
    const auto shortX = harmonicSeries(f, dt, 1.7, {1.0}, {0.5}, 3.0);
    const WindowedSeries shortS(shortX, dt);
    const SinusoidFit fit = shortS.fit(f);
    EXPECT_NEAR(fit.magnitude(), 1.0, 1e-10);
    EXPECT_NEAR(fit.phase(), 0.5, 1e-10);
    EXPECT_NEAR(fit.mean, 3.0, 1e-10);
    EXPECT_GT(std::abs(std::abs(shortS.dtft(f)) - 1.0), 1e-3);
}
