#include "regularWave.H"

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "dictionary.H"
#include "stokes.H"
#include "waveModels.H"

namespace swf {

RegularWave::RegularWave(double H, double T, double lambda, double depth, double g, Theory theory)
    : WaveModel(depth, g), height_(H), theory_(theory)
{
    if (!(H > 0)) throw std::invalid_argument("swf waves: the wave height must be positive");
    if ((T > 0) == (lambda > 0)) throw std::invalid_argument("swf waves: give exactly one of period and wavelength");
    // The same operations, in the same order, as the flap always used: its motion
    // stays bit-identical for the original dictionary.
    if (T > 0)
    {
        period_ = T;
        wavelength_ = wavelengthFromPeriod(period_, depth, g);
    }
    else
    {
        wavelength_ = lambda;
        period_ = periodFromWavelength(wavelength_, depth, g);
    }
    components_.push_back({0.5 * height_, 2 * M_PI / period_, 2 * M_PI / wavelength_, 0.0});
}

std::unique_ptr<WaveModel> RegularWave::fromDictionary(const Dictionary& d, double depth, double g)
{
    const double H = d.get<double>("waveHeight");
    if (!(H > 0)) d.error("waveHeight", "must be positive");
    const bool hasPeriod = d.found("wavePeriod"), hasLength = d.found("waveLength");
    if (hasPeriod == hasLength)
        d.error(hasPeriod ? "waveLength" : "wavePeriod", "give exactly one of wavePeriod and waveLength");
    double T = 0, lambda = 0;
    if (hasPeriod)
    {
        T = d.get<double>("wavePeriod");
        if (!(T > 0)) d.error("wavePeriod", "must be positive");
    }
    else
    {
        lambda = d.get<double>("waveLength");
        if (!(lambda > 0)) d.error("waveLength", "must be positive");
    }
    const Theory theory = d.getWordOrDefault("theory", {"linear", "secondOrderStokes"}, "linear") == "linear"
                              ? Theory::linear
                              : Theory::secondOrderStokes;
    auto wave = std::make_unique<RegularWave>(H, T, lambda, depth, g, theory);
    checkBreakingLimit(d, "waveHeight", H, wave->wavelength(), depth, "the wave height H");
    return wave;
}

double RegularWave::eta(double x, double t) const
{
    const WaveComponent& c = components_[0];
    const double theta = c.k * x - c.omega * t;
    if (theory_ == Theory::linear) return c.amplitude * std::cos(theta);
    return stokesSecondOrderElevation(c.amplitude, c.k, depth(), theta);
}

// Second-order velocity, z from the bottom: the depth ratio
//   cosh(2kz)/sinh^4(kd) = 8 (e^{2k(z-2d)} + e^{-2k(z+2d)}) / (1 - e^{-2kd})^4
// does not overflow.
WaveModel::Velocity RegularWave::velocity(double x, double z, double t) const
{
    Velocity v = WaveModel::velocity(x, z, t);
    if (theory_ == Theory::linear) return v;
    const WaveComponent& c = components_[0];
    const double d = depth(), k = c.k, a = c.amplitude;
    const double den = std::pow(-std::expm1(-2 * k * d), 4);
    const double ep = std::exp(2 * k * (z - 2 * d)), em = std::exp(-2 * k * (z + 2 * d));
    const double theta = k * x - c.omega * t;
    const double scale = 0.75 * a * a * c.omega * k * 8 / den;
    v.u += scale * (ep + em) * std::cos(2 * theta);
    v.w += scale * (ep - em) * std::sin(2 * theta);
    return v;
}

void RegularWave::report(std::ostream& os) const
{
    const double kd = components_[0].k * depth();
    os << "    wave model           regular (" << (theory_ == Theory::linear ? "linear" : "secondOrderStokes") << ")\n"
       << "    wave height H        " << height_ << " m\n"
       << "    period T             " << period_ << " s (f = " << 1 / period_ << " Hz)\n"
       << "    wavelength           " << wavelength_ << " m (finite-depth dispersion, kd = " << kd << ")\n";
}

} // namespace swf
