#pragma once
// The analysis steps of waveEnergy, each a function of plain data so the tests can
// call them directly: the analysis window, one gauge's harmonics and zero-crossing
// waves, the decay along the tank, the two-gauge reflection, and the paper's Table 1.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "elevationTable.H"
#include "particleEnergy.H"
#include "reflection.H"
#include "spectrum.H"
#include "waveTank.H"
#include "zeroCrossing.H"

namespace swf {

// -- Analysis window --------------------------------------------------------------

// Fewest whole periods an analysis needs (two zero up-crossings make one complete wave,
// and a period-trimmed record of one period may hold only one).
inline constexpr int minimumPeriods = 2;

struct WindowChoice
{
    double t0 = 0, t1 = 0;
    bool automatic = true;
    bool valid = false;
    std::string reason;
};

// Automatic (swf::analysisWindow: after the ramp, the travel x_g/c_g and `marginPeriods`,
// before the beach reflection returns, clipped to tEnd) unless `given` holds (t0, t1).
WindowChoice chooseWindow(const WaveTank& tank, double xGauge, double reflectorDistance, double marginPeriods,
                          double tEnd, const std::optional<std::pair<double, double>>& given);

// -- One gauge ---------------------------------------------------------------------

// How the zero-crossing waves are counted (zeroCrossing.H, robustZeroUpCrossing): the
// record band-passed to [lowFactor f, highFactor f] around the fundamental f (the first
// four harmonics with the defaults), and a hysteresis of `hysteresis` x its standard
// deviation, so that noise neither splits a wave nor lifts its crests. filter = false:
// every up-crossing of the record as written (no band-pass, no hysteresis).
struct ZeroCrossingChoice
{
    bool filter = true;
    double lowFactor = 0.5, highFactor = 4.5;
    double hysteresis = 0.1;
    std::string describe(const std::string& reference = "f1") const;   // "band-pass 0.5 .. 4.5 f1, ..."
};

struct GaugeResult
{
    std::size_t gauge = 0;
    double x = 0;
    double t0 = 0, t1 = 0;       // the whole-period span analysed (t1 = t0 + periods T)
    int periods = 0;
    double dt = 0;               // uniform step of the resampled series
    std::vector<double> t, eta;  // the analysed samples (uniform)
    SpectralPeak dominant;       // dominantFrequency
    HarmonicAmplitudes harmonics;   // harmonics 1..3, joint fit at the refined f1
    ZeroCrossingStatistics waves;   // zero up-crossing waves in [t0, t1), counted as ZeroCrossingChoice says
    ZeroCrossingStatistics rawWaves;   // every up-crossing of the table's own samples there (for comparison)
    double measuredHeight() const { return waves.meanHeight; }
    double measuredAmplitude() const { return 0.5 * waves.meanHeight; }
};

// Gauge g of the table over [t0, t1]: resampled to the table's median step, trimmed to
// whole periods of `period` (trimToWholePeriods), then dominantFrequency, 3 harmonics and
// zero up-crossings. For the crossings the record from two periods before to two after
// the window (where finite) is resampled by cubics (resampleUniformCubic) and band-passed
// around the fitted fundamental. FatalError (with the numbers) when the record does not
// cover minimumPeriods whole periods from t0, when a NaN lies in the window (time and line
// named), or when fewer than two up-crossings leave no complete wave.
GaugeResult analyseGauge(const ElevationTable& table, std::size_t g, double t0, double t1, double period,
                         const ZeroCrossingChoice& crossings = {});

// postProcessing/gauges/<latest>/surfaceElevation.dat (the tutorial's waveGauges object is
// called gauges); FatalError when there is none.
std::filesystem::path defaultTable(const std::filesystem::path& caseDir);

// "covers t = a .. b s (N samples, P periods)", for messages.
std::string describeRecord(const ElevationTable& table, double period);

// -- Along the tank ----------------------------------------------------------------

// Which window a gauge's row used: its own automatic one (the rule of the primary gauge),
// the one given with -window (every gauge), or the primary gauge's (its own was too short).
enum class GaugeWindow { own, given, primary };
const char* toString(GaugeWindow w);

struct DecayRow
{
    std::size_t gauge = 0;
    double x = 0;
    std::optional<double> height;     // zero-crossing mean H [m]
    std::optional<double> ratio;      // H / H of the gauge nearest the wavemaker
    std::optional<double> firstHarmonic;   // a1 of the harmonic fit [m]
    std::optional<double> significantHeight, maxHeight;   // H1/3, Hmax of the zero-crossing waves
    double t0 = 0, t1 = 0;
    int periods = 0;
    std::size_t waves = 0;
    GaugeWindow window = GaugeWindow::own;
    std::string note;                 // why a value is missing, or which window was used
};

// Every gauge, sorted by x, each over its own automatic window when that is valid,
// otherwise (and always when the window was given) over `fallback`.
std::vector<DecayRow> decayAlongTank(const ElevationTable& table, const WaveTank& tank, double reflectorDistance,
                                     double marginPeriods, const WindowChoice& fallback,
                                     const ZeroCrossingChoice& crossings = {});

// The decay of H along the tank: the least-squares fit ln H = ln H0 - alpha x over the
// rows whose window follows the one rule (own automatic windows, or all given), so that
// no gauge is measured on another gauge's times. perWavelength = 1 - exp(-alpha lambda):
// the fraction of H lost per wavelength (negative: growth).
struct DecayFit
{
    bool ok = false;
    std::vector<std::size_t> gauges;  // the rows' gauges used (0-based)
    double alpha = 0;                 // [1/m]
    double perWavelength = 0;
    std::string note;                 // why there is no fit
};
DecayFit fitDecay(const std::vector<DecayRow>& rows, double wavelength);

// postProcessing/waveEnergy/<time>/gauges.dat: one row per gauge (sorted by x), '#'
// header naming the columns; a missing value is written as '-'; the fit in a last
// '# decayPerWavelength' comment line.
void writeGaugesDat(std::ostream& os, const std::vector<DecayRow>& rows, const DecayFit& fit, const WaveTank& tank);

// -- Reflection ----------------------------------------------------------------------

// The gauges nearest 2 lambda and 2.25 lambda (distinct); nullopt with fewer than 2 gauges.
std::optional<std::pair<std::size_t, std::size_t>> reflectionGauges(const std::vector<double>& x, double wavelength);

struct ReflectionResult
{
    bool ok = false;
    std::size_t g1 = 0, g2 = 0;
    double t0 = 0, t1 = 0;
    ReflectionAnalysis analysis;
    std::string note;        // why it was skipped, or the library's warning
};

// Goda & Suzuki on gauges g1, g2 over [t0, t1] (trimmed to whole periods), at frequency f
// with k from the finite-depth dispersion relation at that f.
ReflectionResult reflectionFromTable(const ElevationTable& table, std::size_t g1, std::size_t g2, double t0, double t1,
                                     double period, double frequency, const WaveTank& tank);

// -- Energy --------------------------------------------------------------------------

// Eq. 22 over the window with a potential-energy reference that the settling of the
// particle column cannot spoil. As written, eq. 22 takes m g (z - z0) from each particle's
// initial height z0; the column settles by a fraction of dx under its own weight before
// the wave arrives, which shifts sum m g (z - z0) / lambda by rho g d dz (2.45 J/m^2 for
// dz = 1 mm at d = 0.25 m, three times the wave's energy). The wave's potential energy is
// instead taken from the surface at the gauge, E_p = rho g <(eta - <eta>)^2> / 2 over the
// window (the time mean equals the mean over a wavelength for a progressive wave, and the
// record's own mean is the settled still-water level), and added to the kinetic part of
// eq. 22 from the particles, which settling does not touch:
//   E = <(1/lambda) sum 1/2 m |v|^2>_frames + rho g <(eta - <eta>)^2> / 2.
// (A particle's time-mean height is no reference: the potential energy of a wave lies in
// the second-order mean rise of the particles, which such a reference removes.)
struct WindowEnergy
{
    std::size_t frames = 0;
    double kinetic = 0;                // mean over the frames [J/m^2]
    double potentialGauge = 0;         // rho g <(eta - <eta>)^2> / 2 [J/m^2]
    double potentialInitialHeight = 0; // mean of eq. 22's m g (z - z0) term, for the log
    double total() const { return kinetic + potentialGauge; }
    double totalInitialHeight() const { return kinetic + potentialInitialHeight; }
};
WindowEnergy windowEnergy(const std::vector<ParticleEnergy>& frames, std::span<const double> eta, double rho, double g);

// -- Table 1 -------------------------------------------------------------------------

struct TableRow
{
    std::string key;         // CSV quantity
    std::string label;       // Markdown label
    std::optional<double> theory, sph;
    std::optional<double> errorPercent() const;   // 100 (sph - theory)/theory
};

struct Table1Input
{
    WaveTank tank;
    double measuredFrequency = 0;
    double measuredHeight = 0;                // zero-crossing mean H
    double measuredSecondHarmonic = 0;        // a2 of the harmonic fit
    std::optional<double> particleEnergy;     // WindowEnergy::total() (eq. 22, potential from the gauge)
    std::optional<double> particleKinetic;    // its kinetic part alone, averaged the same way
};

std::vector<TableRow> makeTable1(const Table1Input& in);
void writeTable1Markdown(std::ostream& os, const std::vector<TableRow>& rows);
void writeTable1Csv(std::ostream& os, const std::vector<TableRow>& rows);
void writeDecayCsv(std::ostream& os, const std::vector<DecayRow>& rows);

// The name of postProcessing/waveEnergy/<time>/: the input's parent folder when its name
// is a number (postProcessing/gauges/0/surfaceElevation.dat -> "0"), else timeName(firstTime).
std::string tableTimeName(const std::string& input, double firstTime);

// Number formatting that never prints NaN: "-" for a missing or non-finite value.
std::string formatValue(const std::optional<double>& v, int digits = 6);

} // namespace swf
