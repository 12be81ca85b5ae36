#pragma once
// What waveEnergy needs to know about the tank, from the case's constant/ folder:
//   constant/waveProperties   wavemaker { type flap | piston; waterDepth; waveHeight;
//                                         wavePeriod | waveLength; hinge; strokeConvention;
//                                         ramp { type; duration; } }
//                             (the format of flapWavemaker.H; other keywords are ignored here)
//   constant/transportProperties  rho0
//   constant/g                    value (gx 0 gz)
// and the linear theory of the target wave (waves library: dispersion, group celerity,
// flap transfer function).

#include <filesystem>
#include <string>

#include "wavemakerTransfer.H"

namespace swf {

struct WaveTank
{
    double rho = 1000, g = 9.81;
    double depth = 0;           // d [m]; the still-water level is z = d
    double waveHeight = 0;      // target H [m]
    double period = 0;          // T [s]
    double wavelength = 0;      // lambda [m]
    double k = 0;               // 2 pi / lambda
    double frequency = 0;       // 1 / T [Hz]
    double groupCelerity = 0;   // c_g [m/s]
    double hingeHeight = 0;     // l [m] above the bottom
    StrokeConvention convention = StrokeConvention::linearTheory;
    std::string rampType = "tanh";
    double rampDuration = 0;    // [s] (0 for type none)
    std::string paddle = "flap";   // wavemaker type: flap or piston
    FlapAmplitude flap{};       // the flap's stroke for the target H (paddle flap)
    double pistonTransfer = 0;  // H/S of a piston (Biesel), paddle piston
    double pistonStroke = 0;    // its full stroke S [m]
};

// Throws FatalError naming the file and keyword when something is missing or wrong.
WaveTank readWaveTank(const std::filesystem::path& caseDir);

// rho0 of constant/transportProperties and |g| of constant/g, checked (both analyses' start).
void readDensityAndGravity(const std::filesystem::path& caseDir, double& rho, double& g);

} // namespace swf
