// Irregular-wave analysis on synthetic records: the Welch variance spectrum and its
// parameters (waveSpectrum.H), the band-pass (bandPass.H), zero crossings that noise
// cannot split (zeroCrossing.H) and the three-gauge reflection (reflection.H).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "bandPass.H"
#include "dispersion.H"
#include "reflection.H"
#include "waveSpectrum.H"
#include "zeroCrossing.H"

using namespace swf;

namespace {

constexpr double pi = std::numbers::pi;

// JONSWAP shape (Hasselmann et al. 1973) with sigma 0.07 / 0.09, scaled so that 4 sqrt(m0) = Hs.
double jonswapShape(double f, double fp, double gamma)
{
    if (f <= 0) return 0;
    const double sigma = f <= fp ? 0.07 : 0.09;
    const double r = std::exp(-std::pow(f - fp, 2) / (2 * sigma * sigma * fp * fp));
    return std::pow(f, -5) * std::exp(-1.25 * std::pow(fp / f, 4)) * std::pow(gamma, r);
}

struct Component { double a, f, phase; };

// Deterministic amplitudes a_n = sqrt(2 S(f_n) df) on f_n = n df over (0.3 fp, 5 fp),
// random phases from `seed`; 4 sqrt(sum a_n^2 / 2) = Hs exactly.
std::vector<Component> jonswapSea(double Hs, double fp, double gamma, double df, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 2 * pi);
    std::vector<Component> c;
    double m0 = 0;
    for (int n = 1; n * df < 5 * fp; ++n)
    {
        const double f = n * df;
        if (f < 0.3 * fp) continue;
        const double S = jonswapShape(f, fp, gamma);
        c.push_back({std::sqrt(2 * S * df), f, u(rng)});
        m0 += S * df;
    }
    const double scale = Hs / (4 * std::sqrt(m0));
    for (Component& k : c) k.a *= scale;
    return c;
}

// sum_n a_n cos(2 pi f_n t - direction k(f_n) x + phase_n) at t = i dt, by rotating each
// component's phasor one step at a time (exact to round-off, and fast).
std::vector<double> record(const std::vector<Component>& c, double dt, std::size_t n, double x = 0.0,
                           const std::function<double(double)>& k = nullptr, int direction = 1)
{
    std::vector<double> eta(n, 0.0);
    for (const Component& w : c)
    {
        const double kx = k ? k(w.f) * x * direction : 0.0;
        std::complex<double> z = std::polar(w.a, w.phase - kx);
        const std::complex<double> step = std::polar(1.0, 2 * pi * w.f * dt);
        for (std::size_t i = 0; i < n; ++i)
        {
            eta[i] += z.real();
            z *= step;
            if (i % 1024 == 1023) z *= w.a / std::abs(z);   // keep |z| = a against round-off
        }
    }
    return eta;
}

} // namespace

// -- Welch ---------------------------------------------------------------------------------

// A sine carries a^2/2 of variance; white noise of variance s^2 has the flat density
// s^2 / (fs/2). Both within 1 % (a wrong factor 2 or window normalisation fails both).
TEST(WaveSpectrum, welchIsNormalisedToTheVariance)
{
    const double dt = 0.02, a = 0.3;
    std::vector<double> sine(20000);
    for (std::size_t i = 0; i < sine.size(); ++i) sine[i] = 0.1 + a * std::sin(2 * pi * 1.13 * double(i) * dt);
    const VarianceSpectrum s = welchSpectrum(sine, dt);
    EXPECT_EQ(s.segments, 8u);
    EXPECT_EQ(s.segmentLength, std::size_t(20000 / 4.5));
    const SpectralParameters p = spectralParameters(s);
    EXPECT_NEAR(p.m0 / (a * a / 2), 1, 0.01);
    EXPECT_NEAR(p.fpRefined, 1.13, 0.25 * s.df);

    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0, 0.05);
    std::vector<double> white(40000);
    for (double& v : white) v = noise(rng);
    const VarianceSpectrum w = welchSpectrum(white, dt, {.segmentLength = 500});
    double mean = 0;
    for (std::size_t k = 1; k + 1 < w.density.size(); ++k) mean += w.density[k];
    mean /= double(w.density.size() - 2);
    EXPECT_NEAR(mean / (0.05 * 0.05 / (0.5 / dt)), 1, 0.01);
    EXPECT_EQ(w.segments, 159u);    // (40000 - 500) / 250 + 1 at 50 % overlap
}

// Issue target: Hm0 within 1 % and Tp exact on the bin. A JONSWAP sea (gamma 3.3) with
// one component on each bin of 40 s segments (df = 0.025 Hz, f_p = 1 Hz on bin 40) and
// random phases, analysed with 75 % overlap over a multiple of 4 segments: every phase
// cross term then cancels between the segments, so the estimate is the target seen
// through the Hann window's kernel (1/16, 1/4, 1/16)/(3/8), whatever the seed. Checked
// for five seeds: Hm0 within 1 %, the peak bin exactly 40, the spectrum equal to the
// smoothed target to 1e-6 of its peak, Tm01 and Tm02 within 1 % of the target's.
TEST(WaveSpectrum, jonswapSeaGivesHm0AndThePeakBinExactly)
{
    const double Hs = 0.05, fp = 1.0, dt = 0.05;
    const std::size_t L = 800, segments = 24, n = L + (segments - 1) * L / 4;
    const double df = 1 / (double(L) * dt);
    const WelchOptions o{.segmentLength = L, .overlap = 0.75};
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u})
    {
        const auto sea = jonswapSea(Hs, fp, 3.3, df, seed);
        const VarianceSpectrum s = welchSpectrum(record(sea, dt, n), dt, o);
        ASSERT_EQ(s.segments, segments);
        ASSERT_NEAR(s.df, 0.025, 1e-12);
        const SpectralParameters p = spectralParameters(s, 0.5 * fp, 4.5 * fp);
        EXPECT_NEAR(p.Hm0 / Hs, 1, 0.01) << "seed " << seed;
        EXPECT_EQ(p.peakBin, 40u) << "seed " << seed;
        EXPECT_DOUBLE_EQ(p.Tp, 1 / (40 * s.df)) << "seed " << seed;
        EXPECT_LT(std::fabs(p.fpRefined - fp), 0.5 * s.df) << "seed " << seed;

        // The target on the bins, and smoothed by the Hann kernel.
        std::vector<double> S(s.frequency.size(), 0.0);
        for (const Component& c : sea) S[std::size_t(std::lround(c.f / df))] = c.a * c.a / (2 * df);
        double peak = 0, worst = 0;
        for (std::size_t k = 1; k + 1 < S.size(); ++k)
        {
            const double smoothed = (S[k] / 4 + (S[k - 1] + S[k + 1]) / 16) / (3.0 / 8);
            peak = std::max(peak, smoothed);
            worst = std::max(worst, std::fabs(s.density[k] - smoothed));
        }
        EXPECT_LT(worst, 1e-6 * peak) << "seed " << seed;
        const SpectralParameters t = spectralParameters(s.frequency, S, 0.5 * fp, 4.5 * fp);
        EXPECT_NEAR(p.Tm01 / t.Tm01, 1, 0.01) << "seed " << seed;
        EXPECT_NEAR(p.Tm02 / t.Tm02, 1, 0.01) << "seed " << seed;
    }
}

// The default estimator (8 segments, 50 % overlap) on a random sea with components off
// the bins: Hm0 within 1 %; the peak within 3 % of f_p (8 segments leave each bin with
// about 16 degrees of freedom, so the largest bin wanders among the near-peak bins).
TEST(WaveSpectrum, jonswapSeaWithTheDefaultWelch)
{
    const double Hs = 0.05, fp = 1.0, dt = 0.05, duration = 900;
    const std::size_t n = std::size_t(duration / dt);
    for (unsigned seed : {7u, 8u})
    {
        const auto sea = jonswapSea(Hs, fp, 3.3, 1 / (1.37 * duration), seed);
        const VarianceSpectrum s = welchSpectrum(record(sea, dt, n), dt);
        EXPECT_EQ(s.segments, 8u);
        const SpectralParameters p = spectralParameters(s, 0.5 * fp, 4.5 * fp);
        EXPECT_NEAR(p.Hm0 / Hs, 1, 0.01) << "seed " << seed;
        EXPECT_LE(std::fabs(p.fp - fp), 0.03 * fp) << "seed " << seed;
    }
}

TEST(WaveSpectrum, tabulatedSpectrumMomentsAndInterpolation)
{
    // S = 1 on [1, 2] Hz: m0 = 1, m1 = 1.5, m2 = 7/3 (trapezoid: exact for m0 and m1,
    // 1e-4 for m2 with 101 points).
    std::vector<double> f = {0.5}, S = {0};
    for (int i = 0; i <= 100; ++i) { f.push_back(1 + i / 100.0 + (i == 0 ? 1e-9 : 0)); S.push_back(1); }
    f.insert(f.begin() + 1, 1.0);
    S.insert(S.begin() + 1, 0.0);
    f.push_back(2 + 1e-9);
    S.push_back(0);
    f.push_back(3);
    S.push_back(0);
    const SpectralParameters p = spectralParameters(f, S);
    EXPECT_NEAR(p.m0, 1, 1e-6);
    EXPECT_NEAR(p.m1, 1.5, 1e-6);
    EXPECT_NEAR(p.m2, 7.0 / 3, 1e-4);
    EXPECT_NEAR(p.Hm0, 4, 1e-5);
    EXPECT_NEAR(spectralParameters(f, S, 1.5, 1e9).m0, 0.5, 1e-6);
    EXPECT_DOUBLE_EQ(interpolateSpectrum(f, S, 1.5), 1);
    EXPECT_DOUBLE_EQ(interpolateSpectrum(f, S, 5), 0);
    EXPECT_THROW(spectralParameters(f, S, 4, 5), std::invalid_argument);
}

TEST(WaveSpectrum, badInputIsRefused)
{
    const std::vector<double> x(100, 1.0);
    EXPECT_THROW(welchSpectrum(std::vector<double>(10, 0.0), 0.1), std::invalid_argument);
    EXPECT_THROW(welchSpectrum(x, 0.0), std::invalid_argument);
    EXPECT_THROW(welchSpectrum(x, 0.1, {.segmentLength = 200}), std::invalid_argument);
    EXPECT_THROW(welchSpectrum(x, 0.1, {.overlap = 1.0}), std::invalid_argument);
    EXPECT_THROW(spectralParameters(welchSpectrum(x, 0.1)), std::invalid_argument);   // no variance
}

// -- Band-pass ----------------------------------------------------------------------------

// In-band components pass unchanged (no phase shift), out-of-band ones (a mean, a slow
// drift, high-frequency noise) are removed.
TEST(BandPass, keepsTheBandRemovesTheRest)
{
    const double dt = 0.01;
    const std::size_t n = 3337;
    std::vector<double> x(n), inBand(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double t = double(i) * dt;
        inBand[i] = 0.2 * std::cos(2 * pi * 1.0 * t + 0.4) + 0.05 * std::cos(2 * pi * 3.0 * t);
        x[i] = inBand[i] + 0.3 + 0.1 * std::cos(2 * pi * 0.1 * t) + 0.03 * std::sin(2 * pi * 12.0 * t);
    }
    const std::vector<double> y = bandPass(x, dt, 0.5, 4.5);
    // Beyond 4 / fLow = 8 s from the ends (the end effects' reach, bandPass.H): within
    // 0.5 % of the larger amplitude.
    double worstInside = 0;
    for (std::size_t i = 800; i + 800 < n; ++i) worstInside = std::max(worstInside, std::fabs(y[i] - inBand[i]));
    EXPECT_LT(worstInside, 5e-3 * 0.2);
    EXPECT_DOUBLE_EQ(bandPassGain(2.0, 0.5, 4.5), 1.0);
    EXPECT_DOUBLE_EQ(bandPassGain(0.24, 0.5, 4.5), 0.0);
    EXPECT_DOUBLE_EQ(bandPassGain(6.8, 0.5, 4.5), 0.0);
    EXPECT_NEAR(bandPassGain(0.375, 0.5, 4.5), 0.5, 1e-12);
    EXPECT_THROW(bandPass(x, dt, 2, 1), std::invalid_argument);
}

// -- Zero crossings that noise cannot split ------------------------------------------------

// Issue target: a regular wave with harmonics (a Stokes-like profile) plus white noise of
// 10 % of the amplitude, sampled 50 times per period: the mean zero-crossing H of the noisy
// record is within 2 % of the clean record's, and so are the count and H1/3. The plain
// analysis of the same noisy record is split by the noise (more waves, H far off): the
// scenario is one that breaks a naive count.
TEST(ZeroCrossing, noisyRecordGivesTheCleanHeight)
{
    const double T = 0.4, a = 0.0125, dt = T / 50;
    const std::size_t n = std::size_t(30 * T / dt);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0, 0.1 * a);
    std::vector<double> clean(n), noisy(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double th = 2 * pi * double(i) * dt / T;
        clean[i] = a * std::cos(th) + 0.12 * a * std::cos(2 * th) + 0.02 * a * std::cos(3 * th);
        noisy[i] = clean[i] + noise(rng);
    }
    const RobustZeroCrossing o{.fLow = 0.5 / T, .fHigh = 4.5 / T, .hysteresisFraction = 0.1};
    const ZeroCrossingStatistics c = robustZeroUpCrossing(clean, dt, o);
    const ZeroCrossingStatistics z = robustZeroUpCrossing(noisy, dt, o);
    EXPECT_EQ(z.count, c.count);
    EXPECT_NEAR(z.meanHeight / c.meanHeight, 1, 0.02);
    // The highest third selects the waves the noise raised: a looser 5 %.
    EXPECT_NEAR(z.significantHeight / c.significantHeight, 1, 0.05);
    EXPECT_NEAR(z.meanPeriod / T, 1, 0.01);
    // The clean record's H is the wave's (crest a(1 + 0.12 + 0.02), trough a(-1 + 0.12 - 0.02)).
    EXPECT_NEAR(c.meanHeight / (2 * a * 1.02), 1, 0.002);

    const ZeroCrossingStatistics naive = zeroUpCrossing(noisy, dt);
    EXPECT_GT(naive.count, c.count);
    EXPECT_GT(std::fabs(naive.meanHeight / c.meanHeight - 1), 0.02);
}

// Hysteresis alone: crossings wiggled by noise smaller than h count once.
TEST(ZeroCrossing, hysteresisMergesWigglesAtTheCrossing)
{
    // A square-ish wave whose up-crossings each wiggle: -1, -0.01, +0.01, -0.01, +0.01, 1, ...
    std::vector<double> eta;
    for (int w = 0; w < 6; ++w)
        for (double v : {-1.0, -1.0, -0.01, 0.01, -0.01, 0.01, 1.0, 1.0, 0.01, -0.01}) eta.push_back(v);
    EXPECT_EQ(zeroUpCrossing(eta, 0.1, false).count, 11u);            // two up-crossings per wave
    const ZeroCrossingStatistics h = zeroUpCrossing(eta, 0.1, false, 0.0, 0.1);
    EXPECT_EQ(h.count, 5u);
    for (const IndividualWave& w : h.waves) EXPECT_NEAR(w.period, 1.0, 1e-12);
    EXPECT_THROW(zeroUpCrossing(eta, 0.1, false, 0.0, -1.0), std::invalid_argument);
}

// -- Three-gauge reflection (Mansard & Funke 1980) -------------------------------------------

// Issue target: an incident JONSWAP sea and its reflection (K_r = 0.3, a random phase per
// component) at three gauges spaced by Mansard & Funke's rule: K_r and the incident Hm0
// within 2 %. The two-gauge method at one frequency cannot do this (a spectrum), and
// swapping the direction of travel exchanges incident and reflected (K_r -> 1/0.3).
TEST(ThreeGaugeReflection, separatesIncidentAndReflectedSpectra)
{
    const double Hs = 0.04, fp = 1.0, d = 0.5, dt = 0.02, duration = 400, Kr = 0.3;
    const std::size_t n = std::size_t(duration / dt);
    auto k = [&](double f) { return waveNumber(2 * pi * f, d); };
    const double lambdaP = 2 * pi / k(fp);
    const std::vector<double> x = {3.0, 3.0 + lambdaP / 10, 3.0 + lambdaP / 4};
    const auto incident = jonswapSea(Hs, fp, 3.3, 1.0 / duration, 21);
    std::vector<Component> reflected = incident;
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(0, 2 * pi);
    for (Component& c : reflected) { c.a *= Kr; c.phase = u(rng); }

    std::vector<std::vector<double>> eta;
    for (double xp : x)
    {
        std::vector<double> e = record(incident, dt, n, xp, k, +1), r = record(reflected, dt, n, xp, k, -1);
        for (std::size_t i = 0; i < n; ++i) e[i] += r[i];
        eta.push_back(e);
    }
    const std::vector<std::span<const double>> spans(eta.begin(), eta.end());
    ThreeGaugeOptions o;
    o.segmentLength = 2000;
    o.fLow = 0.5 * fp;
    o.fHigh = 3.0 * fp;
    const ThreeGaugeReflection r = separateIncidentReflectedSpectra(spans, x, dt, k, o);
    EXPECT_NEAR(r.reflectionCoefficient / Kr, 1, 0.02);
    // The incident Hm0 of the band (a few per mille of m0 lie outside 0.5 .. 3 fp).
    EXPECT_NEAR(r.Hm0Incident / Hs, 1, 0.02);
    EXPECT_NEAR(r.Hm0Reflected / (Kr * Hs), 1, 0.02);
    for (std::size_t b = 0; b < r.frequency.size(); ++b)
    {
        if (r.frequency[b] >= 0.5 * fp && r.frequency[b] <= 3 * fp) { EXPECT_TRUE(r.used[b]) << r.frequency[b]; }
    }

    // The same gauges read with the wave travelling the other way.
    const std::vector<double> mirrored = {-x[0], -x[1], -x[2]};
    const ThreeGaugeReflection back = separateIncidentReflectedSpectra(spans, mirrored, dt, k, o);
    EXPECT_NEAR(back.reflectionCoefficient * Kr, 1, 0.05);

    EXPECT_THROW(separateIncidentReflectedSpectra({spans[0], spans[1]}, {x[0], x[1]}, dt, k, o), std::invalid_argument);
    EXPECT_THROW(separateIncidentReflectedSpectra(spans, {x[0], x[0], x[2]}, dt, k, o), std::invalid_argument);
}
