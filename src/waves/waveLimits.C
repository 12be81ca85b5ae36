#include "waveLimits.H"

#include "dispersion.H"
#include "stokes.H"

#include <cmath>
#include <numbers>
#include <cstdio>
#include <stdexcept>

namespace swf {

using std::numbers::pi;

namespace {

template<class... Args>
std::string format(const char* fmt, Args... args)
{
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, fmt, args...);
    return buffer;
}

} // namespace

double micheSteepnessLimit(double kd, double coefficient)
{
    if (!(kd > 0.0)) throw std::invalid_argument("swf waves: Miche limit needs kd > 0");
    return coefficient * std::tanh(kd);
}

double micheHeightLimit(double k, double depth, double coefficient)
{
    if (!(k > 0.0) || !(depth > 0.0)) throw std::invalid_argument("swf waves: Miche limit needs k > 0, d > 0");
    return micheSteepnessLimit(k * depth, coefficient) * 2.0 * pi / k;
}

double ursellNumber(double waveHeight, double wavelength, double depth)
{
    if (!(depth > 0.0)) throw std::invalid_argument("swf waves: Ursell number needs d > 0");
    return waveHeight * wavelength * wavelength / (depth * depth * depth);
}

WaveRegime classifyWave(double waveHeight, double wavelength, double depth, const WaveLimitThresholds& th)
{
    if (!(waveHeight > 0.0) || !(wavelength > 0.0) || !(depth > 0.0))
        throw std::invalid_argument("swf waves: classifyWave needs H > 0, lambda > 0, d > 0");

    WaveRegime r;
    r.waveHeight = waveHeight;
    r.wavelength = wavelength;
    r.depth = depth;
    const double k = 2.0 * pi / wavelength;
    r.kd = k * depth;
    r.steepness = waveHeight / wavelength;
    r.micheLimit = micheSteepnessLimit(r.kd, th.micheCoefficient);
    r.micheFraction = r.steepness / r.micheLimit;
    r.relativeHeight = waveHeight / depth;
    r.depthBreakingFraction = r.relativeHeight / th.depthBreakingRatio;
    r.ursell = ursellNumber(waveHeight, wavelength, depth);
    const double a = 0.5 * waveHeight;
    r.secondHarmonicRatio = stokesSecondHarmonicAmplitude(a, k, depth) / a;

    const double dOverL = depth / wavelength;
    r.deepWater = dOverL > th.deepWaterDepthRatio;
    r.shallowWater = dOverL < th.shallowWaterDepthRatio;

    r.breaking = r.micheFraction >= 1.0 || r.depthBreakingFraction >= 1.0;
    r.nearBreaking = !r.breaking && (r.micheFraction >= th.nearBreakingFraction
                                     || r.depthBreakingFraction >= th.nearBreakingFraction);
    const bool ursellOk = r.ursell < th.ursellStokesMax;
    r.stokes2Valid = !r.breaking && ursellOk && r.secondHarmonicRatio < th.stokes2SecondHarmonicMax;
    r.linearValid = r.stokes2Valid && r.secondHarmonicRatio < th.linearSecondHarmonicMax;

    if (r.breaking)            r.theory = "breaking";
    else if (!ursellOk)        r.theory = "cnoidal";
    else if (r.linearValid)    r.theory = "linear (Airy)";
    else if (r.stokes2Valid && !r.nearBreaking) r.theory = "Stokes 2nd order";
    else                       r.theory = "higher-order Stokes / stream function";

    // Warnings: the most severe first; each says the number, the limit, and the consequence.
    const double pctMiche = 100.0 * r.micheFraction;
    if (r.micheFraction >= 1.0) {
        r.warnings.push_back(format("steepness H/λ = %.3g is %.0f %% of the Miche limit %.3g: the wave breaks",
                                    r.steepness, pctMiche, r.micheLimit));
    } else if (r.micheFraction >= th.nearBreakingFraction) {
        r.warnings.push_back(format("steepness H/λ = %.2g is %.0f %% of the Miche limit: outside linear theory",
                                    r.steepness, pctMiche));
    }
    if (r.depthBreakingFraction >= 1.0) {
        r.warnings.push_back(format("relative height H/d = %.3g exceeds the depth-breaking limit %.2f: the wave breaks",
                                    r.relativeHeight, th.depthBreakingRatio));
    } else if (r.depthBreakingFraction >= th.nearBreakingFraction) {
        r.warnings.push_back(format("relative height H/d = %.3g is %.0f %% of the depth-breaking limit %.2f",
                                    r.relativeHeight, 100.0 * r.depthBreakingFraction, th.depthBreakingRatio));
    }
    if (!ursellOk) {
        r.warnings.push_back(format("Ursell number U = Hλ²/d³ = %.3g exceeds %.3g: Stokes expansions fail, use cnoidal theory",
                                    r.ursell, th.ursellStokesMax));
    }
    if (!r.breaking && ursellOk && !r.linearValid) {
        r.warnings.push_back(format("second harmonic a2/a = %.0f %% (steepness H/λ = %.3g, %.0f %% of the Miche limit): "
                                    "outside linear theory, %s",
                                    100.0 * r.secondHarmonicRatio, r.steepness, pctMiche,
                                    r.stokes2Valid ? "second-order Stokes needed" : "beyond second-order Stokes"));
    }
    return r;
}

} // namespace swf
