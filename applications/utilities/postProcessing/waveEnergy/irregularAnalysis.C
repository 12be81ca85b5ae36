#include "irregularAnalysis.H"
#include "waveTank.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include "atomicFile.H"
#include "bandPass.H"
#include "dictionary.H"
#include "dispersion.H"
#include "error.H"
#include "resample.H"
#include "waveAnalysis.H"

#ifndef SWF_PLOT_SCRIPT
#define SWF_PLOT_SCRIPT ""
#endif

namespace swf {

namespace fs = std::filesystem;

namespace {

std::string num(double v, int digits = 6)
{
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

struct Row
{
    std::string key, label;
    std::optional<double> target, measured;
    std::optional<double> error() const
    {
        if (!target || !measured || *target == 0) return std::nullopt;
        return 100 * (*measured / *target - 1);
    }
};

} // namespace

TargetSpectrum readTargetSpectrum(std::istream& is, const std::string& sourceName)
{
    TargetSpectrum t;
    t.source = sourceName;
    int lineNo = 0;
    for (std::string line; std::getline(is, line);)
    {
        ++lineNo;
        const auto hash = line.find('#');
        const std::string body = line.substr(0, hash);
        std::istringstream ls(body);
        std::string a, b, rest;
        if (!(ls >> a)) continue;   // blank or comment
        auto where = [&] { return sourceName + ":" + std::to_string(lineNo) + ": "; };
        if (!(ls >> b) || (ls >> rest))
            fatal(where() + "expected two numbers 'f S' (f [Hz], S [m^2/Hz]); got '" + line + "'");
        double f = 0, S = 0;
        try
        {
            std::size_t ua = 0, ub = 0;
            f = std::stod(a, &ua);
            S = std::stod(b, &ub);
            if (ua != a.size() || ub != b.size()) throw std::invalid_argument("trailing");
        }
        catch (const std::exception&)
        {
            fatal(where() + "'" + line + "' is not two numbers 'f S'");
        }
        if (!std::isfinite(f) || !std::isfinite(S) || f < 0 || S < 0)
            fatal(where() + "f = " + a + ", S = " + b + ": needs finite f >= 0 [Hz] and S >= 0 [m^2/Hz]");
        if (!t.f.empty() && !(f > t.f.back()))
            fatal(where() + "f = " + a + " Hz does not increase (previous " + num(t.f.back()) + " Hz)");
        t.f.push_back(f);
        t.S.push_back(S);
    }
    if (t.f.size() < 2) fatal(sourceName + ": a target spectrum needs at least two lines 'f S'");
    if (*std::max_element(t.S.begin(), t.S.end()) <= 0) fatal(sourceName + ": the target spectrum is zero everywhere");
    return t;
}

TargetSpectrum readTargetSpectrum(const fs::path& file)
{
    std::ifstream is(file);
    if (!is) fatal("cannot open the target spectrum " + file.string());
    return readTargetSpectrum(is, file.string());
}

IrregularTank readIrregularTank(const fs::path& caseDir)
{
    IrregularTank w;
    readDensityAndGravity(caseDir, w.rho, w.g);

    const fs::path file = caseDir / "constant" / "waveProperties";
    const Dictionary wp = Dictionary::readRequired(file, "the water depth (waterDepth)");
    const Dictionary* holder = wp.found("waterDepth") ? &wp : nullptr;
    std::string where = file.string() + ": waterDepth";
    for (const std::string& k : wp.keys())
        if (!holder && wp.isDict(k) && wp.subDict(k).found("waterDepth"))
        {
            holder = &wp.subDict(k);
            where = file.string() + ": " + k + " { waterDepth }";
        }
    if (!holder) fatal(file.string() + ": no waterDepth (at the top level or in a sub-dictionary such as wavemaker { })");
    w.depth = holder->get<double>("waterDepth");
    if (!(w.depth > 0)) holder->error("waterDepth", "must be positive");
    w.depthSource = where;
    return w;
}

IrregularGauge analyseIrregularGauge(const ElevationTable& T, std::size_t g, double t0, double t1, double fp,
                                     const IrregularSettings& s)
{
    IrregularGauge r;
    r.gauge = g;
    r.x = T.x[g];
    t0 = std::max(t0, T.t.front());
    t1 = std::min(t1, T.t.back());
    const auto lo = std::lower_bound(T.t.begin(), T.t.end(), t0) - T.t.begin();
    const auto hi = std::upper_bound(T.t.begin(), T.t.end(), t1) - T.t.begin();
    const std::vector<double>& e = T.eta[g];
    for (auto i = lo; i < hi; ++i)
        if (!std::isfinite(e[std::size_t(i)]))
            fatal(T.source + ":" + std::to_string(T.line[std::size_t(i)]) + ": gauge " + std::to_string(g + 1) + " (x = " +
                  num(r.x, 4) + " m) is NaN at t = " + num(T.t[std::size_t(i)]) + " s, inside the analysis window " +
                  num(t0, 4) + " .. " + num(t1, 4) + " s: no fluid under the gauge; move the gauge or choose another -window");
    const std::size_t minimum = 16 * std::max<std::size_t>(s.segments, 1);
    if (hi - lo < 4 || std::size_t(hi - lo) < minimum)
        fatal(T.source + ": gauge " + std::to_string(g + 1) + " (x = " + num(r.x, 4) + " m): the window " + num(t0, 4) +
              " .. " + num(t1, 4) + " s holds " + std::to_string(std::max<long>(hi - lo, 0)) + " samples; " +
              std::to_string(s.segments) + " Welch segments need at least " + std::to_string(minimum) +
              ". Run longer, give fewer -segments, or another -window");
    const UniformSeries u = resampleUniformCubic(std::span<const double>(T.t.data() + lo, std::size_t(hi - lo)),
                                                 std::span<const double>(e.data() + lo, std::size_t(hi - lo)),
                                                 medianTimeStep(T.t));
    r.dt = u.dt;
    r.t0 = u.tStart;
    r.t1 = u.time(u.values.size() - 1);
    r.eta = u.values;
    try
    {
        WelchOptions welch{.segments = s.segments, .overlap = s.overlap};
        const double byCount = double(r.eta.size()) / (1 + double(s.segments - 1) * (1 - s.overlap));
        if (s.maxSegmentPeriods > 0 && s.maxSegmentPeriods / (fp * r.dt) < byCount)
            welch.segmentLength = std::size_t(std::lround(s.maxSegmentPeriods / (fp * r.dt)));
        r.spectrum = welchSpectrum(r.eta, r.dt, welch);
        r.parameters = spectralParameters(r.spectrum, s.bandLow * fp, s.bandHigh * fp);
    }
    catch (const std::invalid_argument& ex)
    {
        fatal(T.source + ": gauge " + std::to_string(g + 1) + ": spectral analysis failed: " + ex.what());
    }
    RobustZeroCrossing z;
    if (s.crossings.filter)
    {
        z.fLow = s.crossings.lowFactor * fp;
        z.fHigh = s.crossings.highFactor * fp;
        z.hysteresisFraction = s.crossings.hysteresis;
    }
    else
        z.hysteresisFraction = 0;
    r.waves = robustZeroUpCrossing(r.eta, r.dt, z, r.t0);
    return r;
}

double worstConditioning(const std::vector<double>& x, double fa, double fb, double depth, double g)
{
    double worst = 1;
    for (int i = 0; i <= 50; ++i)
    {
        const double f = fa + (fb - fa) * i / 50.0;
        const double k = waveNumber(2 * std::numbers::pi * f, depth, g);
        std::complex<double> S = 0;
        for (double xp : x) S += std::exp(std::complex<double>(0, 2 * k * (xp - x[0])));
        worst = std::min(worst, 1 - std::norm(S) / 9);
    }
    return worst;
}

std::vector<fs::path> runPlotScript(const fs::path& outDir, const std::vector<std::string>& names)
{
    std::vector<fs::path> plots;
    // The script next to the executable (installed copy), else in the source tree.
    fs::path script;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::exists(self.parent_path() / "plotWaves.py")) script = self.parent_path() / "plotWaves.py";
    else script = SWF_PLOT_SCRIPT;
    const char* python = "/usr/bin/python3";
    if (!fs::exists(python))
        std::cout << "\nwarning: " << python << " not found: no plots (the data files are in " << outDir.string() << ")\n";
    else if (script.empty() || !fs::exists(script))
        std::cout << "\nwarning: plotWaves.py not found: no plots\n";
    else if (std::system((std::string(python) + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) != 0)
        std::cout << "\nwarning: matplotlib is missing for " << python
                  << " (etc/installDependencies installs python3-matplotlib): no plots\n";
    else
    {
        std::cout.flush();
        const std::string cmd = std::string(python) + " '" + script.string() + "' '" + outDir.string() + "' 1>&2";
        if (std::system(cmd.c_str()) != 0)
            std::cout << "\nwarning: " << script.string() << " failed: plots may be missing\n";
        for (const std::string& name : names)
            if (fs::exists(outDir / name)) plots.push_back(outDir / name);
    }
    return plots;
}

int runIrregular(const ArgList& args, const CheckedOptions& opt, const fs::path& caseDir)
{
    if (opt.reflectorDistance)
        fatal("-reflectorDistance applies to regular waves only (an irregular record is analysed to its end; the "
              "reflection is separated by the three-gauge method)");
    const IrregularTank tank = readIrregularTank(caseDir);
    const std::vector<std::string> inputs = args.positional("table");
    const std::string input = inputs.empty() ? defaultTable(caseDir).string() : inputs.front();
    const ElevationTable table = input == "-" ? readElevationTable(std::cin, "stdin") : readElevationTableFile(input);
    const std::size_t primary = checkGauge(opt, table);
    if (opt.window && (opt.window->first >= table.t.back() || opt.window->second <= table.t.front()))
        fatal("-window \"" + num(opt.window->first) + " " + num(opt.window->second) + "\": outside the record, which covers t = " +
              num(table.t.front()) + " .. " + num(table.t.back()) + " s");
    if (opt.reflectionGauges)
        for (int g : *opt.reflectionGauges)
            if (std::size_t(g) > table.nGauges())
                fatal("-reflectionGauges: gauge " + std::to_string(g) + " is not in the table (gauges 1 .. " +
                      std::to_string(table.nGauges()) + ")");

    std::cout << std::setprecision(6) << "Irregular record: " << table.source << ", " << table.nGauges() << " gauges, t = "
              << table.t.front() << " .. " << table.t.back() << " s (" << table.size() << " samples)\n"
              << "Tank: d = " << tank.depth << " m (" << tank.depthSource << "), rho = " << tank.rho << " kg/m^3, g = "
              << tank.g << " m/s^2\n";

    std::optional<TargetSpectrum> target;
    if (opt.targetSpectrum) target = readTargetSpectrum(*opt.targetSpectrum);
    else if (const auto found = findTargetSpectrum(caseDir)) target = readTargetSpectrum(*found);

    IrregularSettings settings;
    settings.segments = std::size_t(opt.segments);
    settings.overlap = opt.overlap;
    if (opt.segmentsGiven) settings.maxSegmentPeriods = 0;
    settings.bandLow = opt.band.first;
    settings.bandHigh = opt.band.second;
    settings.crossings = opt.crossings;

    // The peak frequency that sets the band and the windows: the target's, else the
    // primary gauge's whole record.
    double fp = 0;
    std::optional<SpectralParameters> targetParameters;
    if (target)
    {
        const SpectralParameters whole = spectralParameters(target->f, target->S);
        fp = whole.fp;
        targetParameters = spectralParameters(target->f, target->S, settings.bandLow * fp, settings.bandHigh * fp);
        std::cout << "Target spectrum " << target->source << ": " << target->f.size() << " points, f_p = " << fp
                  << " Hz, Hm0 = " << targetParameters->Hm0 << " m over " << settings.bandLow << " .. " << settings.bandHigh
                  << " f_p\n";
    }
    else
    {
        const IrregularGauge whole = analyseIrregularGauge(table, primary, table.t.front(), table.t.back(), 1.0,
                                                           {settings.segments, settings.overlap, 0.0, 0.0, 1e300, ZeroCrossingChoice{.filter = false}});
        fp = whole.parameters.fp;
        std::cout << "No target spectrum (give -targetSpectrum FILE): f_p = " << fp
                  << " Hz from the primary gauge's whole record\n";
    }
    const double Tp = 1 / fp;
    const double kp = waveNumber(2 * std::numbers::pi * fp, tank.depth, tank.g);
    const double cgp = groupCelerity(kp, tank.depth, tank.g);

    auto windowOf = [&](double x) -> std::pair<double, double> {
        if (opt.window) return *opt.window;
        return {std::max(table.t.front(), std::max(0.0, x) / cgp + opt.margin * Tp), table.t.back()};
    };
    std::cout << "Windows: " << (opt.window ? "-window for every gauge" :
                                 "x_g / c_g(f_p) + " + num(opt.margin, 3) + " T_p to the end of the record, c_g(f_p) = " +
                                     num(cgp, 4) + " m/s") << "\n";

    // -- Every gauge --------------------------------------------------------------------------
    std::vector<std::optional<IrregularGauge>> gauges(table.nGauges());
    std::vector<std::string> notes(table.nGauges());
    for (std::size_t g = 0; g < table.nGauges(); ++g)
    {
        const auto [a, b] = windowOf(table.x[g]);
        if (g == primary) gauges[g] = analyseIrregularGauge(table, g, a, b, fp, settings);
        else
            try { gauges[g] = analyseIrregularGauge(table, g, a, b, fp, settings); }
            catch (const FatalError& e) { notes[g] = e.what(); }
    }
    const IrregularGauge& P = *gauges[primary];
    const SpectralParameters& m = P.parameters;
    std::cout << "\nPrimary gauge " << primary + 1 << " at x = " << P.x << " m, " << P.t0 << " .. " << P.t1 << " s, "
              << P.eta.size() << " samples of dt = " << P.dt << " s\n"
              << "    Welch: " << P.spectrum.segments << " segments of " << P.spectrum.segmentLength
              << " samples, periodic Hann window, " << 100 * P.spectrum.overlap << " % overlap, df = " << P.spectrum.df
              << " Hz; band " << m.fLow << " .. " << m.fHigh << " Hz\n"
              << "    Hm0 = " << m.Hm0 << " m, Tp = " << m.Tp << " s (bin " << m.peakBin << ", f = " << m.fp
              << " Hz; parabolic " << m.TpRefined << " s), Tm01 = " << m.Tm01 << " s, Tm02 = " << m.Tm02 << " s\n"
              << "    zero up-crossing (" << settings.crossings.describe("f_p") << "): " << P.waves.count
              << " waves, H1/3 = " << P.waves.significantHeight << " m, Hmax = " << P.waves.maxHeight << " m, Tz = "
              << P.waves.meanPeriod << " s\n";

    // -- Reflection (three gauges) -------------------------------------------------------------
    std::optional<ThreeGaugeReflection> reflection;
    std::array<std::size_t, 3> triple{};
    std::string reflectionNote;
    if (table.nGauges() >= 3)
    {
        if (opt.reflectionGauges)
            for (int i = 0; i < 3; ++i) triple[std::size_t(i)] = std::size_t((*opt.reflectionGauges)[std::size_t(i)] - 1);
        else
        {
            double best = -1;
            const std::size_t n = table.nGauges();
            for (std::size_t a = 0; a < n; ++a)
                for (std::size_t b = a + 1; b < n; ++b)
                    for (std::size_t c = b + 1; c < n; ++c)
                    {
                        if (!gauges[a] || !gauges[b] || !gauges[c]) continue;
                        const std::vector<double> xs = {table.x[a], table.x[b], table.x[c]};
                        if (xs[0] == xs[1] || xs[0] == xs[2] || xs[1] == xs[2]) continue;
                        const double q = worstConditioning(xs, 0.7 * fp, 2 * fp, tank.depth, tank.g);
                        if (q > best) { best = q; triple = {a, b, c}; }
                    }
            if (best < 0) reflectionNote = "no three gauges at different x with values in their windows";
        }
        if (reflectionNote.empty())
        {
            // The common part of the three windows, on one uniform grid.
            double a = -1e300, b = 1e300;
            for (std::size_t g : triple)
            {
                const auto w = windowOf(table.x[g]);
                a = std::max(a, w.first);
                b = std::min(b, w.second);
            }
            try
            {
                std::vector<IrregularGauge> three;
                for (std::size_t g : triple) three.push_back(analyseIrregularGauge(table, g, a, b, fp, settings));
                const std::size_t len = std::min({three[0].eta.size(), three[1].eta.size(), three[2].eta.size()});
                std::vector<std::span<const double>> spans;
                for (const IrregularGauge& G : three) spans.emplace_back(G.eta.data(), len);
                ThreeGaugeOptions o;
                o.segments = settings.segments;
                o.overlap = settings.overlap;
                o.fLow = settings.bandLow * fp;
                o.fHigh = settings.bandHigh * fp;
                reflection = separateIncidentReflectedSpectra(
                    spans, {table.x[triple[0]], table.x[triple[1]], table.x[triple[2]]}, three[0].dt,
                    [&](double f) { return waveNumber(2 * std::numbers::pi * f, tank.depth, tank.g); }, o);
                std::cout << "\nReflection (Mansard & Funke, gauges " << triple[0] + 1 << ", " << triple[1] + 1 << ", "
                          << triple[2] + 1 << " at x = " << table.x[triple[0]] << ", " << table.x[triple[1]] << ", "
                          << table.x[triple[2]] << " m, " << a << " .. " << b << " s): K_r = "
                          << reflection->reflectionCoefficient << ", incident Hm0 = " << reflection->Hm0Incident
                          << " m, reflected Hm0 = " << reflection->Hm0Reflected << " m\n";
                std::size_t left = 0;
                for (std::size_t k = 0; k < reflection->frequency.size(); ++k)
                    if (reflection->frequency[k] >= o.fLow && reflection->frequency[k] <= o.fHigh && !reflection->used[k])
                        ++left;
                if (left)
                    std::cout << "    warning: " << left << " bins of the band left out (gauge spacing near a multiple of "
                              << "half their wavelength)\n";
            }
            catch (const FatalError& e) { reflectionNote = e.what(); }
            catch (const std::invalid_argument& e) { reflectionNote = e.what(); }
        }
        if (!reflectionNote.empty()) std::cout << "\nReflection: skipped: " << reflectionNote << "\n";
    }
    else
        std::cout << "\nReflection: skipped, the three-gauge method needs three gauges\n";

    // -- Table ------------------------------------------------------------------------------------
    std::vector<Row> rows;
    auto t = [&](double SpectralParameters::*p) -> std::optional<double> {
        if (!targetParameters) return std::nullopt;
        return (*targetParameters).*p;
    };
    rows.push_back({"Hm0_m", "Hm0 = 4 sqrt(m0) [m]", t(&SpectralParameters::Hm0), m.Hm0});
    rows.push_back({"Tp_s", "Tp (peak bin) [s]", t(&SpectralParameters::Tp), m.Tp});
    rows.push_back({"TpRefined_s", "Tp (parabola through the peak bins) [s]", t(&SpectralParameters::Tp), m.TpRefined});
    rows.push_back({"Tm01_s", "Tm01 = m0/m1 [s]", t(&SpectralParameters::Tm01), m.Tm01});
    rows.push_back({"Tm02_s", "Tm02 = sqrt(m0/m2) [s]", t(&SpectralParameters::Tm02), m.Tm02});
    // Rayleigh-distributed heights: H1/3 = 4.004 sqrt(m0) ~ Hm0; Rice: Tz = Tm02.
    rows.push_back({"H13_m", "H1/3 zero crossing [m] (target: Hm0)", t(&SpectralParameters::Hm0),
                    P.waves.count ? std::optional<double>(P.waves.significantHeight) : std::nullopt});
    rows.push_back({"Hmax_m", "Hmax zero crossing [m]", std::nullopt,
                    P.waves.count ? std::optional<double>(P.waves.maxHeight) : std::nullopt});
    rows.push_back({"Tz_s", "Tz zero crossing [s] (target: Tm02)", t(&SpectralParameters::Tm02),
                    P.waves.count ? std::optional<double>(P.waves.meanPeriod) : std::nullopt});
    if (reflection)
    {
        rows.push_back({"reflectionCoefficient", "reflection coefficient K_r (Mansard & Funke)", std::nullopt,
                        reflection->reflectionCoefficient});
        rows.push_back({"Hm0Incident_m", "incident Hm0 [m] (Mansard & Funke)", t(&SpectralParameters::Hm0),
                        reflection->Hm0Incident});
    }

    const fs::path outDir = caseDir / "postProcessing" / "waveEnergy" / tableTimeName(input, table.t.front());
    fs::create_directories(outDir);
    auto markdown = [&](std::ostream& os) {
        os << "| quantity | target | measured | error [%] |\n|---|---|---|---|\n";
        for (const Row& r : rows)
            os << "| " << r.label << " | " << formatValue(r.target) << " | " << formatValue(r.measured) << " | "
               << formatValue(r.error(), 3) << " |\n";
    };
    std::cout << "\nIrregular waves (gauge " << primary + 1 << " at x = " << P.x << " m, " << P.t0 << " .. " << P.t1
              << " s)\n\n";
    markdown(std::cout);
    writeAtomically(outDir / "irregular.md", [&](std::ostream& os) {
        os << "# waveEnergy (irregular): " << fs::weakly_canonical(fs::absolute(caseDir)).string() << "\n\nTable "
           << table.source << ", gauge " << primary + 1 << " at x = " << P.x << " m, window " << P.t0 << " .. " << P.t1
           << " s; Welch " << P.spectrum.segments << " x " << P.spectrum.segmentLength << " samples, Hann, "
           << 100 * P.spectrum.overlap << " % overlap.\n\n";
        markdown(os);
    });
    writeAtomically(outDir / "irregular.csv", [&](std::ostream& os) {
        auto field = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? formatValue(v, 12) : std::string(); };
        os << "quantity,target,measured,errorPercent\n";
        for (const Row& r : rows) os << r.key << ',' << field(r.target) << ',' << field(r.measured) << ',' << field(r.error()) << '\n';
    });
    writeAtomically(outDir / "spectrum.dat", [&](std::ostream& os) {
        os << std::setprecision(10) << "# waveEnergy: variance spectrum of gauge " << primary + 1 << " at x = " << P.x
           << " m (Welch, " << P.spectrum.segments << " segments of " << P.spectrum.segmentLength << " samples, Hann, "
           << 100 * P.spectrum.overlap << " % overlap), " << P.t0 << " .. " << P.t1 << " s\n"
           << "# target: " << (target ? target->source : std::string("none (column 3 is 0)")) << "\n"
           << "# f [Hz]  S [m^2/Hz]  S_target [m^2/Hz]\n";
        for (std::size_t k = 0; k < P.spectrum.frequency.size(); ++k)
            os << P.spectrum.frequency[k] << ' ' << P.spectrum.density[k] << ' '
               << (target ? interpolateSpectrum(target->f, target->S, P.spectrum.frequency[k]) : 0.0) << '\n';
    });
    if (!target) fs::remove(outDir / "targetSpectrum.dat");
    else
        writeAtomically(outDir / "targetSpectrum.dat", [&](std::ostream& os) {
            os << std::setprecision(10) << "# target spectrum as read from " << target->source << "\n# f [Hz]  S [m^2/Hz]\n";
            for (std::size_t i = 0; i < target->f.size(); ++i) os << target->f[i] << ' ' << target->S[i] << '\n';
        });
    writeAtomically(outDir / "gauges.dat", [&](std::ostream& os) {
        os << std::setprecision(8) << "# waveEnergy (irregular): every gauge; band " << settings.bandLow << " .. "
           << settings.bandHigh << " f_p, f_p = " << fp << " Hz; '-' = no value\n"
           << "# gauge x t0 t1 waves Hm0 Tp TpRefined Tm01 Tm02 H13 Hmax Tz\n";
        for (std::size_t g = 0; g < table.nGauges(); ++g)
        {
            os << g + 1 << ' ' << table.x[g];
            if (!gauges[g]) { os << " - - - - - - - - - - -  # " << notes[g].substr(0, notes[g].find('\n')) << '\n'; continue; }
            const IrregularGauge& G = *gauges[g];
            const SpectralParameters& q = G.parameters;
            os << ' ' << G.t0 << ' ' << G.t1 << ' ' << G.waves.count << ' ' << q.Hm0 << ' ' << q.Tp << ' ' << q.TpRefined << ' '
               << q.Tm01 << ' ' << q.Tm02 << ' ';
            if (G.waves.count) os << G.waves.significantHeight << ' ' << G.waves.maxHeight << ' ' << G.waves.meanPeriod << '\n';
            else os << "- - -\n";
        }
    });
    if (reflection)
        writeAtomically(outDir / "reflectionSpectrum.dat", [&](std::ostream& os) {
            os << std::setprecision(10) << "# waveEnergy: Mansard & Funke, gauges " << triple[0] + 1 << ' ' << triple[1] + 1
               << ' ' << triple[2] + 1 << "; K_r = " << reflection->reflectionCoefficient << "\n"
               << "# f [Hz]  S_incident [m^2/Hz]  S_reflected [m^2/Hz]  conditioning  used\n";
            for (std::size_t k = 0; k < reflection->frequency.size(); ++k)
                os << reflection->frequency[k] << ' ' << reflection->incident[k] << ' ' << reflection->reflected[k] << ' '
                   << reflection->conditioning[k] << ' ' << (reflection->used[k] ? 1 : 0) << '\n';
        });

    std::vector<fs::path> plots;
    if (!args.found("noPlots"))
    {
        writeAtomically(outDir / "elevation.csv", [&](std::ostream& os) {
            os << std::setprecision(10) << "t,eta\n";
            for (std::size_t i = 0; i < table.size(); ++i)
                if (std::isfinite(table.eta[primary][i])) os << table.t[i] << ',' << table.eta[primary][i] << '\n';
        });
        fs::remove(outDir / "spectrum.csv");
        fs::remove(outDir / "profile.csv");
        writeAtomically(outDir / "plotInfo.csv", [&](std::ostream& os) {
            os << std::setprecision(10) << "key,value\nmode,irregular\nt0," << P.t0 << "\nt1," << P.t1 << "\ngauge,"
               << primary + 1 << "\ngaugeX," << P.x << "\nfp," << fp << "\nHm0," << m.Hm0 << "\nTp," << m.Tp
               << "\ntargetHm0," << (targetParameters ? num(targetParameters->Hm0) : std::string("none")) << "\n";
        });
        plots = runPlotScript(outDir, {"elevation.png", "spectrum.png"});
    }
    std::cout << "\nTable    " << (outDir / "irregular.md").string() << "\n         " << (outDir / "irregular.csv").string()
              << "\nSpectrum " << (outDir / "spectrum.dat").string() << "\nGauges   " << (outDir / "gauges.dat").string() << "\n";
    for (const fs::path& p : plots) std::cout << "Plot     " << p.string() << "\n";
    std::cout << "End\n";
    return 0;
}

} // namespace swf
