#include "wavemakerTransfer.H"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swf {

namespace {

void requireKd(double kd)
{
    if (!(kd > 0.0) || !std::isfinite(kd))
        throw std::invalid_argument("swf waves: kd must be positive and finite, got " + std::to_string(kd));
}

void requireHinge(double q)
{
    if (!(q >= 0.0 && q < 1.0))
        throw std::invalid_argument("swf waves: hinge height / depth must be in [0, 1), got " + std::to_string(q));
}

// sech^2(x) = 4 e^{-2x} / (1 + e^{-2x})^2: underflows to 0 instead of overflowing.
double sech2(double x)
{
    const double e = std::exp(-2.0 * x);
    return 4.0 * e / ((1.0 + e) * (1.0 + e));
}

} // namespace

// Divide numerator and denominator of physics.md eq. 20 by cosh^2(x), x = kd,
// m = k(d - l) = x (1 - q):
//   H/S = 2 tanh x [m tanh x + r] / ( m [tanh x + x sech^2 x] ),
//   r = cosh(qx)/cosh(x) - 1 = -2 sinh(a) sinh(b) / cosh(x),  a = (1+q)x/2, b = (1-q)x/2
//     = -expm1(-2a) expm1(-2b) / (1 + e^{-2x}).
// The product form of r has no cancellation at small x (cosh qx - cosh x would
// lose all digits) and no overflow at large x.
double flapTransferFunction(double kd, double hingeFraction)
{
    requireKd(kd);
    requireHinge(hingeFraction);
    const double x = kd;
    const double q = hingeFraction;
    const double m = x * (1.0 - q);
    const double t = std::tanh(x);
    const double a = 0.5 * (1.0 + q) * x;
    const double b = 0.5 * (1.0 - q) * x;
    const double r = -std::expm1(-2.0 * a) * std::expm1(-2.0 * b) / (1.0 + std::exp(-2.0 * x));
    return 2.0 * t * (m * t + r) / (m * (t + x * sech2(x)));
}

// tanh -> 1, sech^2 -> 0, r -> -1 in the form above.
double flapTransferDeepWater(double kd, double hingeFraction)
{
    requireKd(kd);
    requireHinge(hingeFraction);
    return 2.0 * (1.0 - 1.0 / (kd * (1.0 - hingeFraction)));
}

// 2 (cosh 2x - 1) / (sinh 2x + 2x) = 4 sinh^2 x / (2 sinh x cosh x + 2x); divide by cosh^2 x.
double pistonTransferFunction(double kd)
{
    requireKd(kd);
    const double t = std::tanh(kd);
    return 2.0 * t * t / (t + kd * sech2(kd));
}

FlapAmplitude flapAmplitude(double waveHeight, double k, double depth, double hingeHeight,
                            StrokeConvention convention)
{
    if (!(waveHeight > 0.0) || !(k > 0.0) || !(depth > 0.0))
        throw std::invalid_argument("swf waves: flapAmplitude needs H > 0, k > 0 and d > 0");
    if (!(hingeHeight >= 0.0 && hingeHeight < depth))
        throw std::invalid_argument("swf waves: hinge height must be in [0, d), got " + std::to_string(hingeHeight));

    FlapAmplitude result{};
    result.transfer = flapTransferFunction(k * depth, hingeHeight / depth);
    result.stroke = waveHeight / result.transfer;
    result.surfaceExcursion = convention == StrokeConvention::linearTheory ? 0.5 * result.stroke : result.stroke;
    // The flap pivots about the hinge: the arm to the still-water level is d - l.
    result.theta0 = std::atan(result.surfaceExcursion / (depth - hingeHeight));
    return result;
}

} // namespace swf
