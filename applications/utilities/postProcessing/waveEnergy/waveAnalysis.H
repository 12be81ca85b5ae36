#pragma once
// The analysis steps of waveEnergy, each a function of plain data so the tests can
// call them directly: the analysis window, one gauge's harmonics and zero-crossing
// waves, the decay along the tank, the two-gauge reflection, and the paper's Table 1.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "elevationTable.H"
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
    ZeroCrossingStatistics waves;   // zero up-crossing waves, of the table's own samples in [t0, t1)
    double measuredHeight() const { return waves.meanHeight; }
    double measuredAmplitude() const { return 0.5 * waves.meanHeight; }
};

// Gauge g of the table over [t0, t1]: resampled to the table's median step, trimmed to
// whole periods of `period` (trimToWholePeriods), then dominantFrequency, 3 harmonics and
// zero up-crossings. FatalError (with the numbers) when the record does not cover
// minimumPeriods whole periods from t0, when a NaN lies in the window (time and line named), or when
// fewer than two up-crossings leave no complete wave.
GaugeResult analyseGauge(const ElevationTable& table, std::size_t g, double t0, double t1, double period);

// "covers t = a .. b s (N samples, P periods)", for messages.
std::string describeRecord(const ElevationTable& table, double period);

// -- Along the tank ----------------------------------------------------------------

struct DecayRow
{
    std::size_t gauge = 0;
    double x = 0;
    std::optional<double> height;     // zero-crossing mean H [m]
    std::optional<double> ratio;      // H / H of the gauge nearest the wavemaker
    double t0 = 0, t1 = 0;
    std::size_t waves = 0;
    std::string note;                 // why a value is missing, or which window was used
};

// Every gauge, sorted by x, each over its own automatic window when that is valid,
// otherwise (and always when the window was given) over `fallback`.
std::vector<DecayRow> decayAlongTank(const ElevationTable& table, const WaveTank& tank, double reflectorDistance,
                                     double marginPeriods, const WindowChoice& fallback);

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
    std::optional<double> particleEnergy;     // eq. 22, averaged over the window's time folders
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
