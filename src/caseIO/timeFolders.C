#include "timeFolders.H"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <system_error>

#include "error.H"

namespace swf {

namespace {

// True when the whole of `s` is one finite number (strtod consumes everything).
// Leading blanks, which strtod would skip, are refused, as are "inf" and "nan".
bool parseNumber(const std::string& s, double& value)
{
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
    const char* begin = s.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end != begin + s.size() || errno == ERANGE || !std::isfinite(v)) return false;
    value = v;
    return true;
}

std::string trim(const std::string& s)
{
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

// Times are compared with a relative tolerance so that "-time 0.3" finds the folder
// of 3*0.1 even if someone typed more digits than the folder name has.
constexpr double relTol = 1e-12;
double tol(double v) { return relTol * std::abs(v); }

struct Range
{
    bool hasLower = false, hasUpper = false;
    double lower = 0, upper = 0;

    bool contains(double t) const
    {
        if (hasLower && t < lower - tol(lower)) return false;
        if (hasUpper && t > upper + tol(upper)) return false;
        return true;
    }
};

[[noreturn]] void badRange(const std::string& item, const std::string& ranges)
{
    fatal("-time: cannot read '" + item + "' in '" + ranges
          + "'; expected a comma-separated list of times and ranges, e.g. '0.5', '0:1' (from 0 to 1"
            " inclusive), ':1' (up to 1), '1:' (from 1 on), or '0:0.5,1,2:'");
}

std::vector<Range> parseRanges(const std::string& ranges)
{
    std::vector<Range> result;
    std::size_t start = 0;
    while (true)
    {
        const std::size_t comma = ranges.find(',', start);
        const std::string item = trim(ranges.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (item.empty()) badRange(item, ranges);

        Range r;
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos)
        {
            double v;
            if (!parseNumber(item, v)) badRange(item, ranges);
            r.hasLower = r.hasUpper = true;
            r.lower = r.upper = v;
        }
        else
        {
            if (item.find(':', colon + 1) != std::string::npos) badRange(item, ranges);
            const std::string a = trim(item.substr(0, colon));
            const std::string b = trim(item.substr(colon + 1));
            if (a.empty() && b.empty()) badRange(item, ranges);
            if (!a.empty())
            {
                if (!parseNumber(a, r.lower)) badRange(item, ranges);
                r.hasLower = true;
            }
            if (!b.empty())
            {
                if (!parseNumber(b, r.upper)) badRange(item, ranges);
                r.hasUpper = true;
            }
            if (r.hasLower && r.hasUpper && r.lower > r.upper) badRange(item, ranges);
        }
        result.push_back(r);

        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return result;
}

} // namespace

std::string timeName(double t, int precision)
{
    if (t == 0) t = 0;   // no "-0"
    std::ostringstream os;
    os << std::setprecision(precision) << t;
    return os.str();
}

std::vector<TimeFolder> listTimes(const std::filesystem::path& caseDir)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::directory_iterator it(caseDir, ec);
    if (ec) fatal("cannot open case directory '" + caseDir.string() + "': " + ec.message());

    std::vector<TimeFolder> times;
    for (const fs::directory_entry& entry : it)
    {
        std::error_code dec;
        if (!entry.is_directory(dec)) continue;
        // "0.05.tmp" and "0.05.old.1234" (see atomicFile.H) do not parse and are skipped.
        const std::string name = entry.path().filename().string();
        double value;
        if (parseNumber(name, value)) times.push_back({value, name});
    }
    std::sort(times.begin(), times.end(), [](const TimeFolder& a, const TimeFolder& b) {
        return a.value != b.value ? a.value < b.value : a.name < b.name;
    });
    return times;
}

// As OpenFOAM's timeSelector: -time ranges and -latestTime add up (union); with
// neither, every time is selected; -noZero then removes time 0 in every case.
std::vector<TimeFolder> TimeSelection::select(const std::vector<TimeFolder>& times) const
{
    const std::vector<Range> parsed = trim(ranges).empty() ? std::vector<Range>{} : parseRanges(ranges);
    const bool all = parsed.empty() && !latestTime;

    std::vector<bool> chosen(times.size(), all);
    for (std::size_t i = 0; i < times.size(); ++i)
        for (const Range& r : parsed)
            if (r.contains(times[i].value)) chosen[i] = true;

    if (latestTime && !times.empty())
    {
        // The latest by value, whatever order the caller's list has.
        std::size_t last = 0;
        for (std::size_t i = 1; i < times.size(); ++i)
            if (times[i].value >= times[last].value) last = i;
        chosen[last] = true;
    }

    std::vector<TimeFolder> result;
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        if (!chosen[i]) continue;
        if (noZero && times[i].value == 0) continue;
        result.push_back(times[i]);
    }
    return result;
}

} // namespace swf
