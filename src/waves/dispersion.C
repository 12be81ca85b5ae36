#include "dispersion.H"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swf {

using std::numbers::pi;

namespace {

void requirePositive(double value, const char* what)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string("swf waves: ") + what
                                    + " must be positive and finite, got " + std::to_string(value));
}

// sech^2(x) without overflow: 4 e^{-2x} / (1 + e^{-2x})^2 (x >= 0).
double sech2(double x)
{
    const double e = std::exp(-2.0 * std::fabs(x));
    return 4.0 * e / ((1.0 + e) * (1.0 + e));
}

} // namespace

// Solves x tanh x = y (x = kd, y = omega^2 d / g) by Newton, safeguarded by a
// bracket so that a poor step can never leave the root's interval.
double waveNumber(double omega, double depth, double g)
{
    requirePositive(omega, "angular frequency");
    requirePositive(depth, "depth");
    requirePositive(g, "gravity");

    const double y = omega * omega * depth / g;

    // Fenton & McKee (1990): within 1.5 % everywhere, so Newton needs few steps.
    double x = y * std::pow(1.0 / std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);

    // Bracket: f(x) = x tanh x - y is increasing for x > 0, f(0) = -y < 0.
    double lo = 0.0, hi = x;
    while (hi * std::tanh(hi) - y < 0.0) hi *= 2.0;

    for (int it = 0; it < 100; ++it) {
        const double t = std::tanh(x);
        const double f = x * t - y;
        if (f == 0.0) break;
        if (f < 0.0) lo = x; else hi = x;
        const double df = t + x * sech2(x);
        double xNew = x - f / df;
        if (!(xNew > lo && xNew < hi)) xNew = 0.5 * (lo + hi);   // bisection fallback
        const double step = std::fabs(xNew - x);
        x = xNew;
        // Quadratic convergence: once a step is below 1e-15 x, x is at round-off.
        if (step <= 1e-15 * x) break;
    }
    return x / depth;
}

double waveNumberFromPeriod(double period, double depth, double g)
{
    requirePositive(period, "period");
    return waveNumber(2.0 * pi / period, depth, g);
}

double angularFrequency(double k, double depth, double g)
{
    requirePositive(k, "wave number");
    requirePositive(depth, "depth");
    requirePositive(g, "gravity");
    return std::sqrt(g * k * std::tanh(k * depth));
}

double wavelengthFromPeriod(double period, double depth, double g)
{
    return 2.0 * pi / waveNumberFromPeriod(period, depth, g);
}

double periodFromWavelength(double wavelength, double depth, double g)
{
    requirePositive(wavelength, "wavelength");
    return 2.0 * pi / angularFrequency(2.0 * pi / wavelength, depth, g);
}

double phaseCelerity(double k, double depth, double g)
{
    return angularFrequency(k, depth, g) / k;
}

// 2x / sinh 2x = 4x e^{-2x} / (1 - e^{-4x}); expm1 keeps digits for small x,
// and the series 1 - (2x)^2/6 avoids 0/0 at x -> 0.
double groupToPhaseRatio(double kd)
{
    requirePositive(kd, "kd");
    const double u = 2.0 * kd;
    double ratio;   // u / sinh u
    if (u < 1e-4) {
        ratio = 1.0 - u * u / 6.0;
    } else {
        ratio = -2.0 * u * std::exp(-u) / std::expm1(-2.0 * u);
    }
    return 0.5 * (1.0 + ratio);
}

double groupCelerity(double k, double depth, double g)
{
    return groupToPhaseRatio(k * depth) * phaseCelerity(k, depth, g);
}

double deepWaterWaveNumber(double omega, double g)
{
    requirePositive(omega, "angular frequency");
    requirePositive(g, "gravity");
    return omega * omega / g;
}

double deepWaterWavelength(double period, double g)
{
    requirePositive(period, "period");
    requirePositive(g, "gravity");
    return g * period * period / (2.0 * pi);
}

double deepWaterCelerity(double period, double g)
{
    requirePositive(period, "period");
    requirePositive(g, "gravity");
    return g * period / (2.0 * pi);
}

double shallowWaterCelerity(double depth, double g)
{
    requirePositive(depth, "depth");
    requirePositive(g, "gravity");
    return std::sqrt(g * depth);
}

double shallowWaterWaveNumber(double omega, double depth, double g)
{
    requirePositive(omega, "angular frequency");
    return omega / shallowWaterCelerity(depth, g);
}

} // namespace swf
