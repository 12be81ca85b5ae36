#include "spectrum.H"

#include <fftw3.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace swf {

namespace {

struct FftwFree { void operator()(void* p) const { fftw_free(p); } };
struct PlanFree { void operator()(fftw_plan p) const { fftw_destroy_plan(p); } };
using PlanPtr = std::unique_ptr<std::remove_pointer_t<fftw_plan>, PlanFree>;

void requireSeries(std::span<const double> x, double dt)
{
    if (x.size() < 4) throw std::invalid_argument("swf analysis: a spectrum needs at least 4 samples");
    if (!(dt > 0.0)) throw std::invalid_argument("swf analysis: the time step must be positive");
}

// Golden-section search (Kiefer 1953) for the maximum of a unimodal score on [a, b].
template<class Score>
double goldenSectionMax(const Score& score, double a, double b, double tolerance)
{
    const double invPhi = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - invPhi * (b - a), d = a + invPhi * (b - a);
    double fc = score(c), fd = score(d);
    while (b - a > tolerance) {
        if (fc > fd) { b = d; d = c; fd = fc; c = b - invPhi * (b - a); fc = score(c); }
        else         { a = c; c = d; fc = fd; d = a + invPhi * (b - a); fd = score(d); }
    }
    return 0.5 * (a + b);
}

} // namespace

AmplitudeSpectrum amplitudeSpectrum(std::span<const double> x, double dt, const SpectrumOptions& options)
{
    requireSeries(x, dt);
    const std::size_t n = x.size();
    const std::size_t m = n * std::max<std::size_t>(options.zeroPadFactor, 1);
    const std::vector<double> w = windowWeights(n, options.window);

    double sumW = 0, sumWx = 0;
    for (std::size_t i = 0; i < n; ++i) { sumW += w[i]; sumWx += w[i] * x[i]; }
    // The weighted mean, so that the windowed series has exactly zero DC.
    const double mean = options.removeMean ? sumWx / sumW : 0.0;

    std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * m)));
    std::unique_ptr<fftw_complex, FftwFree> out(
        static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (m / 2 + 1))));
    if (!in || !out) throw std::runtime_error("swf analysis: fftw_malloc failed");
    // FFTW_ESTIMATE: plan once per call without overwriting the input.
    // (FFTW planning is not thread-safe: do not call this concurrently.)
    PlanPtr plan(fftw_plan_dft_r2c_1d(static_cast<int>(m), in.get(), out.get(), FFTW_ESTIMATE));
    if (!plan) throw std::runtime_error("swf analysis: FFTW could not make a plan");

    for (std::size_t i = 0; i < n; ++i) in.get()[i] = w[i] * (x[i] - mean);
    for (std::size_t i = n; i < m; ++i) in.get()[i] = 0.0;
    fftw_execute(plan.get());

    AmplitudeSpectrum s;
    s.df = 1.0 / (static_cast<double>(m) * dt);
    const std::size_t nf = m / 2 + 1;
    s.frequency.resize(nf);
    s.amplitude.resize(nf);
    for (std::size_t k = 0; k < nf; ++k) {
        const double mag = std::hypot(out.get()[k][0], out.get()[k][1]);
        const bool single = k == 0 || (m % 2 == 0 && k == m / 2);   // DC and Nyquist have no mirror
        s.frequency[k] = static_cast<double>(k) * s.df;
        s.amplitude[k] = (single ? 1.0 : 2.0) * mag / sumW;
    }
    return s;
}

SpectralPeak dominantFrequency(std::span<const double> x, double dt, const SpectrumOptions& options)
{
    const AmplitudeSpectrum s = amplitudeSpectrum(x, dt, options);
    const double n = static_cast<double>(x.size());
    const double fNyquist = 0.5 / dt;
    // Skip DC's main lobe (Hann: 2 unpadded bins) and the last bins below Nyquist,
    // where the sinusoid fit is singular.
    const double fLo = std::max(options.minFrequency, 2.0 / (n * dt));
    const double fHi = std::min(options.maxFrequency, fNyquist - 2.0 / (n * dt));

    std::size_t best = 0;
    double bestAmp = -1;
    for (std::size_t k = 1; k < s.frequency.size(); ++k) {
        if (s.frequency[k] < fLo || s.frequency[k] > fHi) continue;
        if (s.amplitude[k] > bestAmp) { bestAmp = s.amplitude[k]; best = k; }
    }
    if (bestAmp < 0) throw std::invalid_argument("swf analysis: no spectral bin inside the search range");

    const WindowedSeries series(x, dt, options.window, options.removeMean);
    // The weighted residual is smallest where `explained` is largest: for a pure
    // sinusoid exactly at its frequency.
    auto score = [&](double f) { return series.fit(f).explained; };

    // The true peak lies within one padded bin of the largest bin.
    const double a = std::max(s.frequency[best] - s.df, 0.5 * fLo);
    const double b = std::min(s.frequency[best] + s.df, fNyquist - 1.0 / (n * dt));
    const double fPeak = goldenSectionMax(score, a, b, 1e-12 * s.frequency[best]);
    const SinusoidFit fit = series.fit(fPeak);
    return {fit.frequency, fit.magnitude(), fit.phase()};
}

HarmonicAmplitudes harmonicAmplitudesAt(std::span<const double> x, double dt, double fundamental,
                                        int count, const SpectrumOptions& options)
{
    requireSeries(x, dt);
    if (!(fundamental > 0.0)) throw std::invalid_argument("swf analysis: the fundamental frequency must be positive");
    const WindowedSeries series(x, dt, options.window, options.removeMean);
    HarmonicAmplitudes h;
    h.fundamental = fundamental;
    for (const SinusoidFit& fit : series.fitHarmonics(fundamental, count)) {
        h.amplitude.push_back(fit.magnitude());
        h.phase.push_back(fit.phase());
    }
    return h;
}

HarmonicAmplitudes harmonicAmplitudes(std::span<const double> x, double dt, int count, const SpectrumOptions& options)
{
    const double f0 = dominantFrequency(x, dt, options).frequency;
    // The single-sinusoid peak is biased by the other harmonics' leakage (tiny,
    // but not zero); the joint fit is exact for a periodic signal, so refine f
    // on it, within a quarter of the unpadded bin (far larger than that bias).
    const WindowedSeries series(x, dt, options.window, options.removeMean);
    auto score = [&](double f) { return series.fitHarmonics(f, count).front().explained; };
    const double half = 0.25 / (static_cast<double>(x.size()) * dt);
    const double f = goldenSectionMax(score, f0 - half, f0 + half, 1e-12 * f0);
    return harmonicAmplitudesAt(x, dt, f, count, options);
}

} // namespace swf
