#include "waveAnalysis.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "bandPass.H"
#include "dispersion.H"
#include "error.H"
#include "resample.H"
#include "stokes.H"
#include "timeFolders.H"
#include "window.H"

namespace swf {

namespace {

std::string num(double v, int digits = 4)
{
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

double medianStep(const ElevationTable& T) { return T.size() >= 2 ? medianTimeStep(T.t) : 0.0; }

} // namespace

std::filesystem::path defaultTable(const std::filesystem::path& caseDir)
{
    const std::filesystem::path dir = caseDir / "postProcessing" / "gauges";
    const std::vector<TimeFolder> starts = std::filesystem::is_directory(dir) ? listTimes(dir) : std::vector<TimeFolder>{};
    if (starts.empty())
        fatal("no elevation table given and none in " + dir.string() +
              "/<time>/surfaceElevation.dat: give a file, or '-' for stdin (probeWaves -stdout | waveEnergy -)");
    return dir / starts.back().name / "surfaceElevation.dat";
}

std::string describeRecord(const ElevationTable& T, double period)
{
    const double a = T.t.front(), b = T.t.back();
    return "covers t = " + num(a) + " .. " + num(b) + " s (" + std::to_string(T.size()) + " samples, " +
           num((b - a) / period, 3) + " periods of " + num(period) + " s)";
}

WindowChoice chooseWindow(const WaveTank& tank, double xGauge, double reflectorDistance, double marginPeriods,
                          double tEnd, const std::optional<std::pair<double, double>>& given)
{
    WindowChoice w;
    if (given)
    {
        w.automatic = false;
        w.t0 = given->first;
        w.t1 = std::min(given->second, tEnd);
        w.valid = w.t1 - w.t0 >= minimumPeriods * tank.period * (1 - 1e-9);
        w.reason = "-window " + num(given->first) + " " + num(given->second) + " s from the command line" +
                   (given->second > tEnd ? " (clipped to the end of the record, " + num(tEnd) + " s)" : "") + "; " +
                   num((w.t1 - w.t0) / tank.period, 3) + " periods";
        return w;
    }
    if (!(reflectorDistance > xGauge))
        fatal("the gauge at x = " + num(xGauge) + " m is not between the wavemaker and the reflector at " +
              num(reflectorDistance) + " m (-reflectorDistance)");
    const AnalysisWindow a = analysisWindow(xGauge, tank.groupCelerity, tank.period, tank.rampDuration,
                                            reflectorDistance, marginPeriods, tEnd, minimumPeriods);
    w.t0 = a.t0;
    w.t1 = a.t1;
    w.valid = a.valid;
    w.reason = a.reason;
    return w;
}

std::string ZeroCrossingChoice::describe(const std::string& reference) const
{
    if (!filter) return "every up-crossing of the samples as written";
    return "band-pass " + num(lowFactor, 3) + " .. " + num(highFactor, 3) + " " + reference + ", hysteresis " + num(hysteresis, 3) +
           " sigma";
}

GaugeResult analyseGauge(const ElevationTable& T, std::size_t g, double t0, double t1, double period,
                         const ZeroCrossingChoice& crossings)
{
    if (g >= T.nGauges())
        fatal(T.source + ": no gauge " + std::to_string(g + 1) + ": the table has " + std::to_string(T.nGauges()));
    GaugeResult r;
    r.gauge = g;
    r.x = T.x[g];
    auto tooShort = [&](const std::string& why) {
        fatal(T.source + " " + describeRecord(T, period) + ", but the analysis window for gauge " + std::to_string(g + 1) +
              " (x = " + num(r.x) + " m) needs t0 = " + num(t0) + " s to t1 = " + num(t1) +
              " s, at least " + num(minimumPeriods) + " whole periods (T = " + num(period) + " s) from t0: " + why +
              ". Run longer, or give -window \"t0 t1\"");
    };
    if (T.size() < 4) tooShort("fewer than 4 samples");
    const double dt = medianStep(T);
    // Raw samples that the window uses (one step of margin on each side for the resampling).
    const auto lo = std::lower_bound(T.t.begin(), T.t.end(), t0 - dt) - T.t.begin();
    const auto hi = std::upper_bound(T.t.begin(), T.t.end(), t1 + dt) - T.t.begin();
    if (hi - lo < 4) tooShort("no samples there");
    const std::vector<double>& e = T.eta[g];
    for (auto i = lo; i < hi; ++i)
        if (!std::isfinite(e[std::size_t(i)]))
            fatal(T.source + ":" + std::to_string(T.line[std::size_t(i)]) + ": gauge " + std::to_string(g + 1) +
                  " (eta" + std::to_string(g) + ", x = " + num(r.x) + " m) is NaN at t = " + num(T.t[std::size_t(i)], 6) +
                  " s, inside the analysis window " + num(t0) + " .. " + num(t1) +
                  " s: no fluid under the gauge; move the gauge or choose another -window");
    const std::span<const double> ts(T.t.data() + lo, std::size_t(hi - lo)), es(e.data() + lo, std::size_t(hi - lo));
    const UniformSeries u = resampleUniform(ts, es, dt);
    std::vector<double> tu(u.values.size());
    for (std::size_t i = 0; i < tu.size(); ++i) tu[i] = u.time(i);
    const IndexRange range = trimToWholePeriods(tu, t0, t1, period);
    if (range.periods < minimumPeriods || range.size() < 4)
        tooShort("the record gives " + num(std::max(0.0, std::min(t1, T.t.back()) - std::max(t0, T.t.front())) / period, 3) +
                 " periods there");
    r.dt = u.dt;
    r.periods = range.periods;
    r.t.assign(tu.begin() + long(range.begin), tu.begin() + long(range.end));
    r.eta.assign(u.values.begin() + long(range.begin), u.values.begin() + long(range.end));
    r.t0 = r.t.front();
    r.t1 = r.t0 + r.periods * period;
    try
    {
        r.dominant = dominantFrequency(r.eta, r.dt);
        r.harmonics = harmonicAmplitudes(r.eta, r.dt, 3);
    }
    catch (const std::invalid_argument& ex)
    {
        fatal(T.source + ": gauge " + std::to_string(g + 1) + ": spectral analysis failed: " + ex.what());
    }
    // Every up-crossing of the samples as written (no interpolation onto the uniform grid,
    // which would clip the crests by up to (pi dt/T)^2/2 of the amplitude).
    const auto b = std::lower_bound(T.t.begin(), T.t.end(), r.t0 - 1e-12 * period) - T.t.begin();
    const auto c = std::lower_bound(T.t.begin(), T.t.end(), r.t1 - 1e-12 * period) - T.t.begin();
    r.rawWaves = zeroUpCrossing(std::span<const double>(T.t.data() + b, std::size_t(c - b)),
                                std::span<const double>(e.data() + b, std::size_t(c - b)), true);
    r.waves = r.rawWaves;
    if (crossings.filter)
    {
        // Two periods on each side (finite samples only) keep the band-pass's end effects
        // out of the window; cubic resampling keeps the crests (O(dt^4)).
        auto lo2 = std::lower_bound(T.t.begin(), T.t.end(), r.t0 - 2 * period) - T.t.begin();
        auto hi2 = std::upper_bound(T.t.begin(), T.t.end(), r.t1 + 2 * period) - T.t.begin();
        for (auto i = b; i-- > lo2;)
            if (!std::isfinite(e[std::size_t(i)])) { lo2 = i + 1; break; }
        for (auto i = c; i < hi2; ++i)
            if (!std::isfinite(e[std::size_t(i)])) { hi2 = i; break; }
        const UniformSeries wide = resampleUniformCubic(std::span<const double>(T.t.data() + lo2, std::size_t(hi2 - lo2)),
                                                        std::span<const double>(e.data() + lo2, std::size_t(hi2 - lo2)), dt);
        const double f1 = r.harmonics.fundamental;
        const std::vector<double> y = bandPass(wide.values, wide.dt, crossings.lowFactor * f1, crossings.highFactor * f1);
        std::size_t i0 = 0, i1 = 0;
        for (std::size_t i = 0; i < y.size(); ++i)
        {
            if (wide.time(i) < r.t0 - 1e-9 * period) i0 = i + 1;
            if (wide.time(i) < r.t1 - 1e-9 * period) i1 = i + 1;
        }
        const std::span<const double> inside(y.data() + i0, i1 - i0);
        double mean = 0, var = 0;
        for (double v : inside) mean += v;
        mean /= double(std::max<std::size_t>(inside.size(), 1));
        for (double v : inside) var += (v - mean) * (v - mean);
        const double sigma = inside.size() > 1 ? std::sqrt(var / double(inside.size() - 1)) : 0.0;
        r.waves = zeroUpCrossing(inside, wide.dt, true, wide.time(i0), crossings.hysteresis * sigma);
    }
    if (r.waves.count == 0)
        fatal(T.source + ": gauge " + std::to_string(g + 1) + " (x = " + num(r.x) + " m): no complete wave (two zero " +
              "up-crossings) in " + num(r.t0) + " .. " + num(r.t1) + " s");
    return r;
}

const char* toString(GaugeWindow w)
{
    switch (w)
    {
        case GaugeWindow::own: return "own";
        case GaugeWindow::given: return "given";
        case GaugeWindow::primary: return "primary";
    }
    return "?";
}

std::vector<DecayRow> decayAlongTank(const ElevationTable& T, const WaveTank& tank, double reflectorDistance,
                                     double marginPeriods, const WindowChoice& fallback,
                                     const ZeroCrossingChoice& crossings)
{
    std::vector<DecayRow> rows;
    for (std::size_t g = 0; g < T.nGauges(); ++g)
    {
        DecayRow row;
        row.gauge = g;
        row.x = T.x[g];
        double t0 = fallback.t0, t1 = fallback.t1;
        if (fallback.automatic && row.x >= 0 && row.x < reflectorDistance)
        {
            const WindowChoice own = chooseWindow(tank, row.x, reflectorDistance, marginPeriods, T.t.back(), std::nullopt);
            if (own.valid) { t0 = own.t0; t1 = own.t1; row.note = "own window"; }
            else { row.note = "primary gauge's window (own window too short)"; row.window = GaugeWindow::primary; }
        }
        else
        {
            row.note = fallback.automatic ? "primary gauge's window" : "-window";
            row.window = fallback.automatic ? GaugeWindow::primary : GaugeWindow::given;
        }
        try
        {
            const GaugeResult r = analyseGauge(T, g, t0, t1, tank.period, crossings);
            row.height = r.measuredHeight();
            row.firstHarmonic = r.harmonics.amplitude.at(0);
            row.significantHeight = r.waves.significantHeight;
            row.maxHeight = r.waves.maxHeight;
            row.t0 = r.t0;
            row.t1 = r.t1;
            row.periods = r.periods;
            row.waves = r.waves.count;
        }
        catch (const FatalError& e)
        {
            row.t0 = t0;
            row.t1 = t1;
            const std::string what = e.what();
            row.note = what.find(" is NaN at t = ") != std::string::npos ? "no value in the window: no fluid under the gauge"
                                                                          : what;
        }
        rows.push_back(row);
    }
    std::stable_sort(rows.begin(), rows.end(), [](const DecayRow& a, const DecayRow& b) { return a.x < b.x; });
    const DecayRow* first = nullptr;
    for (const DecayRow& r : rows)
        if (r.height) { first = &r; break; }
    if (first && *first->height > 0)
    {
        const double h0 = *first->height;
        for (DecayRow& r : rows)
            if (r.height) r.ratio = *r.height / h0;
    }
    return rows;
}

DecayFit fitDecay(const std::vector<DecayRow>& rows, double wavelength)
{
    DecayFit fit;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const DecayRow& r : rows)
    {
        if (!r.height || !(*r.height > 0) || r.window == GaugeWindow::primary) continue;
        fit.gauges.push_back(r.gauge);
        const double y = std::log(*r.height);
        sx += r.x;
        sy += y;
        sxx += r.x * r.x;
        sxy += r.x * y;
    }
    const double n = double(fit.gauges.size());
    const double det = n * sxx - sx * sx;
    if (fit.gauges.size() < 2 || !(det > 1e-12 * std::max(1.0, sxx * n)))
    {
        fit.note = "needs H at two gauges at different x on windows of the same rule (own automatic, or -window)";
        return fit;
    }
    fit.alpha = -(n * sxy - sx * sy) / det;
    fit.perWavelength = 1 - std::exp(-fit.alpha * wavelength);
    fit.ok = true;
    return fit;
}

void writeGaugesDat(std::ostream& os, const std::vector<DecayRow>& rows, const DecayFit& fit, const WaveTank& tank)
{
    auto field = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? formatValue(v, 8) : std::string("-"); };
    os << "# waveEnergy: wave height at every gauge (zero up-crossing, " << "target H = " << formatValue(tank.waveHeight, 8)
       << " m, lambda = " << formatValue(tank.wavelength, 8) << " m)\n"
       << "# window: own = the gauge's automatic window, given = -window, primary = the primary gauge's "
       << "(its own too short; not in the decay fit); '-' = no value (see decay.csv's note)\n"
       << "# gauge x xOverLambda t0 t1 periods waves H HoverTarget HoverFirst H13 Hmax a1 window\n";
    for (const DecayRow& r : rows)
    {
        std::optional<double> overTarget;
        if (r.height) overTarget = *r.height / tank.waveHeight;
        os << r.gauge + 1 << ' ' << formatValue(r.x, 8) << ' ' << formatValue(r.x / tank.wavelength, 6) << ' '
           << formatValue(r.t0, 8) << ' ' << formatValue(r.t1, 8) << ' ' << r.periods << ' ' << r.waves << ' '
           << field(r.height) << ' ' << field(overTarget) << ' ' << field(r.ratio) << ' ' << field(r.significantHeight)
           << ' ' << field(r.maxHeight) << ' ' << field(r.firstHarmonic) << ' ' << toString(r.window) << '\n';
    }
    if (fit.ok)
    {
        os << "# decayPerWavelength " << formatValue(fit.perWavelength, 6) << " alpha " << formatValue(fit.alpha, 6)
           << " 1/m (fit of ln H over gauges";
        for (std::size_t g : fit.gauges) os << ' ' << g + 1;
        os << ")\n";
    }
    else
        os << "# decayPerWavelength - (" << fit.note << ")\n";
}

WindowEnergy windowEnergy(const std::vector<ParticleEnergy>& frames, std::span<const double> eta, double rho, double g)
{
    WindowEnergy e;
    e.frames = frames.size();
    for (const ParticleEnergy& f : frames)
    {
        e.kinetic += f.kinetic;
        e.potentialInitialHeight += f.potential;
    }
    if (!frames.empty())
    {
        e.kinetic /= double(frames.size());
        e.potentialInitialHeight /= double(frames.size());
    }
    if (!eta.empty())
    {
        const double mean = std::accumulate(eta.begin(), eta.end(), 0.0) / double(eta.size());
        double var = 0;
        for (double v : eta) var += (v - mean) * (v - mean);
        e.potentialGauge = 0.5 * rho * g * var / double(eta.size());
    }
    return e;
}

std::optional<std::pair<std::size_t, std::size_t>> reflectionGauges(const std::vector<double>& x, double wavelength)
{
    if (x.size() < 2) return std::nullopt;
    auto nearest = [&](double target, std::optional<std::size_t> exclude) {
        std::size_t best = x.size();
        for (std::size_t g = 0; g < x.size(); ++g)
        {
            if (exclude && (g == *exclude || x[g] == x[*exclude])) continue;
            if (best == x.size() || std::abs(x[g] - target) < std::abs(x[best] - target)) best = g;
        }
        return best;
    };
    const std::size_t g1 = nearest(2.0 * wavelength, std::nullopt);
    const std::size_t g2 = nearest(2.25 * wavelength, g1);
    if (g2 == x.size()) return std::nullopt;
    return std::make_pair(g1, g2);
}

ReflectionResult reflectionFromTable(const ElevationTable& T, std::size_t g1, std::size_t g2, double t0, double t1,
                                     double period, double frequency, const WaveTank& tank)
{
    ReflectionResult r;
    r.g1 = g1;
    r.g2 = g2;
    try
    {
        // The same uniform samples for both: analyseGauge resamples each on the same grid.
        const GaugeResult a = analyseGauge(T, g1, t0, t1, period);
        const GaugeResult b = analyseGauge(T, g2, t0, t1, period);
        if (a.eta.size() != b.eta.size() || a.t0 != b.t0)
        {
            r.note = "the two gauge series are not simultaneous";
            return r;
        }
        const double k = waveNumber(2 * M_PI * frequency, tank.depth, tank.g);
        r.analysis = separateIncidentReflected(a.eta, b.eta, a.dt, k, T.x[g2] - T.x[g1], frequency);
        r.t0 = a.t0;
        r.t1 = a.t1;
        r.ok = true;
        r.note = r.analysis.warning;
    }
    catch (const FatalError& e)
    {
        r.note = e.what();
    }
    catch (const std::invalid_argument& e)
    {
        r.note = e.what();
    }
    return r;
}

std::optional<double> TableRow::errorPercent() const
{
    if (!theory || !sph || !std::isfinite(*theory) || !std::isfinite(*sph) || *theory == 0) return std::nullopt;
    return 100.0 * (*sph - *theory) / *theory;
}

std::vector<TableRow> makeTable1(const Table1Input& in)
{
    const WaveTank& w = in.tank;
    const double Hm = in.measuredHeight;
    const double Et = linearEnergyDensity(w.waveHeight, w.rho, w.g);
    const double Em = linearEnergyDensity(Hm, w.rho, w.g);
    std::vector<TableRow> rows;
    rows.push_back({"frequency_Hz", "frequency f [Hz]", w.frequency, in.measuredFrequency});
    rows.push_back({"amplitude_m", "amplitude xi_a = H/2 [m]", 0.5 * w.waveHeight, 0.5 * Hm});
    rows.push_back({"waveHeight_m", "wave height H [m]", w.waveHeight, Hm});
    // Eq. 22's kinetic part from the particles and its potential part from the gauge
    // (windowEnergy: the settled column's offset cancels).
    rows.push_back({"energy_J_m2", "energy E [J/m^2]: rho g H^2/8 (target H) vs particles (eq. 22, potential from the gauge)",
                    Et, in.particleEnergy});
    rows.push_back({"energyMeasuredH_J_m2",
                    "energy E [J/m^2]: rho g H^2/8 (measured H) vs particles (eq. 22, potential from the gauge)", Em,
                    in.particleEnergy});
    // Equipartition: a progressive linear wave has as much kinetic energy as potential, so
    // 2 x kinetic measures E without the potential part's reference heights, which the
    // settling of the particle column shifts by more than the wave's own potential energy.
    std::optional<double> twiceKinetic;
    if (in.particleKinetic) twiceKinetic = 2 * *in.particleKinetic;
    rows.push_back({"energyKinetic_J_m2", "energy E [J/m^2]: rho g H^2/8 (target H) vs 2 x kinetic of the particles", Et,
                    twiceKinetic});
    // The same against the measured H: whether the energy the particles carry is that of
    // the wave the gauge sees (the comparison the paper's Table 1 makes).
    rows.push_back({"energyKineticMeasuredH_J_m2",
                    "energy E [J/m^2]: rho g H^2/8 (measured H) vs 2 x kinetic of the particles", Em, twiceKinetic});
    rows.push_back({"secondHarmonic_m", "second harmonic a2 [m]: Stokes 2nd order (measured amplitude) vs fit",
                    stokesSecondHarmonicAmplitude(0.5 * Hm, w.k, w.depth), in.measuredSecondHarmonic});
    for (TableRow& r : rows)
    {
        if (r.theory && !std::isfinite(*r.theory)) r.theory.reset();
        if (r.sph && !std::isfinite(*r.sph)) r.sph.reset();
    }
    return rows;
}

std::string formatValue(const std::optional<double>& v, int digits)
{
    if (!v || !std::isfinite(*v)) return "-";
    std::ostringstream os;
    os << std::setprecision(digits) << *v;
    return os.str();
}

void writeTable1Markdown(std::ostream& os, const std::vector<TableRow>& rows)
{
    os << "| quantity | theory | this run (SPH) | error [%] |\n|---|---|---|---|\n";
    for (const TableRow& r : rows)
    {
        const auto e = r.errorPercent();
        os << "| " << r.label << " | " << formatValue(r.theory) << " | " << formatValue(r.sph) << " | "
           << formatValue(e, 3) << " |\n";
    }
}

void writeTable1Csv(std::ostream& os, const std::vector<TableRow>& rows)
{
    // Missing values are empty fields, never NaN.
    auto field = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? formatValue(v, 12) : std::string(); };
    os << "quantity,theory,sph,errorPercent\n";
    for (const TableRow& r : rows)
        os << r.key << ',' << field(r.theory) << ',' << field(r.sph) << ',' << field(r.errorPercent()) << '\n';
}

void writeDecayCsv(std::ostream& os, const std::vector<DecayRow>& rows)
{
    auto field = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? formatValue(v, 10) : std::string(); };
    os << "gauge,x,H,HoverFirst,t0,t1,waves,note\n";
    for (const DecayRow& r : rows)
    {
        std::string note = r.note;
        std::replace(note.begin(), note.end(), '"', '\'');
        std::replace(note.begin(), note.end(), '\n', ' ');
        os << r.gauge + 1 << ',' << formatValue(r.x, 10) << ',' << field(r.height) << ',' << field(r.ratio) << ','
           << formatValue(r.t0, 10) << ',' << formatValue(r.t1, 10) << ',' << r.waves << ",\"" << note << "\"\n";
    }
}

std::string tableTimeName(const std::string& input, double firstTime)
{
    if (!input.empty() && input != "-")
    {
        const std::string parent = std::filesystem::path(input).parent_path().filename().string();
        if (!parent.empty())
        {
            char* end = nullptr;
            std::strtod(parent.c_str(), &end);
            if (end && *end == '\0') return parent;
        }
    }
    return timeName(firstTime);
}

} // namespace swf
