// waveEnergy: the paper's Table 1 for one run, from a surface-elevation table and the
// written time folders.
//
//   waveEnergy [-case DIR] [<table> | -] [-gauge N] [-window "t0 t1"] [-reflectorDistance L]
//              [-margin P] [-zeroCrossingBand "lo hi" | none] [-hysteresis h] [-noPlots]
//              [-irregular] [-targetSpectrum FILE] [-segments N] [-overlap r] [-band "lo hi"]
//              [-reflectionGauges "i j k"]
//
// Regular waves (the default) as below; irregular records (-irregular, or a target
// spectrum given or found) as irregularAnalysis.H describes. Every option is checked
// against its range before anything is read (optionChecks.H).
//
//   <table>   surface-elevation table (waveGauges/probeWaves format); '-' reads stdin
//             (probeWaves -stdout | waveEnergy -); default postProcessing/gauges/<latest>/
//             surfaceElevation.dat (the tutorial's waveGauges object is called gauges)
//
// Steps (each in waveAnalysis.H / particleEnergy.H, unit-tested):
//   1. the tank from constant/{waveProperties,transportProperties,g}: d, target H, T, lambda,
//      c_g (finite-depth dispersion), the ramp;
//   2. the analysis window of the primary gauge: swf::analysisWindow (after the ramp, the
//      travel x_g/c_g and -margin periods; before the reflection from -reflectorDistance
//      returns), or -window;
//   3. dominant frequency, 3 harmonic amplitudes and zero-up-crossing waves there;
//   4. theory: f, target H, rho g H^2/8 (target and measured H), Stokes a2, regime warnings;
//   5. E_SPH of physics.md eq. 22 from the time folders inside the window (averaged);
//   6. H along the tank at every gauge (decay.csv, gauges.dat with the decay per
//      wavelength) and the two-gauge reflection coefficient;
//   7. Table 1 to stdout and postProcessing/waveEnergy/<time>/table1.{md,csv}; plots.
//
// Zero-crossing waves are counted on the record band-passed around the fundamental with a
// hysteresis (-zeroCrossingBand, -hysteresis; waveAnalysis.H ZeroCrossingChoice), so that
// gauge noise neither splits waves nor lifts crests.
//
// Energy from written time folders rather than a solver function object: it needs no
// change to the solver, works on any finished (or running) case with any window or gauge
// chosen afterwards, and reads only m, v, z and z0 that every particles.vtp holds. The
// tutorial writes 4 time folders per period; over a window of whole wavelengths the
// energy of a progressive wave does not depend on the phase, so 4 samples per period
// are enough, and averaging them reduces the particle noise. The potential part is taken
// from the gauge, rho g <eta^2>/2, not from each particle's initial height z0 as eq. 22
// writes it: the column's settling shifts the latter by more than the wave's own energy
// (waveAnalysis.H, WindowEnergy); the z0 version is printed in the log for comparison.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "argList.H"
#include "atomicFile.H"
#include "elevationTable.H"
#include "error.H"
#include "particleEnergy.H"
#include "irregularAnalysis.H"
#include "optionChecks.H"
#include "particleIO.H"
#include "spectrum.H"
#include "stokes.H"
#include "timeFolders.H"
#include "waveAnalysis.H"
#include "waveLimits.H"

using namespace swf;
namespace fs = std::filesystem;

namespace {

std::string percent(double v) { std::ostringstream os; os << std::setprecision(3) << 100 * v << " %"; return os.str(); }

} // namespace

namespace {

// The paddle's linear transfer function and stroke for the target H (wavemakerTransfer.H).
std::string paddleLine(const WaveTank& tank)
{
    std::ostringstream os;
    os << std::setprecision(6);
    if (tank.paddle == "piston")
        os << "    piston: H/S = " << tank.pistonTransfer << ", stroke S = " << tank.pistonStroke << " m (Biesel)\n";
    else
        os << "    flap: H/S = " << tank.flap.transfer << ", stroke S = " << tank.flap.stroke << " m, theta0 = "
           << tank.flap.theta0 * 180 / M_PI << " deg ("
           << (tank.convention == StrokeConvention::paper ? "paper" : "linearTheory") << " convention)\n";
    return os.str();
}

} // namespace

int main(int argc, char** argv)
{
    ArgList args("waveEnergy",
                 "Frequency, amplitude, wave height, energy (Table 1 of the paper), decay and reflection "
                 "from a surface-elevation table and the particles");
    args.addPositional("table", "Surface-elevation table; '-' reads stdin (default "
                                "postProcessing/gauges/<latest>/surfaceElevation.dat)");
    args.addOptions()
        ("gauge", boost::program_options::value<int>()->value_name("N")->default_value(1),
         "Primary gauge: the N-th gauge column of the table (1 = the first)")
        ("window", boost::program_options::value<std::string>()->value_name("\"t0 t1\""),
         "Analysis window [s] instead of the automatic one")
        ("reflectorDistance", boost::program_options::value<double>()->value_name("L"),
         "Distance [m] from the wavemaker to where reflection starts (default 5 wavelengths: the flap "
         "tank's beach toe)")
        ("margin", boost::program_options::value<double>()->value_name("periods")->default_value(2.0),
         "Periods added to ramp + travel time before the automatic window starts")
        ("zeroCrossingBand", boost::program_options::value<std::string>()->value_name("\"lo hi\"|none"),
         "Band-pass for the zero-crossing waves, in multiples of the fundamental (of the spectral peak for "
         "irregular records); 'none' counts every up-crossing of the samples as written (default \"0.5 4.5\")")
        ("hysteresis", boost::program_options::value<double>()->value_name("h"),
         "Zero-crossing hysteresis as a fraction of the band-passed record's standard deviation (default 0.1)")
        ("irregular", "Analyse an irregular record: spectrum, Hm0, Tp, Tm01, Tm02, H1/3, Hmax, three-gauge reflection")
        ("targetSpectrum", boost::program_options::value<std::string>()->value_name("FILE"),
         "Target spectrum (two columns f [Hz], S [m^2/Hz], '#' comments); implies -irregular (default: "
         "postProcessing/*/targetSpectrum.dat when there is one)")
        ("segments", boost::program_options::value<int>()->value_name("N"),
         "Irregular: Welch segments (default 8)")
        ("overlap", boost::program_options::value<double>()->value_name("r"),
         "Irregular: overlap of the Welch segments (default 0.5)")
        ("band", boost::program_options::value<std::string>()->value_name("\"lo hi\""),
         "Irregular: band of the spectral moments in multiples of the peak frequency (default \"0.5 4.5\")")
        ("reflectionGauges", boost::program_options::value<std::string>()->value_name("\"i j k\""),
         "Irregular: the three gauges of the Mansard-Funke reflection (default: the best-conditioned three)")
        ("noPlots", "Do not make the PNG plots");
    args.parse(argc, argv);
    applyThreadDefaults(argv);   // may restart once with OMP_WAIT_POLICY set (threading.H)

    try
    {
        args.printBanner(std::cout);
        const fs::path caseDir = args.caseDir();
        const CheckedOptions opt = checkOptions(args);
        if (opt.irregular(caseDir))
            return runIrregular(args, opt, caseDir);
        const WaveTank tank = readWaveTank(caseDir);

        // -- The table ------------------------------------------------------------------
        const std::vector<std::string> inputs = args.positional("table");
        std::string input = inputs.empty() ? defaultTable(caseDir).string() : inputs.front();
        ElevationTable table = input == "-" ? readElevationTable(std::cin, "stdin") : readElevationTableFile(input);
        std::cout << "Table " << table.source << ": " << table.nGauges() << " gauges, " << describeRecord(table, tank.period)
                  << "\n";

        const std::size_t primary = checkGauge(opt, table);
        const double xg = table.x[primary];

        std::cout << std::setprecision(6) << "\nWave maker (constant/waveProperties): d = " << tank.depth
                  << " m, target H = " << tank.waveHeight << " m, T = " << tank.period << " s, lambda = " << tank.wavelength
                  << " m, kd = " << tank.k * tank.depth << ", c_g = " << tank.groupCelerity << " m/s, ramp " << tank.rampType
                  << " " << tank.rampDuration << " s\n"
                  << paddleLine(tank)
                  << "    rho = " << tank.rho << " kg/m^3, g = " << tank.g << " m/s^2\n";

        // -- Window ----------------------------------------------------------------------
        const double reflector = opt.reflectorDistance ? *opt.reflectorDistance : 5 * tank.wavelength;
        const std::string reflectorWhy = opt.reflectorDistance ? "-reflectorDistance"
                                                               : "default 5 lambda, the flap tank's beach toe";
        checkRegularOptions(opt, table, tank);
        const double margin = opt.margin;
        const std::optional<std::pair<double, double>>& given = opt.window;
        const WindowChoice window = chooseWindow(tank, xg, reflector, margin, table.t.back(), given);
        std::cout << "\nPrimary gauge " << primary + 1 << " at x = " << xg << " m (" << xg / tank.wavelength
                  << " lambda); reflector at " << reflector << " m (" << reflectorWhy << ")\n"
                  << "Analysis window " << window.t0 << " .. " << window.t1 << " s: " << window.reason << "\n";
        if (!window.valid)
        {
            std::ostringstream m;
            m << table.source << " " << describeRecord(table, tank.period) << ", but the analysis window needs t0 = "
              << window.t0 << " s to at least t0 + " << minimumPeriods << " T = " << window.t0 + minimumPeriods * tank.period
              << " s (" << window.reason
              << "). Run longer, or give -window \"t0 t1\"";
            fatal(m.str());
        }

        // -- Primary gauge -----------------------------------------------------------------
        const GaugeResult r = analyseGauge(table, primary, window.t0, window.t1, tank.period, opt.crossings);
        const double a1 = r.harmonics.amplitude.at(0), a2 = r.harmonics.amplitude.at(1), a3 = r.harmonics.amplitude.at(2);
        std::cout << "Analysed " << r.t0 << " .. " << r.t1 << " s: " << r.periods << " whole periods, " << r.eta.size()
                  << " samples of dt = " << r.dt << " s\n"
                  << "    dominant frequency " << r.dominant.frequency << " Hz (amplitude " << r.dominant.amplitude
                  << " m); harmonic fit f1 = " << r.harmonics.fundamental << " Hz\n"
                  << "    harmonic amplitudes a1 = " << a1 << " m, a2 = " << a2 << " m, a3 = " << a3 << " m\n"
                  << "    zero up-crossing (" << opt.crossings.describe() << "): " << r.waves.count << " waves, H = "
                  << r.waves.meanHeight << " m (std " << r.waves.stdHeight << "), T = " << r.waves.meanPeriod
                  << " s (std " << r.waves.stdPeriod << "); amplitude H/2 = " << r.measuredAmplitude() << " m\n"
                  << "    every up-crossing of the samples as written: " << r.rawWaves.count << " waves, H = "
                  << r.rawWaves.meanHeight << " m\n";

        // -- Theory --------------------------------------------------------------------------
        const double Et = linearEnergyDensity(tank.waveHeight, tank.rho, tank.g);
        const double Em = linearEnergyDensity(r.measuredHeight(), tank.rho, tank.g);
        std::cout << "\nTheory: f = " << tank.frequency << " Hz; rho g H^2/8 = " << Et << " J/m^2 (target H), " << Em
                  << " J/m^2 (measured H); Stokes a2 = "
                  << stokesSecondHarmonicAmplitude(r.measuredAmplitude(), tank.k, tank.depth) << " m (measured amplitude)\n";
        for (const auto& [what, H] : {std::pair<std::string, double>{"target", tank.waveHeight}, {"measured", r.measuredHeight()}})
        {
            const WaveRegime regime = classifyWave(H, tank.wavelength, tank.depth);
            std::cout << "    " << what << " H = " << H << " m: " << regime.theory << " (H/lambda = " << regime.steepness
                      << ", " << percent(regime.micheFraction) << " of Miche; H/d = " << regime.relativeHeight
                      << "; Ursell " << regime.ursell << ")\n";
            for (const std::string& w : regime.warnings) std::cout << "    warning (" << what << " H): " << w << "\n";
        }

        // -- Energy from the particles (eq. 22) ------------------------------------------------
        std::optional<double> particleE, particleKinetic;
        std::optional<WindowEnergy> energy;
        std::optional<TimeFolder> profileTime;
        {
            std::vector<TimeFolder> inside;
            for (const TimeFolder& t : listTimes(caseDir))
                if (t.value >= r.t0 - 1e-9 && t.value <= r.t1 + 1e-9 && hasParticles(caseDir, t.name))
                    inside.push_back(t);
            if (!inside.empty()) profileTime = inside.back();
            std::cout << "\nEnergy from the particles (eq. 22, |x - " << xg << "| <= lambda/2): " << inside.size()
                      << " time folder" << (inside.size() == 1 ? "" : "s") << " in " << r.t0 << " .. " << r.t1 << " s\n";
            if (inside.size() < 2)
                std::cout << "    fewer than 2 time folders in the window: energy skipped\n";
            else
            {
                std::vector<ParticleEnergy> frames;
                for (const TimeFolder& t : inside)
                {
                    const ParticleSet P = readParticleTime(caseDir, t.name);
                    frames.push_back(particleEnergy(P, xg, tank.wavelength, tank.g));
                    const ParticleEnergy& e = frames.back();
                    std::cout << "    t = " << t.name << ": kinetic " << e.kinetic << " J/m^2, potential from the initial "
                              << "heights z0 " << e.potential << " J/m^2 (" << e.count << " particles)\n";
                }
                energy = windowEnergy(frames, r.eta, tank.rho, tank.g);
                particleE = energy->total();
                particleKinetic = energy->kinetic;
                std::cout << "    mean kinetic " << energy->kinetic << " J/m^2 + potential rho g <eta^2>/2 at the gauge "
                          << energy->potentialGauge << " J/m^2 = E_SPH " << *particleE << " J/m^2\n"
                          << "    (eq. 22 with z0 as the reference gives " << energy->totalInitialHeight()
                          << " J/m^2: the settling of the column since t = 0 is in it)\n"
                          << "    2 x mean kinetic = " << 2 * *particleKinetic << " J/m^2 (equipartition)\n";
            }
        }

        // -- Along the tank and reflection ---------------------------------------------------------
        const std::vector<DecayRow> decay = decayAlongTank(table, tank, reflector, margin, window, opt.crossings);
        const DecayFit decayFit = fitDecay(decay, tank.wavelength);
        std::cout << "\nWave height along the tank (zero-crossing mean H):\n"
                  << "| gauge | x [m] | x/lambda | H [m] | H/H(target) | H/H(first) | window [s] |\n"
                  << "|---|---|---|---|---|---|---|\n";
        for (const DecayRow& d : decay)
        {
            std::optional<double> overTarget;
            if (d.height) overTarget = *d.height / tank.waveHeight;
            std::cout << "| " << d.gauge + 1 << " | " << d.x << " | " << d.x / tank.wavelength << " | " << formatValue(d.height)
                      << " | " << formatValue(overTarget, 4) << " | " << formatValue(d.ratio, 4) << " | "
                      << formatValue(d.t0, 4) << " .. " << formatValue(d.t1, 4) << " " << toString(d.window)
                      << (d.height ? "" : " (" + d.note + ")") << " |\n";
        }
        if (decayFit.ok)
        {
            std::cout << "Decay per wavelength: " << percent(decayFit.perWavelength) << " of H (fit of ln H over gauges";
            for (std::size_t g : decayFit.gauges) std::cout << ' ' << g + 1;
            std::cout << ")\n";
        }
        else
            std::cout << "Decay per wavelength: - (" << decayFit.note << ")\n";

        std::optional<ReflectionResult> reflection;
        if (const auto pair = reflectionGauges(table.x, tank.wavelength))
        {
            reflection = reflectionFromTable(table, pair->first, pair->second, window.t0, window.t1, tank.period,
                                             r.harmonics.fundamental, tank);
            const ReflectionResult& R = *reflection;
            std::cout << "\nReflection (Goda & Suzuki, gauges " << R.g1 + 1 << " and " << R.g2 + 1 << " at x = "
                      << table.x[R.g1] << ", " << table.x[R.g2] << " m):";
            if (R.ok)
                std::cout << " K_r = " << R.analysis.reflectionCoefficient << " (a_I = " << R.analysis.incidentAmplitude
                          << " m, a_R = " << R.analysis.reflectedAmplitude << " m, spacing " << R.analysis.spacingOverWavelength
                          << " lambda) over " << R.t0 << " .. " << R.t1 << " s\n"
                          << (window.automatic ? "    (the automatic window ends before the beach reflection returns: "
                                                 "K_r measures what reaches the gauges earlier)\n"
                                               : "")
                          << (R.note.empty() ? "" : "    warning: " + R.note + "\n");
            else
                std::cout << " skipped: " << R.note << "\n";
        }
        else
            std::cout << "\nReflection: skipped, the table needs two gauges at different x\n";

        // -- Table 1 -------------------------------------------------------------------------------
        Table1Input in;
        in.tank = tank;
        in.measuredFrequency = r.harmonics.fundamental;
        in.measuredHeight = r.measuredHeight();
        in.measuredSecondHarmonic = a2;
        in.particleEnergy = particleE;
        in.particleKinetic = particleKinetic;
        const std::vector<TableRow> rows = makeTable1(in);

        const fs::path outDir = caseDir / "postProcessing" / "waveEnergy" / tableTimeName(input, table.t.front());
        fs::create_directories(outDir);
        std::cout << "\nTable 1 (gauge " << primary + 1 << " at x = " << xg << " m, " << r.t0 << " .. " << r.t1 << " s)\n\n";
        writeTable1Markdown(std::cout, rows);
        {
            // The verdict on steepness in one line under the table, where a reader looks.
            const WaveRegime m = classifyWave(r.measuredHeight(), tank.wavelength, tank.depth);
            std::ostringstream os;
            os << std::setprecision(3) << "\nMiche: measured H/lambda = " << m.steepness << " is "
               << percent(m.micheFraction) << " of the Miche limit " << m.micheLimit << ": "
               << (m.micheFraction >= 1 ? "ABOVE the limit, the measured waves are too steep to be stable (breaking)"
                                        : "below the limit (not breaking by steepness)");
            std::cout << os.str() << "\n";
        }
        writeAtomically(outDir / "table1.md", [&](std::ostream& os) {
            os << "# waveEnergy: " << fs::weakly_canonical(fs::absolute(caseDir)).string() << "\n\n"
               << "Table " << table.source << ", gauge " << primary + 1 << " at x = " << xg << " m, window " << r.t0 << " .. "
               << r.t1 << " s (" << r.periods << " periods).\n\n";
            writeTable1Markdown(os, rows);
        });
        writeAtomically(outDir / "table1.csv", [&](std::ostream& os) { writeTable1Csv(os, rows); });
        writeAtomically(outDir / "decay.csv", [&](std::ostream& os) { writeDecayCsv(os, decay); });
        writeAtomically(outDir / "gauges.dat", [&](std::ostream& os) { writeGaugesDat(os, decay, decayFit, tank); });
        if (reflection && reflection->ok)
            writeAtomically(outDir / "reflection.csv", [&](std::ostream& os) {
                os << std::setprecision(10) << "gauge1,gauge2,x1,x2,frequency,k,incidentAmplitude,reflectedAmplitude,"
                   << "reflectionCoefficient\n"
                   << reflection->g1 + 1 << ',' << reflection->g2 + 1 << ',' << table.x[reflection->g1] << ','
                   << table.x[reflection->g2] << ',' << reflection->analysis.frequency << ','
                   << reflection->analysis.waveNumber << ',' << reflection->analysis.incidentAmplitude << ','
                   << reflection->analysis.reflectedAmplitude << ',' << reflection->analysis.reflectionCoefficient << '\n';
            });

        // -- Plots ----------------------------------------------------------------------------------
        std::vector<fs::path> plots;
        if (!args.found("noPlots"))
        {
            writeAtomically(outDir / "elevation.csv", [&](std::ostream& os) {
                os << std::setprecision(10) << "t,eta\n";
                for (std::size_t i = 0; i < table.size(); ++i)
                    if (std::isfinite(table.eta[primary][i])) os << table.t[i] << ',' << table.eta[primary][i] << '\n';
            });
            writeAtomically(outDir / "spectrum.csv", [&](std::ostream& os) {
                const AmplitudeSpectrum s = amplitudeSpectrum(r.eta, r.dt);
                os << std::setprecision(10) << "f,amplitude\n";
                for (std::size_t k = 0; k < s.frequency.size(); ++k) os << s.frequency[k] << ',' << s.amplitude[k] << '\n';
            });
            if (profileTime)
            {
                const ParticleSet P = readParticleTime(caseDir, profileTime->name);
                writeAtomically(outDir / "profile.csv", [&](std::ostream& os) {
                    os << std::setprecision(8) << "xOverLambda,zOverLambda,speed\n";
                    for (std::size_t i = 0; i < P.size(); ++i)
                        if (P.isFluid(i))
                            os << P.x[i] / tank.wavelength << ',' << P.z[i] / tank.wavelength << ','
                               << std::hypot(P.u[i], P.w[i]) << '\n';
                });
            }
            else
                fs::remove(outDir / "profile.csv");
            writeAtomically(outDir / "plotInfo.csv", [&](std::ostream& os) {
                os << std::setprecision(10) << "key,value\n"
                   << "t0," << r.t0 << "\nt1," << r.t1 << "\nwavelength," << tank.wavelength << "\nperiod," << tank.period
                   << "\ngaugeX," << xg << "\ngauge," << primary + 1 << "\nfrequency," << r.harmonics.fundamental
                   << "\nprofileTime," << (profileTime ? profileTime->name : std::string("none")) << "\n";
            });

            for (const fs::path& p : runPlotScript(outDir, {"elevation.png", "spectrum.png", "profile.png"}))
                plots.push_back(p);
        }

        std::cout << "\nTable  " << (outDir / "table1.md").string() << "\n       " << (outDir / "table1.csv").string()
                  << "\nDecay  " << (outDir / "decay.csv").string() << "\n       " << (outDir / "gauges.dat").string()
                  << "\n";
        for (const fs::path& p : plots) std::cout << "Plot   " << p.string() << "\n";
        std::cout << "End\n";
        return 0;
    }
    catch (const FatalError& e)
    {
        std::cerr << "\n--> waveEnergy: " << e.what() << "\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "\n--> waveEnergy: " << e.what() << "\n";
        return 1;
    }
}
