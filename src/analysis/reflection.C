#include "reflection.H"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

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

} // namespace swf
