#include "waveSpectrum.H"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swf {

namespace {

struct FftwFree { void operator()(void* p) const { fftw_free(p); } };
struct PlanFree { void operator()(fftw_plan p) const { fftw_destroy_plan(p); } };

void finish(SpectralParameters& p)
{
    if (!(p.m0 > 0.0)) throw std::invalid_argument("swf analysis: the spectrum has no variance in the band");
    p.Hm0 = 4.0 * std::sqrt(p.m0);
    p.Tm01 = p.m1 > 0.0 ? p.m0 / p.m1 : 0.0;
    p.Tm02 = p.m2 > 0.0 ? std::sqrt(p.m0 / p.m2) : 0.0;
    p.Tp = p.fp > 0.0 ? 1.0 / p.fp : 0.0;
    p.TpRefined = p.fpRefined > 0.0 ? 1.0 / p.fpRefined : 0.0;
}

} // namespace

std::vector<double> periodicHann(std::size_t n)
{
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i)
        w[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n)));
    return w;
}

std::vector<std::size_t> welchSegmentStarts(std::size_t n, const WelchOptions& o, std::size_t& L)
{
    if (!(o.overlap >= 0.0 && o.overlap < 1.0))
        throw std::invalid_argument("swf analysis: Welch overlap " + std::to_string(o.overlap) + " is not in [0, 1)");
    L = o.segmentLength;
    if (L == 0) {
        if (o.segments < 1) throw std::invalid_argument("swf analysis: Welch needs at least one segment");
        // K segments of L with step (1 - overlap) L cover n = L (1 + (K - 1)(1 - overlap)).
        L = static_cast<std::size_t>(std::floor(static_cast<double>(n) /
                                                (1.0 + static_cast<double>(o.segments - 1) * (1.0 - o.overlap))));
    }
    if (L < 8 || L > n)
        throw std::invalid_argument("swf analysis: Welch segment of " + std::to_string(L) + " samples for a record of " +
                                    std::to_string(n) + " (needs 8 .. record length)");
    const std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround((1.0 - o.overlap) * double(L))));
    std::vector<std::size_t> starts;
    for (std::size_t s = 0; s + L <= n; s += step) starts.push_back(s);
    return starts;
}

VarianceSpectrum welchSpectrum(std::span<const double> x, double dt, const WelchOptions& options)
{
    if (x.size() < 16) throw std::invalid_argument("swf analysis: a Welch spectrum needs at least 16 samples");
    if (!(dt > 0.0)) throw std::invalid_argument("swf analysis: the time step must be positive");
    std::size_t L = 0;
    const std::vector<std::size_t> starts = welchSegmentStarts(x.size(), options, L);
    const std::vector<double> w = periodicHann(L);
    double U = 0;
    for (double v : w) U += v * v;

    std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * L)));
    std::unique_ptr<fftw_complex, FftwFree> out(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (L / 2 + 1))));
    if (!in || !out) throw std::runtime_error("swf analysis: fftw_malloc failed");
    std::unique_ptr<std::remove_pointer_t<fftw_plan>, PlanFree> plan(
        fftw_plan_dft_r2c_1d(static_cast<int>(L), in.get(), out.get(), FFTW_ESTIMATE));
    if (!plan) throw std::runtime_error("swf analysis: FFTW could not make a plan");

    VarianceSpectrum s;
    const std::size_t nf = L / 2 + 1;
    s.df = 1.0 / (static_cast<double>(L) * dt);
    s.segmentLength = L;
    s.segments = starts.size();
    s.overlap = options.overlap;
    s.frequency.resize(nf);
    s.density.assign(nf, 0.0);
    for (std::size_t k = 0; k < nf; ++k) s.frequency[k] = static_cast<double>(k) * s.df;

    const double fs = 1.0 / dt;
    for (const std::size_t start : starts) {
        double mean = 0;
        for (std::size_t i = 0; i < L; ++i) mean += x[start + i];
        mean /= static_cast<double>(L);
        for (std::size_t i = 0; i < L; ++i) in.get()[i] = w[i] * (x[start + i] - mean);
        fftw_execute(plan.get());
        for (std::size_t k = 0; k < nf; ++k) {
            const bool single = k == 0 || (L % 2 == 0 && k == L / 2);
            const double p = out.get()[k][0] * out.get()[k][0] + out.get()[k][1] * out.get()[k][1];
            s.density[k] += (single ? 1.0 : 2.0) * p / (fs * U);
        }
    }
    for (double& v : s.density) v /= static_cast<double>(starts.size());
    return s;
}

SpectralParameters spectralParameters(const VarianceSpectrum& s, double fLow, double fHigh)
{
    SpectralParameters p;
    std::size_t first = s.frequency.size(), last = 0;
    double best = -1;
    for (std::size_t k = 1; k < s.frequency.size(); ++k) {
        const double f = s.frequency[k];
        if (f < fLow || f > fHigh) continue;
        first = std::min(first, k);
        last = k;
        const double S = s.density[k];
        p.m0 += S * s.df;
        p.m1 += f * S * s.df;
        p.m2 += f * f * S * s.df;
        if (S > best) { best = S; p.peakBin = k; }
    }
    if (best < 0)
        throw std::invalid_argument("swf analysis: no spectral bin in the band " + std::to_string(fLow) + " .. " +
                                    std::to_string(fHigh) + " Hz");
    p.fLow = s.frequency[first];
    p.fHigh = s.frequency[last];
    p.fp = s.frequency[p.peakBin];
    p.fpRefined = p.fp;
    if (p.peakBin > first && p.peakBin < last) {
        const double a = s.density[p.peakBin - 1], b = s.density[p.peakBin], c = s.density[p.peakBin + 1];
        const double curvature = a - 2 * b + c;
        if (curvature < 0) p.fpRefined = p.fp + 0.5 * (a - c) / curvature * s.df;
    }
    finish(p);
    return p;
}

SpectralParameters spectralParameters(std::span<const double> f, std::span<const double> S, double fLow, double fHigh)
{
    if (f.size() != S.size() || f.size() < 2)
        throw std::invalid_argument("swf analysis: a tabulated spectrum needs at least 2 (f, S) pairs");
    SpectralParameters p;
    double best = -1;
    bool any = false;
    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
        // The part of [f_i, f_i+1] inside the band, with S interpolated linearly.
        const double a = std::max(f[i], fLow), b = std::min(f[i + 1], fHigh);
        if (!(b > a)) continue;
        any = true;
        const double Sa = interpolateSpectrum(f, S, a), Sb = interpolateSpectrum(f, S, b);
        const double h = b - a;
        p.m0 += 0.5 * h * (Sa + Sb);
        p.m1 += 0.5 * h * (a * Sa + b * Sb);
        p.m2 += 0.5 * h * (a * a * Sa + b * b * Sb);
    }
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f[i] >= fLow && f[i] <= fHigh && S[i] > best) { best = S[i]; p.peakBin = i; }
    if (!any || best < 0) throw std::invalid_argument("swf analysis: the tabulated spectrum has no point in the band");
    p.fLow = std::max(f.front(), fLow);
    p.fHigh = std::min(f.back(), fHigh);
    p.fp = p.fpRefined = f[p.peakBin];
    finish(p);
    return p;
}

double interpolateSpectrum(std::span<const double> f, std::span<const double> S, double at)
{
    if (f.empty() || at < f.front() || at > f.back()) return 0.0;
    const auto it = std::upper_bound(f.begin(), f.end(), at);
    if (it == f.end()) return S.back();
    const std::size_t j = static_cast<std::size_t>(it - f.begin());
    if (j == 0) return S.front();
    const double s = (at - f[j - 1]) / (f[j] - f[j - 1]);
    return S[j - 1] + s * (S[j] - S[j - 1]);
}

} // namespace swf
