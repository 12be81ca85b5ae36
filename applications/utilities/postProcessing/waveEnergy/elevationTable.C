#include "elevationTable.H"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "error.H"

namespace swf {

namespace {

std::vector<std::string> words(const std::string& s)
{
    std::istringstream is(s);
    std::vector<std::string> w;
    for (std::string x; is >> x;) w.push_back(x);
    return w;
}

// A number, all of the word; "nan" accepted (NaN), anything else not.
bool toNumber(const std::string& w, double& v)
{
    const char* begin = w.c_str();
    char* end = nullptr;
    errno = 0;
    v = std::strtod(begin, &end);
    if (end == begin || *end != '\0') return false;
    if (std::isinf(v)) return false;
    return true;
}

} // namespace

ElevationTable readElevationTable(std::istream& is, const std::string& sourceName)
{
    ElevationTable T;
    T.source = sourceName;
    int nColumns = -1;             // from "# Time eta0 ..." (time included)
    std::string text;
    int lineNo = 0;
    auto where = [&](int l) { return sourceName + ":" + std::to_string(l) + ": "; };
    while (std::getline(is, text))
    {
        ++lineNo;
        if (!text.empty() && text.back() == '\r') text.pop_back();
        const std::size_t first = text.find_first_not_of(" \t");
        if (first == std::string::npos) continue;
        if (text[first] == '#')
        {
            const std::vector<std::string> w = words(text.substr(first + 1));
            if (w.size() >= 3 && w[0] == "Gauge")
            {
                // "Gauge g (x y z)"
                const std::size_t open = text.find('('), close = text.find(')');
                double x = 0;
                std::string xs = open != std::string::npos && close != std::string::npos && close > open
                                     ? words(text.substr(open + 1, close - open - 1)).at(0)
                                     : std::string();
                if (xs.empty() || !toNumber(xs, x) || !std::isfinite(x))
                    fatal(where(lineNo) + "cannot read the gauge position in '" + text + "' (expected '# Gauge N (x y z)')");
                T.x.push_back(x);
            }
            else if (!w.empty() && w[0] == "Time")
                nColumns = int(w.size());
            continue;
        }
        const std::vector<std::string> w = words(text);
        if (nColumns < 0)
        {
            if (T.x.empty())
                fatal(where(lineNo) + "data before the header: the table needs the '# Gauge N (x 0 0)' and '# Time eta0 ...' "
                      "lines that waveGauges and probeWaves write");
            nColumns = int(T.x.size()) + 1;
        }
        if (T.eta.empty())
        {
            if (nColumns < 2) fatal(where(lineNo) + "the header names no gauge column");
            if (!T.x.empty() && int(T.x.size()) != nColumns - 1)
                fatal(sourceName + ": the header lists " + std::to_string(T.x.size()) + " gauge positions but " +
                      std::to_string(nColumns - 1) + " eta columns");
            if (T.x.empty())
                fatal(sourceName + ": no '# Gauge N (x 0 0)' header lines: the gauge positions are unknown");
            T.eta.resize(std::size_t(nColumns - 1));
        }
        if (int(w.size()) != nColumns)
            fatal(where(lineNo) + std::to_string(w.size()) + " value" + (w.size() == 1 ? "" : "s") + ", but the header has " +
                  std::to_string(nColumns) + " columns (time and " + std::to_string(nColumns - 1) + " gauges)" +
                  (int(w.size()) < nColumns ? ": a column is missing" : ": too many columns"));
        std::vector<double> v(w.size());
        for (std::size_t c = 0; c < w.size(); ++c)
            if (!toNumber(w[c], v[c]))
                fatal(where(lineNo) + "column " + std::to_string(c + 1) + " ('" + w[c] + "', " +
                      (c == 0 ? std::string("time") : "eta" + std::to_string(c - 1)) + ") is not a number");
        if (!std::isfinite(v[0])) fatal(where(lineNo) + "the time is not a number");
        if (!T.t.empty() && !(v[0] > T.t.back()))
        {
            std::ostringstream m;
            m.precision(10);
            m << where(lineNo) << "time " << v[0] << " does not increase (previous " << T.t.back() << " at line "
              << T.line.back() << "); a restarted run writes a new folder per start time: analyse one, or join them";
            fatal(m.str());
        }
        T.t.push_back(v[0]);
        T.line.push_back(lineNo);
        for (std::size_t g = 0; g < T.eta.size(); ++g) T.eta[g].push_back(v[g + 1]);
    }
    if (T.t.empty()) fatal(sourceName + ": no data rows");
    return T;
}

ElevationTable readElevationTableFile(const std::string& file)
{
    std::ifstream is(file);
    if (!is) fatal("cannot open the elevation table " + file);
    return readElevationTable(is, file);
}

} // namespace swf
