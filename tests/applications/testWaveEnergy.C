// waveEnergy: the table reader, the analysis steps, and the application on synthetic
// elevation tables of known frequency, amplitude, harmonics and reflection.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <map>
#include <random>
#include <sstream>

#include <unistd.h>

#include "applicationTestTools.H"
#include "dispersion.H"
#include "elevationTable.H"
#include "irregularAnalysis.H"
#include "error.H"
#include "stokes.H"
#include "waveAnalysis.H"
#include "waveTank.H"

using namespace swf;
using namespace swf::test;

namespace {

constexpr double lambda = 0.25, depth = 0.25, H = 0.025;

const WaveTank& tank()
{
    static const WaveTank w = [] {
        // Each test is a process of its own (ctest -j runs several): one folder each.
        const fs::path dir = freshCase("waveTankProperties-" + std::to_string(::getpid()));
        writeTankFiles(dir, depth, H, lambda);
        WaveTank t = readWaveTank(dir);
        fs::remove_all(dir);
        return t;
    }();
    return w;
}

// Samples every T/50 from 0 to `periods` T, with a small jitter like the solver's
// (it samples at the first step after each sample time).
std::vector<double> sampleTimes(double T, double periods, double jitter = 0.0)
{
    std::vector<double> t;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const double dt = T / 50;
    for (int i = 0; i * dt <= periods * T; ++i) t.push_back(i * dt + jitter * dt * u(rng));
    return t;
}

double ramp(double t, double T) { return std::tanh(3 * t / (2 * T)); }   // tanh, 2 periods, as the flap

// "nan" or "NaN" as a word (not inside "dominant") in a table line (starting with '|')
// of the output; messages may name NaN, results must not be NaN.
bool hasNan(const std::string& text)
{
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
    {
        if (line.empty() || line[0] != '|') continue;
        std::istringstream is(line);
        for (std::string w; is >> w;)
        {
        std::string l;
        for (char c : w)
            if (std::isalpha(static_cast<unsigned char>(c))) l += char(std::tolower(static_cast<unsigned char>(c)));
        if (l == "nan") return true;
        }
    }
    return false;
}

std::string expectFails(const RunResult& r, const std::string& message)
{
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_NE(r.err.find(message), std::string::npos) << "stderr: " << r.err;
    return r.err;
}

} // namespace

// -- Reader ----------------------------------------------------------------------------

TEST(ElevationTable, readsTheWaveGaugesFormat)
{
    std::istringstream is("# Surface elevation eta = z* - 0.25 [m]\n# Gauge 0 (0.5 0 0)\n# Gauge 1 (0.5625 0 0)\n"
                          "# Time  eta0  eta1\n0.1 0.001 -0.002\n0.2 nan 0.003\n\n0.3 1e-3 2E-3\n");
    const ElevationTable T = readElevationTable(is, "t.dat");
    ASSERT_EQ(T.nGauges(), 2u);
    EXPECT_DOUBLE_EQ(T.x[1], 0.5625);
    ASSERT_EQ(T.size(), 3u);
    EXPECT_TRUE(std::isnan(T.eta[0][1]));
    EXPECT_DOUBLE_EQ(T.eta[1][2], 2e-3);
    EXPECT_EQ(T.line[2], 8);
}

TEST(ElevationTable, badRowsNameTheLine)
{
    const std::string head = "# Gauge 0 (0.5 0 0)\n# Gauge 1 (0.6 0 0)\n# Time eta0 eta1\n0.1 0 0\n";
    auto error = [&](const std::string& rows) {
        std::istringstream is(head + rows);
        try { readElevationTable(is, "t.dat"); }
        catch (const FatalError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_NE(error("0.2 0.1\n").find("t.dat:5: 2 values, but the header has 3 columns"), std::string::npos)
        << error("0.2 0.1\n");
    EXPECT_NE(error("0.2 0.1\n").find("a column is missing"), std::string::npos);
    EXPECT_NE(error("0.2 0.1 x7\n").find("t.dat:5: column 3 ('x7', eta1) is not a number"), std::string::npos)
        << error("0.2 0.1 x7\n");
    EXPECT_NE(error("0.1 0 0\n").find("t.dat:5: time 0.1 does not increase"), std::string::npos);
    std::istringstream noHeader("0.1 0 0\n");
    EXPECT_THROW(readElevationTable(noHeader, "n.dat"), FatalError);
}

// -- Analysis steps -----------------------------------------------------------------------

TEST(WaveAnalysis, tankPropertiesFollowTheDispersionRelation)
{
    const WaveTank& w = tank();
    EXPECT_NEAR(w.period, periodFromWavelength(lambda, depth), 1e-12);
    EXPECT_NEAR(w.groupCelerity, groupCelerity(2 * M_PI / lambda, depth), 1e-12);
    EXPECT_NEAR(w.rampDuration, 2 * w.period, 1e-12);
    EXPECT_NEAR(w.flap.transfer, 1.68272, 1e-5);      // physics.md §2 at kd = 2 pi
}

TEST(WaveAnalysis, automaticWindowIsAfterTheRampAndTravelAndBeforeTheReflection)
{
    const WaveTank& w = tank();
    const WindowChoice c = chooseWindow(w, 2 * lambda, 5 * lambda, 2.0, 1e9, std::nullopt);
    EXPECT_TRUE(c.valid);
    EXPECT_NEAR(c.t0, w.rampDuration + 2 * lambda / w.groupCelerity + 2 * w.period, 1e-12);
    EXPECT_NEAR(c.t1, (10 * lambda - 2 * lambda) / w.groupCelerity, 1e-12);
    const WindowChoice clipped = chooseWindow(w, 2 * lambda, 5 * lambda, 2.0, 3 * w.period, std::nullopt);
    EXPECT_FALSE(clipped.valid);
    const WindowChoice given = chooseWindow(w, 2 * lambda, 5 * lambda, 2.0, 1e9, std::make_pair(1.0, 2.0));
    EXPECT_FALSE(given.automatic);
    EXPECT_DOUBLE_EQ(given.t0, 1.0);
}

TEST(WaveAnalysis, sineGivesFrequencyAndAmplitude)
{
    const WaveTank& w = tank();
    const double f = 1.003 * w.frequency, a = 0.0117;
    ElevationTable T;
    T.source = "sine";
    T.x = {0.5};
    T.eta.resize(1);
    for (double t : sampleTimes(w.period, 20, 0.3))
    {
        T.t.push_back(t);
        T.line.push_back(int(T.t.size()));
        T.eta[0].push_back(a * std::sin(2 * M_PI * f * t + 0.4));
    }
    const GaugeResult r = analyseGauge(T, 0, 8 * w.period, 18 * w.period, w.period);
    EXPECT_EQ(r.periods, 9);     // from the first sample after 8 T: 9 whole periods before 18 T
    EXPECT_NEAR(r.harmonics.fundamental / f - 1, 0, 1e-4);
    EXPECT_NEAR(r.harmonics.amplitude[0] / a - 1, 0, 1e-3);
    EXPECT_NEAR(r.measuredAmplitude() / a - 1, 0, 1e-3);
    EXPECT_NEAR(r.waves.meanPeriod * f - 1, 0, 1e-3);
}

TEST(WaveAnalysis, nanInsideTheWindowIsAnErrorOutsideItIsNot)
{
    const WaveTank& w = tank();
    ElevationTable T;
    T.source = "n.dat";
    T.x = {0.5};
    T.eta.resize(1);
    for (double t : sampleTimes(w.period, 12))
    {
        T.t.push_back(t);
        T.line.push_back(int(T.t.size()) + 3);
        T.eta[0].push_back(t < w.period ? NAN : 0.01 * std::cos(2 * M_PI * w.frequency * t));
    }
    EXPECT_NO_THROW(analyseGauge(T, 0, 2 * w.period, 12 * w.period, w.period));
    T.eta[0][300] = NAN;
    try
    {
        analyseGauge(T, 0, 2 * w.period, 12 * w.period, w.period);
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("n.dat:304: gauge 1 (eta0, x = 0.5 m) is NaN at t ="), std::string::npos)
            << e.what();
    }
}

TEST(WaveAnalysis, reflectionGaugesAreThoseNearestTwoAndTwoAndAQuarterWavelengths)
{
    const auto p = reflectionGauges({0.5, 0.5625, 0.25, 0.375, 0.5, 0.625}, lambda);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->first, 0u);
    EXPECT_EQ(p->second, 1u);
    EXPECT_FALSE(reflectionGauges({0.5}, lambda));
}

TEST(WaveAnalysis, tableRowsAndErrors)
{
    Table1Input in;
    in.tank = tank();
    in.measuredFrequency = 1.01 * in.tank.frequency;
    in.measuredHeight = 0.9 * H;
    in.measuredSecondHarmonic = 1e-4;
    const auto rows = makeTable1(in);
    ASSERT_EQ(rows.size(), 8u);
    EXPECT_NEAR(*rows[0].errorPercent(), 1.0, 1e-9);
    EXPECT_NEAR(*rows[2].errorPercent(), -10.0, 1e-9);
    EXPECT_NEAR(*rows[3].theory, 1000 * 9.81 * H * H / 8, 1e-12);
    EXPECT_FALSE(rows[3].sph);                      // no particles: no E_SPH, no error
    EXPECT_FALSE(rows[3].errorPercent());
    std::ostringstream md, csv;
    writeTable1Markdown(md, rows);
    writeTable1Csv(csv, rows);
    EXPECT_EQ(md.str().find("nan"), std::string::npos);
    EXPECT_NE(csv.str().find("energy_J_m2,0.76640625,,\n"), std::string::npos) << csv.str();
}

TEST(WaveAnalysis, tableTimeNameFromTheInputFolder)
{
    EXPECT_EQ(tableTimeName("case/postProcessing/gauges/0/surfaceElevation.dat", 0.008), "0");
    EXPECT_EQ(tableTimeName("case/postProcessing/probeWaves/0.100039/surfaceElevation.dat", 0.1), "0.100039");
    EXPECT_EQ(tableTimeName("-", 0.100039), "0.100039");
    EXPECT_EQ(tableTimeName("elsewhere/table.dat", 0.5), "0.5");
}

// -- The application --------------------------------------------------------------------

namespace {

// A case with a table of eta(g, t) in postProcessing/gauges/0/ (the default input).
template<class F>
// jitter: the solver samples at the first step after each sample time; its step is ~3 % of
// the sample interval in the tutorial, 5 % here.
fs::path tableCase(const std::string& name, const std::vector<double>& x, double periods, F eta, double jitter = 0.05)
{
    const fs::path dir = freshCase(name);
    writeTankFiles(dir, depth, H, lambda);
    writeElevationTable(dir / "postProcessing" / "gauges" / "0" / "surfaceElevation.dat", x, depth,
                        sampleTimes(tank().period, periods, jitter), eta);
    return dir;
}

std::string caseArg(const fs::path& dir) { return "-case '" + dir.string() + "' -noPlots"; }

} // namespace

// A piston tank: the stroke from Biesel's transfer function, no flap stroke, and the
// printed line names the piston (it named a flap for every paddle once).
TEST(WaveEnergyApp, pistonTankTakesBieselsTransferFunction)
{
    const fs::path dir = freshCase("pistonTankProperties-" + std::to_string(::getpid()));
    writeTankFiles(dir, depth, H, lambda);
    std::ifstream in(dir / "constant" / "waveProperties");
    std::string wp((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"type flap;", "type piston;"}, {"body flap;", "body piston;"}})
        wp.replace(wp.find(from), from.size(), to);
    writeText(dir / "constant" / "waveProperties", wp);
    const WaveTank w = readWaveTank(dir);
    const double kd = 2 * M_PI / lambda * depth;
    const double biesel = 2 * (std::cosh(2 * kd) - 1) / (std::sinh(2 * kd) + 2 * kd);
    EXPECT_EQ(w.paddle, "piston");
    EXPECT_NEAR(w.pistonTransfer, biesel, 1e-12);
    EXPECT_NEAR(w.pistonStroke, H / biesel, 1e-12);
    EXPECT_EQ(tank().paddle, "flap");
    EXPECT_GT(tank().flap.stroke, w.pistonStroke);   // a flap moves more at the surface for the same H

    const double T = w.period;
    writeElevationTable(dir / "postProcessing" / "gauges" / "0" / "surfaceElevation.dat", {2 * lambda}, depth,
                        sampleTimes(T, 18), [&](std::size_t, double t) { return 0.012 * std::sin(2 * M_PI * t / T); });
    const RunResult r = runApp("waveEnergy", caseArg(dir), dir);
    EXPECT_NE(r.out.find("    piston: H/S = "), std::string::npos) << r.out << r.err;
    EXPECT_EQ(r.out.find("flap: H/S"), std::string::npos) << r.out;
    fs::remove_all(dir);
}

TEST(WaveEnergyApp, rampedSineRecoversFrequencyAndAmplitude)
{
    const WaveTank& w = tank();
    const double f = 0.996 * w.frequency, a = 0.0121;
    // The automatic window of the gauge at 2 lambda is 8 .. 16 periods; 18 are written.
    const fs::path dir = tableCase("sineCase", {2 * lambda}, 18, [&](std::size_t, double t) {
        return a * ramp(t - 4 * w.period, w.period) * (t > 4 * w.period) * std::cos(2 * M_PI * f * t + 1.1);
    });
    const RunResult r = runApp("waveEnergy", caseArg(dir), dir);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Analysis window"), std::string::npos);
    EXPECT_NE(r.out.find("return of the reflection"), std::string::npos) << r.out;   // the reason is printed
    EXPECT_FALSE(hasNan(r.out)) << r.out;

    const fs::path out = dir / "postProcessing" / "waveEnergy" / "0";
    ASSERT_TRUE(fs::exists(out / "table1.md"));
    auto rows = readTable1(out / "table1.csv");
    ASSERT_EQ(rows.size(), 8u);
    EXPECT_NEAR(number(rows["frequency_Hz"][1]) / f - 1, 0, 1e-3);
    EXPECT_NEAR(number(rows["frequency_Hz"][0]), w.frequency, 1e-9);
    EXPECT_NEAR(number(rows["frequency_Hz"][2]), 100 * (number(rows["frequency_Hz"][1]) / w.frequency - 1), 1e-6);
    EXPECT_NEAR(number(rows["amplitude_m"][1]) / a - 1, 0, 1e-3);
    EXPECT_NEAR(number(rows["waveHeight_m"][1]) / (2 * a) - 1, 0, 1e-3);
    EXPECT_NEAR(number(rows["energy_J_m2"][0]), 1000 * 9.81 * H * H / 8, 1e-9);
    EXPECT_TRUE(rows["energy_J_m2"][1].empty());     // no time folders: skipped, not NaN
    EXPECT_NE(r.out.find("fewer than 2 time folders in the window: energy skipped"), std::string::npos);
    EXPECT_NEAR(number(rows["energyMeasuredH_J_m2"][0]) / (1000 * 9.81 * 4 * a * a / 8) - 1, 0, 2e-3);
    EXPECT_NEAR(number(rows["energyKinetic_J_m2"][0]), 1000 * 9.81 * H * H / 8, 1e-9);
    EXPECT_TRUE(rows["energyKinetic_J_m2"][1].empty());
    EXPECT_NEAR(number(rows["energyKineticMeasuredH_J_m2"][0]) / (1000 * 9.81 * 4 * a * a / 8) - 1, 0, 2e-3);
    EXPECT_TRUE(rows["energyKineticMeasuredH_J_m2"][1].empty());
    EXPECT_TRUE(fs::exists(out / "decay.csv"));
}

// The measured steepness against Miche's limit (0.142 tanh kd = 0.142 here, H_max = 0.0355 m)
// is one plain line under Table 1: below it for H = 0.0242 m, above it for H = 0.04 m.
TEST(WaveEnergyApp, micheVerdictSaysPlainlyWhetherTheMeasuredWavesAreTooSteep)
{
    const WaveTank& w = tank();
    for (const double a : {0.0121, 0.02})
    {
        const fs::path dir = tableCase(a < 0.015 ? "micheBelow" : "micheAbove", {2 * lambda}, 18,
                                       [&](std::size_t, double t) {
            return a * ramp(t - 4 * w.period, w.period) * (t > 4 * w.period) * std::cos(2 * M_PI * w.frequency * t);
        });
        const RunResult r = runApp("waveEnergy", caseArg(dir), dir);
        ASSERT_EQ(r.status, 0) << r.out << r.err;
        const std::string verdict = a < 0.015 ? "of the Miche limit 0.142: below the limit (not breaking by steepness)"
                                              : "of the Miche limit 0.142: ABOVE the limit, the measured waves are too steep";
        EXPECT_NE(r.out.find("\nMiche: measured H/lambda = "), std::string::npos) << r.out;
        EXPECT_NE(r.out.find(verdict), std::string::npos) << r.out;
    }
}

TEST(WaveEnergyApp, harmonicsAndNoise)
{
    const WaveTank& w = tank();
    const double f = w.frequency, a1 = 0.012, a2 = 0.0011, a3 = 0.0003;
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0, 0.05 * a1);
    const fs::path dir = tableCase("harmonicsCase", {2 * lambda}, 18, [&](std::size_t, double t) {
        const double th = 2 * M_PI * f * t;
        return ramp(t, w.period) * (a1 * std::cos(th) + a2 * std::cos(2 * th + 0.3) + a3 * std::cos(3 * th - 1)) +
               noise(rng);
    });
    const RunResult r = runApp("waveEnergy", caseArg(dir), dir);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    auto rows = readTable1(dir / "postProcessing" / "waveEnergy" / "0" / "table1.csv");
    EXPECT_NEAR(number(rows["frequency_Hz"][1]) / f - 1, 0, 1e-3);
    EXPECT_NEAR(number(rows["secondHarmonic_m"][1]) / a2 - 1, 0, 0.05);
    // Theory column: Stokes a2 from the measured amplitude.
    const double am = number(rows["amplitude_m"][1]);
    EXPECT_NEAR(number(rows["secondHarmonic_m"][0]), stokesSecondHarmonicAmplitude(am, 2 * M_PI / lambda, depth), 1e-12);
    EXPECT_NE(r.out.find("a3 = "), std::string::npos);
}

TEST(WaveEnergyApp, reflectionCoefficientOfSyntheticIncidentAndReflectedWaves)
{
    const WaveTank& w = tank();
    const double f = w.frequency, k = waveNumber(2 * M_PI * f, depth), aI = 0.0100, Kr = 0.27;
    const std::vector<double> x = {2 * lambda, 2.25 * lambda, 1 * lambda, 3 * lambda};
    const fs::path dir = tableCase("reflectionCase", x, 14, [&](std::size_t g, double t) {
        const double th = 2 * M_PI * f * t, dxg = x[g] - x[0];
        return aI * std::cos(th - k * dxg) + Kr * aI * std::cos(th + k * dxg + 0.8);
    });
    const RunResult r = runApp("waveEnergy", caseArg(dir) + " -window '2 5'", dir);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const std::string csv = readText(dir / "postProcessing" / "waveEnergy" / "0" / "reflection.csv");
    std::istringstream is(csv.substr(csv.find('\n') + 1));
    std::vector<double> v;
    for (std::string cell; std::getline(is, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 9u) << csv;
    EXPECT_EQ(v[0], 1);
    EXPECT_EQ(v[1], 2);
    EXPECT_NEAR(v[6] / aI - 1, 0, 1e-3);
    EXPECT_NEAR(v[8], Kr, 1e-3);
    EXPECT_NE(r.out.find("K_r = 0.27"), std::string::npos) << r.out;

    // Decay: the four gauges sorted by x, ratios to the one nearest the flap.
    const std::string decay = readText(dir / "postProcessing" / "waveEnergy" / "0" / "decay.csv");
    EXPECT_EQ(decay.find("gauge,x,H,HoverFirst,t0,t1,waves,note\n3,0.25,"), 0u) << decay;
}

TEST(WaveEnergyApp, pipedTableFromStdin)
{
    const WaveTank& w = tank();
    const fs::path dir = tableCase("stdinCase", {2 * lambda}, 18,
                                   [&](std::size_t, double t) { return 0.01 * ramp(t, w.period) * std::sin(2 * M_PI * w.frequency * t); },
                                   0.0);
    const std::string table = (dir / "postProcessing" / "gauges" / "0" / "surfaceElevation.dat").string();
    const RunResult r = runApp("waveEnergy", caseArg(dir) + " - < '" + table + "'", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Table stdin"), std::string::npos);
    // The first sample is at t = 0: postProcessing/waveEnergy/0.
    EXPECT_TRUE(fs::exists(dir / "postProcessing" / "waveEnergy" / "0" / "table1.csv"));
}

TEST(WaveEnergyApp, badInputExitsWithAMessage)
{
    const WaveTank& w = tank();
    auto sine = [&](std::size_t, double t) { return 0.01 * std::sin(2 * M_PI * w.frequency * t); };
    const fs::path dir = tableCase("badInputCase", {2 * lambda, 2.25 * lambda}, 18, sine);
    const fs::path table = dir / "postProcessing" / "gauges" / "0" / "surfaceElevation.dat";
    const std::string good = readText(table);
    auto withLine = [&](int line, const std::string& text) {
        std::istringstream is(good);
        std::ostringstream os;
        int n = 0;
        for (std::string l; std::getline(is, l);) os << (++n == line ? text : l) << '\n';
        writeText(table, os.str());
    };

    withLine(40, "0.3 0.001");
    expectFails(runApp("waveEnergy", caseArg(dir), dir), "surfaceElevation.dat:40: 2 values, but the header has 3 columns");
    withLine(41, "0.3 0.001 abc");
    expectFails(runApp("waveEnergy", caseArg(dir), dir), "surfaceElevation.dat:41: column 3 ('abc', eta1) is not a number");

    // NaN in the primary gauge inside the automatic window (8 .. 16 periods): the 500th sample, t = 10 T.
    writeText(table, good);
    {
        std::istringstream is(good);
        std::ostringstream os;
        int n = 0;
        for (std::string l; std::getline(is, l);)
        {
            ++n;
            if (n == 505) l = l.substr(0, l.find(' ')) + " nan 0.001";
            os << l << '\n';
        }
        writeText(table, os.str());
    }
    expectFails(runApp("waveEnergy", caseArg(dir), dir), "surfaceElevation.dat:505: gauge 1 (eta0, x = 0.5 m) is NaN at t =");
    // ... but NaN in the second gauge only: fine (the reflection is skipped with the reason).
    {
        std::istringstream is(good);
        std::ostringstream os;
        int n = 0;
        for (std::string l; std::getline(is, l);)
        {
            ++n;
            if (n == 505) l = l.substr(0, l.rfind(' ')) + " nan";
            os << l << '\n';
        }
        writeText(table, os.str());
    }
    const RunResult nanSecond = runApp("waveEnergy", caseArg(dir), dir);
    EXPECT_EQ(nanSecond.status, 0) << nanSecond.err;
    EXPECT_NE(nanSecond.out.find("Reflection (Goda & Suzuki, gauges 1 and 2 at x = 0.5, 0.5625 m): skipped"),
              std::string::npos) << nanSecond.out;
    EXPECT_NE(nanSecond.out.find("no value in the window: no fluid under the gauge"), std::string::npos) << nanSecond.out;
    EXPECT_FALSE(hasNan(nanSecond.out)) << nanSecond.out;

    // Too short for the automatic window: 6 periods written, the window needs 8 .. 16.
    const fs::path shortCase = tableCase("shortCase", {2 * lambda}, 6, sine, 0.0);
    const std::string e = expectFails(runApp("waveEnergy", caseArg(shortCase), shortCase), "covers t = 0 .. 2.401 s (301 samples");
    EXPECT_NE(e.find("the analysis window needs t0 = 3.20"), std::string::npos) << e;
    EXPECT_NE(e.find("-window"), std::string::npos);
    // A -window beyond the record.
    expectFails(runApp("waveEnergy", caseArg(shortCase) + " -window '2 6'", shortCase), "covers t = 0 .. 2.401");
    // Missing table, bad -gauge, bad -window.
    expectFails(runApp("waveEnergy", caseArg(shortCase) + " nothere.dat", shortCase), "cannot open the elevation table nothere.dat");
    expectFails(runApp("waveEnergy", caseArg(shortCase) + " -gauge 3", shortCase), "-gauge 3: the table has gauges 1 .. 1");
    expectFails(runApp("waveEnergy", caseArg(shortCase) + " -window '2'", shortCase), "-window: expected two times");
}

// -- Every gauge, noise, option ranges ------------------------------------------------------

namespace {

// Rows of gauges.dat (comment lines skipped): gauge number -> the whitespace fields.
std::map<int, std::vector<std::string>> readGaugesDat(const fs::path& file)
{
    std::map<int, std::vector<std::string>> rows;
    std::istringstream is(readText(file));
    for (std::string line; std::getline(is, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::vector<std::string> f;
        for (std::string w; ls >> w;) f.push_back(w);
        rows[std::stoi(f.at(0))] = f;
    }
    return rows;
}

std::string lastLineStartingWith(const std::string& text, const std::string& start)
{
    std::istringstream is(text);
    std::string found;
    for (std::string line; std::getline(is, line);)
        if (line.rfind(start, 0) == 0) found = line;
    return found;
}

} // namespace

// Four gauges, lambda .. 4 lambda, a wave whose height decays by 3 % per wavelength, one
// -window for all: gauges.dat has H at every gauge (within 0.5 %) and the decay per
// wavelength of the fit (0.03 within 0.002).
TEST(WaveEnergyApp, everyGaugeAndTheDecayPerWavelength)
{
    const WaveTank& w = tank();
    const double k = 2 * M_PI / lambda, a0 = 0.011, alpha = -std::log(0.97) / lambda;
    const std::vector<double> x = {2 * lambda, 1 * lambda, 3 * lambda, 4 * lambda};
    const fs::path dir = tableCase("gaugesCase", x, 16, [&](std::size_t g, double t) {
        return a0 * std::exp(-alpha * x[g]) * std::cos(k * x[g] - 2 * M_PI * w.frequency * t);
    });
    const RunResult r = runApp("waveEnergy", caseArg(dir) + " -window '2 6'", dir);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const fs::path file = dir / "postProcessing" / "waveEnergy" / "0" / "gauges.dat";
    const auto rows = readGaugesDat(file);
    ASSERT_EQ(rows.size(), 4u) << readText(file);
    // Columns: gauge x xOverLambda t0 t1 periods waves H HoverTarget HoverFirst H13 Hmax a1 window.
    for (const auto& [g, f] : rows)
    {
        ASSERT_EQ(f.size(), 14u) << readText(file);
        const double xg = x[std::size_t(g - 1)], expected = 2 * a0 * std::exp(-alpha * xg);
        EXPECT_NEAR(std::stod(f[1]), xg, 1e-12);
        EXPECT_NEAR(std::stod(f[7]) / expected, 1, 0.005) << "gauge " << g;
        EXPECT_NEAR(std::stod(f[8]), std::stod(f[7]) / H, 1e-6);
        EXPECT_NEAR(std::stod(f[9]), std::exp(-alpha * (xg - lambda)), 0.006) << "gauge " << g;
        EXPECT_EQ(f[13], "given");
    }
    const std::string fit = lastLineStartingWith(readText(file), "# decayPerWavelength ");
    ASSERT_FALSE(fit.empty()) << readText(file);
    EXPECT_NEAR(std::stod(fit.substr(21)), 0.03, 0.002) << fit;
    EXPECT_NE(r.out.find("Decay per wavelength: 3"), std::string::npos) << r.out;
}

// Issue target: gauge noise cannot split the zero-crossing waves. A wave with a second
// harmonic, with white noise of 10 % of its amplitude added: H within 2 % of the clean
// record's; counted on the samples as written (-zeroCrossingBand none), the same noisy
// record gives more waves and an H off by more than 2 %.
TEST(WaveEnergyApp, noisyGaugeGivesTheCleanHeight)
{
    const WaveTank& w = tank();
    const double a = 0.011;
    auto wave = [&](double t) {
        const double th = 2 * M_PI * w.frequency * t;
        return ramp(t, w.period) * (a * std::cos(th) + 0.1 * a * std::cos(2 * th));
    };
    std::mt19937 rng(17);
    std::normal_distribution<double> noise(0, 0.1 * a);
    const fs::path clean = tableCase("cleanCase", {2 * lambda}, 18, [&](std::size_t, double t) { return wave(t); });
    const fs::path noisy = tableCase("noisyCase", {2 * lambda}, 18, [&](std::size_t, double t) { return wave(t) + noise(rng); });
    auto height = [&](const fs::path& dir, const std::string& extra) {
        const RunResult r = runApp("waveEnergy", caseArg(dir) + extra, dir);
        EXPECT_EQ(r.status, 0) << r.out << r.err;
        return number(readTable1(dir / "postProcessing" / "waveEnergy" / "0" / "table1.csv")["waveHeight_m"][1]);
    };
    const double Hc = height(clean, ""), Hn = height(noisy, ""), Hraw = height(noisy, " -zeroCrossingBand none");
    EXPECT_NEAR(Hc / (2 * a), 1, 0.005);    // crest a (1 + 0.1), trough -a (1 - 0.1)
    EXPECT_NEAR(Hn / Hc, 1, 0.02);
    EXPECT_GT(std::fabs(Hraw / Hc - 1), 0.02);
}

TEST(WaveEnergyApp, optionsOutOfRangeAreRefused)
{
    const WaveTank& w = tank();
    const fs::path dir = tableCase("optionsCase", {2 * lambda, 2.25 * lambda}, 18,
                                   [&](std::size_t, double t) { return 0.01 * std::sin(2 * M_PI * w.frequency * t); });
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"-gauge 0", "-gauge 0: out of range; valid: 1 .. the number of gauges"},
        {"-gauge 3", "-gauge 3: the table has gauges 1 .. 2"},
        {"-margin -1", "-margin -1: out of range; valid: 0 <= margin <= 100 periods"},
        {"-margin nan", "-margin nan: out of range"},
        {"-margin 1000", "-margin 1000: out of range"},
        {"-window '-1 2'", "-window: expected two times t0 < t1 in seconds, 0 <= t0"},
        {"-window '3 2'", "-window: expected two times t0 < t1"},
        {"-window '10 20'", "-window \"10 20\": outside the record"},
        {"-reflectorDistance 0.3", "-reflectorDistance 0.3: out of range; valid: a distance [m] beyond the primary gauge at x = 0.5 m"},
        {"-reflectorDistance -2", "-reflectorDistance -2: out of range"},
        {"-hysteresis 2", "-hysteresis 2: out of range; valid: 0 <= h <= 1"},
        {"-zeroCrossingBand '2 3'", "-zeroCrossingBand '2 3': out of range; valid: \"lo hi\" in multiples of the fundamental with 0 <= lo < 1 < hi <= 50"},
        {"-zeroCrossingBand 'a b'", "-zeroCrossingBand: expected \"lo hi\""},
        {"-zeroCrossingBand none -hysteresis 0.2", "-hysteresis applies to the band-passed record"},
        {"-segments 4", "-segments applies to irregular records only"},
        {"-irregular -segments 0", "-segments 0: out of range; valid: 1 .. 1000"},
        {"-irregular -overlap 0.95", "-overlap 0.95: out of range; valid: 0 <= overlap <= 0.9"},
        {"-irregular -band '0.5 60'", "-band '0.5 60': out of range"},
        {"-irregular -reflectionGauges '1 1 2'", "-reflectionGauges '1 1 2': out of range; valid: three different gauge numbers"},
        {"-irregular -reflectionGauges '1 2 5'", "-reflectionGauges: gauge 5 is not in the table (gauges 1 .. 2)"},
        {"-irregular -reflectorDistance 2", "-reflectorDistance applies to regular waves only"},
        {"-targetSpectrum nothere.dat", "-targetSpectrum nothere.dat: no such file"},
    };
    for (const auto& [options, message] : cases)
    {
        const std::string e = expectFails(runApp("waveEnergy", caseArg(dir) + " " + options, dir), message);
        EXPECT_FALSE(fs::exists(dir / "postProcessing" / "waveEnergy")) << options;
    }
}

// -- Irregular records ------------------------------------------------------------------------

TEST(TargetSpectrumFile, readsTwoColumnsAndNamesTheBadLine)
{
    std::istringstream good("# written by a wave model\n# f [Hz] S [m^2/Hz]\n0.5 0\n\n1.0 0.02  # peak\n1.5 1e-3\n");
    const TargetSpectrum t = readTargetSpectrum(good, "t.dat");
    ASSERT_EQ(t.f.size(), 3u);
    EXPECT_DOUBLE_EQ(t.S[1], 0.02);
    auto error = [](const std::string& text) {
        std::istringstream is(text);
        try { readTargetSpectrum(is, "t.dat"); }
        catch (const FatalError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_NE(error("0.5 0\n1.0\n").find("t.dat:2: expected two numbers 'f S'"), std::string::npos) << error("0.5 0\n1.0\n");
    EXPECT_NE(error("0.5 0\n1.0 2 3\n").find("t.dat:2: expected two numbers"), std::string::npos);
    EXPECT_NE(error("0.5 0\n1.0 x\n").find("t.dat:2: '1.0 x' is not two numbers"), std::string::npos);
    EXPECT_NE(error("0.5 0\n0.4 1\n").find("t.dat:2: f = 0.4 Hz does not increase"), std::string::npos);
    EXPECT_NE(error("0.5 0\n1.0 -1\n").find("t.dat:2: f = 1.0, S = -1: needs finite f >= 0"), std::string::npos);
    EXPECT_NE(error("0.5 0\n1.0 nan\n").find("t.dat:2:"), std::string::npos);
    EXPECT_NE(error("0.5 1\n").find("at least two lines"), std::string::npos);
    EXPECT_NE(error("0.5 0\n1 0\n").find("zero everywhere"), std::string::npos);
}

// A JONSWAP sea (Hs 0.03 m, f_p = 1.5 Hz, gamma 3.3, deterministic amplitudes, random
// phases) and its reflection (K_r = 0.25) at three gauges, the target spectrum in
// postProcessing/waveModel/targetSpectrum.dat (found without an option): Hm0 at the primary
// gauge as the target's with the reflection's share (sqrt(1 + K_r^2)) within 3 %, Tp within
// one bin (f_p / 10), the incident Hm0 of Mansard & Funke within 3 % of the target and K_r within
// 0.02; spectrum.dat and gauges.dat for every gauge; spectrum.png when matplotlib is there.
TEST(WaveEnergyApp, irregularRecordAgainstItsTargetSpectrum)
{
    const double Hs = 0.03, fp = 1.5, gamma = 3.3, Kr = 0.25, dt = 0.05, duration = 400;
    const double kp = waveNumber(2 * M_PI * fp, depth), lambdaP = 2 * M_PI / kp;
    const std::vector<double> x = {1.0, 1.0 + lambdaP / 10, 1.0 + lambdaP / 4};
    auto shape = [&](double f) {
        const double s = f <= fp ? 0.07 : 0.09;
        return std::pow(f, -5) * std::exp(-1.25 * std::pow(fp / f, 4)) *
               std::pow(gamma, std::exp(-std::pow(f - fp, 2) / (2 * s * s * fp * fp)));
    };
    const double df = 1 / duration;
    std::vector<double> fc, ac, phI, phR;
    double m0 = 0;
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0, 2 * M_PI);
    for (double f = 0.3 * fp; f < 5 * fp; f += df) { fc.push_back(f); ac.push_back(shape(f)); m0 += shape(f) * df; }
    const double scale = std::pow(Hs / 4, 2) / m0;
    for (double& S : ac) S = std::sqrt(2 * S * scale * df);
    for (std::size_t i = 0; i < fc.size(); ++i) { phI.push_back(u(rng)); phR.push_back(u(rng)); }
    const std::size_t n = std::size_t(duration / dt);
    std::vector<std::vector<double>> eta(3, std::vector<double>(n, 0.0));
    for (std::size_t c = 0; c < fc.size(); ++c)
    {
        const double kc = waveNumber(2 * M_PI * fc[c], depth);
        const std::complex<double> step = std::polar(1.0, 2 * M_PI * fc[c] * dt);
        for (std::size_t g = 0; g < 3; ++g)
        {
            std::complex<double> zi = std::polar(ac[c], phI[c] - kc * x[g]), zr = std::polar(Kr * ac[c], phR[c] + kc * x[g]);
            for (std::size_t i = 0; i < n; ++i)
            {
                eta[g][i] += zi.real() + zr.real();
                zi *= step;
                zr *= step;
            }
        }
    }
    const fs::path dir = freshCase("irregularCase");
    writeTankFiles(dir, depth, H, lambda);
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = double(i) * dt;
    writeElevationTable(dir / "postProcessing" / "gauges" / "0" / "surfaceElevation.dat", x, depth, t,
                        [&](std::size_t g, double ti) { return eta[g][std::size_t(std::lround(ti / dt))]; });
    {
        std::ostringstream os;
        os.precision(10);
        os << "# JONSWAP Hs 0.03 fp 1.5 gamma 3.3\n# f [Hz] S [m^2/Hz]\n";
        for (double f = 0.2; f < 8; f += 0.005) os << f << ' ' << (f < 0.3 * fp ? 0.0 : shape(f) * scale) << '\n';
        writeText(dir / "postProcessing" / "waveModel" / "targetSpectrum.dat", os.str());
    }
    const RunResult r = runApp("waveEnergy", "-case '" + dir.string() + "'", dir);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Target spectrum"), std::string::npos) << r.out;
    EXPECT_FALSE(hasNan(r.out)) << r.out;
    const fs::path out = dir / "postProcessing" / "waveEnergy" / "0";
    auto rows = readTable1(out / "irregular.csv");
    EXPECT_NEAR(number(rows["Hm0_m"][0]) / Hs, 1, 0.01);   // the target's own moments, band 0.5 .. 4.5 f_p
    EXPECT_NEAR(number(rows["Hm0_m"][1]) / (Hs * std::sqrt(1 + Kr * Kr)), 1, 0.03);
    EXPECT_NEAR(number(rows["Tp_s"][0]), 1 / fp, 1e-9);
    // Segments of 10 T_p (the default's limit for a long record): bins of f_p / 10.
    EXPECT_LE(std::fabs(1 / number(rows["Tp_s"][1]) - fp), 1.01 * fp / 10);
    EXPECT_NE(r.out.find("segments of 133 samples"), std::string::npos) << r.out;
    EXPECT_NEAR(number(rows["Hm0Incident_m"][1]) / Hs, 1, 0.03);
    EXPECT_NEAR(number(rows["reflectionCoefficient"][1]), Kr, 0.02);
    EXPECT_GT(number(rows["Tm01_s"][1]), 0);
    EXPECT_NEAR(number(rows["Tm02_s"][1]) / number(rows["Tm02_s"][0]), 1, 0.05);
    EXPECT_NEAR(number(rows["Tz_s"][1]) / number(rows["Tm02_s"][1]), 1, 0.1);   // Rice: Tz ~ Tm02
    EXPECT_GT(number(rows["Hmax_m"][1]), number(rows["H13_m"][1]));
    EXPECT_EQ(readGaugesDat(out / "gauges.dat").size(), 3u);
    EXPECT_TRUE(fs::exists(out / "spectrum.dat"));
    EXPECT_TRUE(fs::exists(out / "reflectionSpectrum.dat"));
    if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0)
    {
        EXPECT_TRUE(fs::exists(out / "spectrum.png")) << r.out << r.err;
        EXPECT_GT(fs::file_size(out / "spectrum.png"), 10000u);
    }
}
