#include "reflection.H"

#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "waveSpectrum.H"

namespace swf {

ReflectionAnalysis separateIncidentReflected(std::complex<double> z1, std::complex<double> z2,
                                             double k, double spacing, double frequency)
{
    if (!(k > 0.0)) throw std::invalid_argument("swf analysis: the wave number must be positive");
    const double phase = k * spacing;
    const double s = std::sin(phase);
    if (s == 0.0 || spacing == 0.0)
        throw std::invalid_argument("swf analysis: gauge spacing is a multiple of half a wavelength; "
                                    "incident and reflected waves cannot be separated");

    const std::complex<double> i(0.0, 1.0);
    const std::complex<double> e = std::exp(i * phase);
    ReflectionAnalysis r;
    r.frequency = frequency;
    r.waveNumber = k;
    r.spacing = spacing;
    r.spacingOverWavelength = phase / (2.0 * std::numbers::pi);
    r.incident = (z1 * e - z2) / (2.0 * i * s);
    r.reflected = (z2 - z1 / e) / (2.0 * i * s);
    r.incidentAmplitude = std::abs(r.incident);
    r.reflectedAmplitude = std::abs(r.reflected);
    r.reflectionCoefficient = r.incidentAmplitude > 0.0 ? r.reflectedAmplitude / r.incidentAmplitude : 0.0;

    // Errors in Z are amplified by 1/|sin k Dl|; Goda & Suzuki keep Dl/lambda in (0.05, 0.45).
    const double ratio = std::fabs(r.spacingOverWavelength);
    const double mod = std::fmod(ratio, 0.5);
    r.nearSingular = mod < 0.05 || mod > 0.45;
    r.outsideGodaRange = ratio <= 0.05 || ratio >= 0.45;
    if (r.nearSingular || r.outsideGodaRange) {
        char buffer[256];
        std::snprintf(buffer, sizeof buffer,
                      "gauge spacing Δl/λ = %.3f is %s (Goda & Suzuki 1976 recommend 0.05 < Δl/λ < 0.45): "
                      "errors are amplified by 1/|sin kΔl| = %.3g",
                      ratio, r.nearSingular ? "near a multiple of λ/2" : "outside the recommended range",
                      1.0 / std::fabs(s));
        r.warning = buffer;
    }
    return r;
}

ReflectionAnalysis separateIncidentReflected(std::span<const double> eta1, std::span<const double> eta2,
                                             double dt, double k, double spacing, double frequency,
                                             WindowType window)
{
    if (eta1.size() != eta2.size())
        throw std::invalid_argument("swf analysis: the two gauge series must be simultaneous (same length)");
    if (!(frequency > 0.0)) throw std::invalid_argument("swf analysis: the frequency must be positive");
    const WindowedSeries g1(eta1, dt, window, true), g2(eta2, dt, window, true);
    return separateIncidentReflected(g1.fit(frequency).amplitude, g2.fit(frequency).amplitude,
                                     k, spacing, frequency);
}

namespace {
struct FftwFree { void operator()(void* p) const { fftw_free(p); } };
struct PlanFree { void operator()(fftw_plan p) const { fftw_destroy_plan(p); } };
} // namespace

ThreeGaugeReflection separateIncidentReflectedSpectra(const std::vector<std::span<const double>>& eta,
                                                      const std::vector<double>& x, double dt,
                                                      const std::function<double(double)>& waveNumber,
                                                      const ThreeGaugeOptions& o)
{
    using C = std::complex<double>;
    if (eta.size() != 3 || x.size() != 3)
        throw std::invalid_argument("swf analysis: Mansard-Funke needs exactly three gauges");
    if (eta[1].size() != eta[0].size() || eta[2].size() != eta[0].size())
        throw std::invalid_argument("swf analysis: the three gauge series must be simultaneous (same length)");
    if (!(dt > 0.0)) throw std::invalid_argument("swf analysis: the time step must be positive");
    if (x[0] == x[1] || x[0] == x[2] || x[1] == x[2])
        throw std::invalid_argument("swf analysis: the three gauges must be at different x");
    if (eta[0].size() < 16) throw std::invalid_argument("swf analysis: Mansard-Funke needs at least 16 samples");

    WelchOptions wo;
    wo.segmentLength = o.segmentLength;
    wo.segments = o.segments;
    wo.overlap = o.overlap;
    std::size_t L = 0;
    const std::vector<std::size_t> starts = welchSegmentStarts(eta[0].size(), wo, L);
    const std::vector<double> w = periodicHann(L);
    double U = 0;
    for (double v : w) U += v * v;
    const std::size_t nf = L / 2 + 1;

    std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * L)));
    std::unique_ptr<fftw_complex, FftwFree> out(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * nf)));
    if (!in || !out) throw std::runtime_error("swf analysis: fftw_malloc failed");
    std::unique_ptr<std::remove_pointer_t<fftw_plan>, PlanFree> plan(
        fftw_plan_dft_r2c_1d(static_cast<int>(L), in.get(), out.get(), FFTW_ESTIMATE));
    if (!plan) throw std::runtime_error("swf analysis: FFTW could not make a plan");

    ThreeGaugeReflection r;
    r.df = 1.0 / (static_cast<double>(L) * dt);
    r.segments = starts.size();
    r.segmentLength = L;
    r.frequency.resize(nf);
    r.incident.assign(nf, 0.0);
    r.reflected.assign(nf, 0.0);
    r.conditioning.assign(nf, 0.0);
    r.used.assign(nf, false);

    // Per bin: the phase factors e^{ik x_p'} and the normal-equation matrix.
    std::vector<std::array<C, 3>> phase(nf);
    std::vector<C> S(nf);
    for (std::size_t k = 1; k < nf; ++k) {
        r.frequency[k] = static_cast<double>(k) * r.df;
        const double kw = waveNumber(r.frequency[k]);
        S[k] = 0.0;
        for (int p = 0; p < 3; ++p) {
            phase[k][p] = std::exp(C(0.0, kw * (x[p] - x[0])));
            S[k] += phase[k][p] * phase[k][p];
        }
        r.conditioning[k] = 1.0 - std::norm(S[k]) / 9.0;
    }

    const double fs = 1.0 / dt;
    std::vector<std::vector<C>> Z(3, std::vector<C>(nf));
    for (const std::size_t start : starts) {
        for (int p = 0; p < 3; ++p) {
            double mean = 0;
            for (std::size_t i = 0; i < L; ++i) mean += eta[p][start + i];
            mean /= static_cast<double>(L);
            for (std::size_t i = 0; i < L; ++i) in.get()[i] = w[i] * (eta[p][start + i] - mean);
            fftw_execute(plan.get());
            for (std::size_t k = 0; k < nf; ++k) Z[p][k] = C(out.get()[k][0], out.get()[k][1]);
        }
        for (std::size_t k = 1; k < nf; ++k) {
            const double det = 9.0 * r.conditioning[k];
            if (!(det > 1e-12)) continue;
            C b1 = 0.0, b2 = 0.0;
            for (int p = 0; p < 3; ++p) {
                b1 += Z[p][k] * phase[k][p];
                b2 += Z[p][k] / phase[k][p];
            }
            const C I = (3.0 * b1 - S[k] * b2) / det;
            const C R = (3.0 * b2 - std::conj(S[k]) * b1) / det;
            const double c = (L % 2 == 0 && k == L / 2) ? 1.0 : 2.0;
            r.incident[k] += c * std::norm(I) / (fs * U);
            r.reflected[k] += c * std::norm(R) / (fs * U);
        }
    }
    for (std::size_t k = 0; k < nf; ++k) {
        r.incident[k] /= static_cast<double>(starts.size());
        r.reflected[k] /= static_cast<double>(starts.size());
        r.used[k] = k > 0 && r.frequency[k] >= o.fLow && r.frequency[k] <= o.fHigh &&
                    r.conditioning[k] >= o.minConditioning;
        if (r.used[k]) {
            r.m0Incident += r.incident[k] * r.df;
            r.m0Reflected += r.reflected[k] * r.df;
        }
    }
    if (!(r.m0Incident > 0.0))
        throw std::invalid_argument("swf analysis: no usable frequency bin for the three-gauge separation (band or "
                                    "gauge spacing: every spacing near a multiple of half a wavelength)");
    r.Hm0Incident = 4.0 * std::sqrt(r.m0Incident);
    r.Hm0Reflected = 4.0 * std::sqrt(r.m0Reflected);
    r.reflectionCoefficient = std::sqrt(r.m0Reflected / r.m0Incident);
    return r;
}

} // namespace swf
