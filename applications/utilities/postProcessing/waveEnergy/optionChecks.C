#include "optionChecks.H"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include "error.H"

namespace swf {

namespace fs = std::filesystem;

namespace {

std::string num(double v)
{
    std::ostringstream os;
    os << std::setprecision(6) << v;
    return os.str();
}

[[noreturn]] void refuse(const std::string& option, const std::string& value, const std::string& valid)
{
    fatal("-" + option + " " + value + ": out of range; valid: " + valid);
}

double checkedDouble(const ArgList& args, const std::string& option, double lo, double hi, const std::string& valid)
{
    const double v = args.get<double>(option);
    if (!std::isfinite(v) || v < lo || v > hi) refuse(option, num(v), valid);
    return v;
}

// "a b" (also "a,b" or "a:b") into two finite numbers.
std::pair<double, double> twoNumbers(const std::string& option, const std::string& text, const std::string& valid)
{
    std::string s = text;
    for (char& c : s)
        if (c == ',' || c == ':') c = ' ';
    std::istringstream is(s);
    double a = 0, b = 0;
    std::string rest;
    if (!(is >> a >> b) || (is >> rest) || !std::isfinite(a) || !std::isfinite(b))
        fatal("-" + option + ": expected " + valid + "; got '" + text + "'");
    return {a, b};
}

std::pair<double, double> checkedBand(const std::string& option, const std::string& text)
{
    const std::string valid = "\"lo hi\" in multiples of the fundamental with 0 <= lo < 1 < hi <= 50, e.g. \"0.5 4.5\"";
    const auto [lo, hi] = twoNumbers(option, text, valid);
    if (!(lo >= 0 && lo < 1 && hi > 1 && hi <= 50)) refuse(option, "'" + text + "'", valid);
    return {lo, hi};
}

} // namespace

bool CheckedOptions::irregular(const fs::path& caseDir) const
{
    return irregularFlag || targetSpectrum || findTargetSpectrum(caseDir).has_value();
}

std::optional<fs::path> findTargetSpectrum(const fs::path& caseDir)
{
    const fs::path dir = caseDir / "postProcessing";
    std::vector<fs::path> found;
    std::error_code ec;
    if (fs::is_directory(dir, ec))
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (fs::is_regular_file(e.path() / "targetSpectrum.dat")) found.push_back(e.path() / "targetSpectrum.dat");
    if (found.size() > 1)
    {
        std::string list;
        for (const fs::path& p : found) list += "\n    " + p.string();
        fatal("several target spectra in " + dir.string() + ":" + list + "\nchoose one with -targetSpectrum FILE");
    }
    if (found.empty()) return std::nullopt;
    return found.front();
}

CheckedOptions checkOptions(const ArgList& args)
{
    CheckedOptions o;
    o.gauge = args.get<int>("gauge");
    if (o.gauge < 1) refuse("gauge", std::to_string(o.gauge), "1 .. the number of gauges in the table");
    if (args.found("window"))
    {
        const std::string valid = "two times t0 < t1 in seconds, 0 <= t0, e.g. -window \"3.2 6.4\"";
        const std::string text = args.get<std::string>("window");
        const auto w = twoNumbers("window", text, valid);
        if (!(w.first >= 0 && w.second > w.first)) fatal("-window: expected " + valid + "; got '" + text + "'");
        o.window = w;
    }
    if (args.found("reflectorDistance"))
        o.reflectorDistance = checkedDouble(args, "reflectorDistance", 1e-300, 1e300,
                                            "a distance [m] > 0 from the wavemaker, beyond the primary gauge");
    o.margin = checkedDouble(args, "margin", 0, 100, "0 <= margin <= 100 periods after the ramp and the travel time");
    if (args.found("zeroCrossingBand"))
    {
        const std::string text = args.get<std::string>("zeroCrossingBand");
        if (text == "none") o.crossings.filter = false;
        else std::tie(o.crossings.lowFactor, o.crossings.highFactor) = checkedBand("zeroCrossingBand", text);
    }
    if (args.found("hysteresis"))
    {
        o.crossings.hysteresis = checkedDouble(args, "hysteresis", 0, 1,
                                               "0 <= h <= 1 (a fraction of the band-passed record's standard deviation)");
        if (!o.crossings.filter) fatal("-hysteresis applies to the band-passed record: it cannot go with -zeroCrossingBand none");
    }
    o.irregularFlag = args.found("irregular");
    if (args.found("targetSpectrum"))
    {
        o.targetSpectrum = fs::path(args.get<std::string>("targetSpectrum"));
        if (!fs::is_regular_file(*o.targetSpectrum))
            fatal("-targetSpectrum " + o.targetSpectrum->string() + ": no such file (two columns f [Hz], S [m^2/Hz])");
    }
    auto irregularOnly = [&](const std::string& name) {
        if (!o.irregularOnlyGiven) o.irregularOnlyName = name;
        o.irregularOnlyGiven = true;
    };
    if (args.found("segments"))
    {
        irregularOnly("segments");
        o.segments = args.get<int>("segments");
        o.segmentsGiven = true;
        if (o.segments < 1 || o.segments > 1000) refuse("segments", std::to_string(o.segments), "1 .. 1000 Welch segments");
    }
    if (args.found("overlap"))
    {
        irregularOnly("overlap");
        o.overlap = checkedDouble(args, "overlap", 0, 0.9, "0 <= overlap <= 0.9 (fraction of a Welch segment)");
    }
    if (args.found("band"))
    {
        irregularOnly("band");
        o.band = checkedBand("band", args.get<std::string>("band"));
    }
    if (args.found("reflectionGauges"))
    {
        irregularOnly("reflectionGauges");
        const std::string text = args.get<std::string>("reflectionGauges");
        std::string s = text;
        for (char& c : s)
            if (c == ',') c = ' ';
        std::istringstream is(s);
        std::array<int, 3> g{};
        std::string rest;
        const std::string valid = "three different gauge numbers (1 = the first column), e.g. \"1 2 3\"";
        if (!(is >> g[0] >> g[1] >> g[2]) || (is >> rest)) fatal("-reflectionGauges: expected " + valid + "; got '" + text + "'");
        if (g[0] < 1 || g[1] < 1 || g[2] < 1 || g[0] == g[1] || g[0] == g[2] || g[1] == g[2])
            refuse("reflectionGauges", "'" + text + "'", valid);
        o.reflectionGauges = g;
    }
    return o;
}

std::size_t checkGauge(const CheckedOptions& o, const ElevationTable& table)
{
    if (std::size_t(o.gauge) > table.nGauges())
        fatal("-gauge " + std::to_string(o.gauge) + ": the table has gauges 1 .. " + std::to_string(table.nGauges()) + " (" +
              table.source + ")");
    return std::size_t(o.gauge - 1);
}

void checkRegularOptions(const CheckedOptions& o, const ElevationTable& table, const WaveTank& tank)
{
    if (o.irregularOnlyGiven)
        fatal("-" + o.irregularOnlyName + " applies to irregular records only: add -irregular (or -targetSpectrum FILE)");
    if (o.window && (o.window->first >= table.t.back() || o.window->second <= table.t.front()))
        fatal("-window \"" + num(o.window->first) + " " + num(o.window->second) + "\": outside the record; " + table.source +
              " " + describeRecord(table, tank.period) + ", the window must overlap it");
    const double xg = table.x[checkGauge(o, table)];
    if (o.reflectorDistance && !(*o.reflectorDistance > xg))
        refuse("reflectorDistance", num(*o.reflectorDistance),
               "a distance [m] beyond the primary gauge at x = " + num(xg) + " m");
}

} // namespace swf
