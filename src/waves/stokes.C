#include "stokes.H"

#include <cmath>
#include <stdexcept>

namespace swf {

// cosh x (2 + cosh 2x) / sinh^3 x: divide by cosh^3 x and use cosh 2x = 2 cosh^2 x - 1,
// so (2 + cosh 2x) / cosh^2 x = 2 + sech^2 x. No overflow at large kd.
double stokesSecondHarmonicAmplitude(double amplitude, double k, double depth)
{
    if (!(k > 0.0) || !(depth > 0.0))
        throw std::invalid_argument("swf waves: Stokes a2 needs k > 0 and d > 0");
    const double x = k * depth;
    const double t = std::tanh(x);
    const double e = std::exp(-2.0 * x);
    const double sech2 = 4.0 * e / ((1.0 + e) * (1.0 + e));
    return 0.25 * k * amplitude * amplitude * (2.0 + sech2) / (t * t * t);
}

double stokesSecondHarmonicAmplitudeDeepWater(double amplitude, double k)
{
    if (!(k > 0.0)) throw std::invalid_argument("swf waves: Stokes a2 needs k > 0");
    return 0.5 * k * amplitude * amplitude;
}

double stokesSecondOrderElevation(double amplitude, double k, double depth, double theta)
{
    return amplitude * std::cos(theta)
         + stokesSecondHarmonicAmplitude(amplitude, k, depth) * std::cos(2.0 * theta);
}

double linearEnergyDensity(double waveHeight, double rho, double g)
{
    return rho * g * waveHeight * waveHeight / 8.0;
}

} // namespace swf
