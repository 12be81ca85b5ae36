#pragma once
// waveEnergy for irregular records (-irregular, -targetSpectrum FILE, or a
// postProcessing/*/targetSpectrum.dat in the case):
//
//   1. the tank: rho0 (transportProperties), g, and the depth from the first waterDepth in
//      constant/waveProperties (top level or one sub-dictionary down);
//   2. the target spectrum, when there is one (format below), and its peak f_p;
//   3. for every gauge, the window [x_g / c_g(f_p) + margin T_p, end of the record]
//      (c_g at the peak frequency: the bulk of the energy has arrived), or -window;
//   4. the Welch variance spectrum (waveSpectrum.H: Hann, 50 % overlap, 8 segments by
//      default but none longer than 10 T_p; -segments N: exactly N) and Hm0, Tp (the bin, and the parabolic refinement beside it), Tm01, Tm02
//      over the band [lo f_p, hi f_p] (-band, default 0.5 .. 4.5); the zero-crossing
//      waves (band-passed to the same multiples of f_p with a hysteresis, as the regular
//      analysis): H1/3, Hmax, Tz;
//   5. with three or more gauges, the incident and reflected spectra and K_r by Mansard &
//      Funke (reflection.H) on the three gauges of -reflectionGauges, or the three whose
//      separation is best conditioned from 0.7 to 2 f_p;
//   6. postProcessing/waveEnergy/<time>/: irregular.{md,csv} (primary gauge: target
//      against measured), spectrum.dat (f, S, S_target), gauges.dat (every gauge),
//      reflectionSpectrum.dat, elevation.csv, plotInfo.csv and, by plotWaves.py,
//      spectrum.png (target and measured spectra) and elevation.png.
//
// Target spectrum file (what a wave model writes for the analysis):
//
//   # any comment lines, starting with '#'
//   # f [Hz]   S [m^2/Hz]
//   0.30  0.0
//   0.31  1.2e-7
//   ...
//
// two numbers per line, f >= 0 strictly increasing, S >= 0, at least two lines; blank
// lines and '#' comments anywhere; a trailing '#' comment after the numbers is allowed.
// Anything else is a FatalError naming the file and line. Between the points S is
// linear; outside them it is 0.

#include <filesystem>
#include <string>
#include <vector>

#include "argList.H"
#include "elevationTable.H"
#include "optionChecks.H"
#include "reflection.H"
#include "waveSpectrum.H"
#include "zeroCrossing.H"

namespace swf {

struct TargetSpectrum
{
    std::string source;
    std::vector<double> f, S;
};

TargetSpectrum readTargetSpectrum(const std::filesystem::path& file);
TargetSpectrum readTargetSpectrum(std::istream& is, const std::string& sourceName);

struct IrregularTank
{
    double rho = 1000, g = 9.81, depth = 0;
    std::string depthSource;   // file and keyword the depth came from
};
IrregularTank readIrregularTank(const std::filesystem::path& caseDir);

struct IrregularSettings
{
    std::size_t segments = 8;
    double overlap = 0.5;
    // Segments no longer than this many peak periods (0: no limit), so that a long record
    // averages more segments (a smoother, steadier spectrum, df >= f_p / 10) instead of
    // resolving bins finer than its statistics can tell apart.
    double maxSegmentPeriods = 10;
    double bandLow = 0.5, bandHigh = 4.5;   // multiples of f_p
    ZeroCrossingChoice crossings;
};

struct IrregularGauge
{
    std::size_t gauge = 0;
    double x = 0;
    double t0 = 0, t1 = 0, dt = 0;
    std::vector<double> eta;              // uniform samples in [t0, t1]
    VarianceSpectrum spectrum;
    SpectralParameters parameters;        // over [bandLow fp, bandHigh fp]
    ZeroCrossingStatistics waves;
};

// Gauge g over [t0, t1] (clipped to the record), band around fp. FatalError (source, line,
// time) for a NaN inside, or a window too short for the Welch segments.
IrregularGauge analyseIrregularGauge(const ElevationTable& table, std::size_t g, double t0, double t1, double fp,
                                     const IrregularSettings& settings);

// Mansard-Funke conditioning 1 - |sum e^{2ikx'}|^2/9, worst over [fa, fb] (50 points).
double worstConditioning(const std::vector<double>& x, double fa, double fb, double depth, double g);

// The whole irregular analysis and its output; returns the exit status.
int runIrregular(const ArgList& args, const CheckedOptions& options, const std::filesystem::path& caseDir);

// /usr/bin/python3 plotWaves.py outDir, when python3 and matplotlib are there; the PNGs
// of `names` that exist afterwards. Warnings (not errors) to stdout otherwise.
std::vector<std::filesystem::path> runPlotScript(const std::filesystem::path& outDir, const std::vector<std::string>& names);

} // namespace swf
