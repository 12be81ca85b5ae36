#pragma once
// Breaking limits, the Ursell number, and a regime check that says in words
// whether a regular wave is inside the theory used to generate and judge it.

#include <string>
#include <vector>

namespace swf {

// Miche (1944) breaking limit: H_max / lambda = 0.142 tanh(kd)
// (deep water: 0.142 ~ 1/7, Michell 1893).
double micheSteepnessLimit(double kd, double coefficient = 0.142);

// H_max = 0.142 tanh(kd) lambda, with lambda = 2 pi / k.
double micheHeightLimit(double k, double depth, double coefficient = 0.142);

// Ursell number U = H lambda^2 / d^3 (Ursell 1953). In shallow water the
// Stokes ratio a2/a = 3 U / (32 pi^2) (Dingemans 1997, §2.8.1).
double ursellNumber(double waveHeight, double wavelength, double depth);

// Thresholds of classifyWave(). Defaults and where they come from:
struct WaveLimitThresholds
{
    // Miche (1944): H/lambda <= 0.142 tanh kd.
    double micheCoefficient = 0.142;
    // McCowan (1894) solitary-wave limit H/d = 0.78, the usual depth-breaking index.
    double depthBreakingRatio = 0.78;
    // "Near breaking" above this fraction of either limit: Stokes expansions
    // converge poorly there and Le Mehaute's (1976) diagram puts such waves in
    // the high-order Stokes / stream-function band. Project choice.
    double nearBreakingFraction = 0.9;
    // Linear theory "valid" while the Stokes second harmonic a2/a stays below
    // 5 % (a 5 % error in crest/trough elevation). In deep water a2/a = ka/2, so
    // this means H/lambda < 0.032, i.e. the lowest band (Airy) of Le Mehaute's
    // (1976) diagram, well below 1/4 of the Miche limit. Project choice.
    double linearSecondHarmonicMax = 0.05;
    // Second-order Stokes valid while a2/a < 1/4: beyond it the second-order
    // profile grows a secondary crest in the trough (Dean & Dalrymple 1991,
    // ch. 11). In shallow water this is exactly U < 8 pi^2 / 3 ~ 26.3.
    double stokes2SecondHarmonicMax = 0.25;
    // Ursell number limit of Stokes theory (~26, see above): beyond it cnoidal
    // theory applies (Le Mehaute 1976; Hedges 1995 uses U ~ 26 too).
    double ursellStokesMax = 26.0;
    // Depth classes (Dean & Dalrymple 1991, ch. 3): deep d/lambda > 1/2, shallow d/lambda < 1/20.
    double deepWaterDepthRatio = 0.5;
    double shallowWaterDepthRatio = 0.05;
};

struct WaveRegime
{
    // Inputs and derived numbers
    double waveHeight = 0, wavelength = 0, depth = 0;
    double kd = 0;
    double steepness = 0;              // H / lambda
    double micheLimit = 0;             // H_max / lambda (Miche)
    double micheFraction = 0;          // (H/lambda) / Miche limit
    double relativeHeight = 0;         // H / d
    double depthBreakingFraction = 0;  // (H/d) / 0.78
    double ursell = 0;                 // H lambda^2 / d^3
    double secondHarmonicRatio = 0;    // a2 / a of second-order Stokes theory, a = H/2

    // Flags
    bool deepWater = false;
    bool shallowWater = false;
    bool breaking = false;        // beyond Miche or H/d limit
    bool nearBreaking = false;    // above nearBreakingFraction of a limit (and not breaking)
    bool linearValid = false;     // a2/a small and U below the Stokes limit
    bool stokes2Valid = false;    // a2/a < 1/4 and U below the Stokes limit

    std::string theory;                 // "linear (Airy)", "Stokes 2nd order", "higher-order Stokes / stream function", "cnoidal", "breaking"
    std::vector<std::string> warnings;  // one sentence per problem, numbers included
};

// Classifies a regular wave of height H and wavelength lambda in depth d.
// Example warning: "steepness H/λ = 0.13 is 92 % of the Miche limit: outside linear theory".
WaveRegime classifyWave(double waveHeight, double wavelength, double depth,
                        const WaveLimitThresholds& thresholds = {});

} // namespace swf
