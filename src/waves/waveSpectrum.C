#include "waveSpectrum.H"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swf {

namespace {

void require(bool ok, const std::string& message)
{
    if (!ok) throw std::invalid_argument("swf waves: " + message);
}

// Pierson-Moskowitz shape for Hs = fp = 1: 5/16 x^-5 exp(-5/4 x^-4); its integral over
// (0, inf) is 1/16 (substitute u = 5/4 x^-4).
double pmShape(double x)
{
    if (!(x > 0)) return 0;
    const double x4 = x * x * x * x;
    return 5.0 / 16.0 / (x4 * x) * std::exp(-1.25 / x4);
}

} // namespace

WaveSpectrum::WaveSpectrum(Shape shape, double Hs, double Tp, double gamma, double sigmaA, double sigmaB)
    : shape_(shape), Hs_(Hs), Tp_(Tp), gamma_(shape == Shape::JONSWAP ? gamma : 1.0), sigmaA_(sigmaA), sigmaB_(sigmaB)
{
    require(Hs > 0 && std::isfinite(Hs), "spectrum: Hs must be positive");
    require(Tp > 0 && std::isfinite(Tp), "spectrum: Tp must be positive");
    if (shape_ == Shape::PiersonMoskowitz) return;
    require(gamma >= 1 && std::isfinite(gamma), "JONSWAP: gamma must be at least 1");
    require(sigmaA > 0 && sigmaB > 0, "JONSWAP: sigmaA and sigmaB must be positive");

    // m0 of S_PM gamma^r = 1/16 + integral of S_PM (gamma^r - 1), whose integrand vanishes
    // beyond 12 sigma of the peak (r < e^-72). Simpson's rule on 4000 intervals; at
    // gamma = 1 the correction is exactly 0 and C = 1.
    const double a = std::max(0.02, 1 - 12 * sigmaA), b = 1 + 12 * sigmaB;
    const int n = 4000;
    const double h = (b - a) / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i)
    {
        const double x = a + i * h;
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * (shapeFactor(x) - pmShape(x));
    }
    C_ = (1.0 / 16) / (1.0 / 16 + sum * h / 3);
}

double WaveSpectrum::shapeFactor(double x) const
{
    const double pm = pmShape(x);
    if (shape_ == Shape::PiersonMoskowitz || gamma_ == 1) return pm;
    const double sigma = x <= 1 ? sigmaA_ : sigmaB_;
    const double r = std::exp(-(x - 1) * (x - 1) / (2 * sigma * sigma));
    return pm * std::pow(gamma_, r);
}

// S(f) = Hs^2 / fp * shape(f / fp): the shape is written for Hs = fp = 1.
double WaveSpectrum::operator()(double f) const
{
    if (!(f > 0)) return 0;
    const double fp = 1 / Tp_;
    return C_ * Hs_ * Hs_ / fp * shapeFactor(f / fp);
}

ComponentGrid componentFrequencies(double fMin, double fMax, int N, double duration)
{
    require(fMin > 0 && fMax > fMin, "frequency band: need 0 < fMin < fMax");
    require(duration > 0 && std::isfinite(duration), "duration must be positive");
    require(N >= 1, "the number of components must be at least 1");
    const double bins = (fMax - fMin) * duration;    // bins of 1/duration in the band
    const long q = std::lround(bins / N);
    if (q < 1)
        throw std::invalid_argument("swf waves: " + std::to_string(N) + " components of at least 1/duration = " +
                                    std::to_string(1 / duration) + " Hz do not fit in the band of " +
                                    std::to_string(fMax - fMin) + " Hz: at most " +
                                    std::to_string(long(std::floor(bins + 0.5))) +
                                    " components, or a longer duration");
    ComponentGrid grid;
    grid.df = double(q) / duration;
    const long m = std::max(1L, std::lround((fMin + 0.5 * grid.df) * duration));
    grid.f.resize(N);
    for (int n = 0; n < N; ++n) grid.f[n] = double(m + long(n) * q) / duration;
    return grid;
}

UniformSequence::UniformSequence(std::uint64_t seed) : engine_(seed) {}

// The top 53 bits as a double in [0, 1).
double UniformSequence::next()
{
    return double(engine_() >> 11) * 0x1.0p-53;
}

} // namespace swf
