#pragma once
// A surface-elevation table as waveGauges and probeWaves write it
// (WaveGauges::writeHeader, then one row "time eta0 eta1 ..." per sample):
//
//   # Surface elevation eta = z* - 0.25 [m], ...
//   # Gauge 0 (0.5 0 0)
//   # Gauge 1 (0.5625 0 0)
//   # Time  eta0  eta1
//   0.0080342 0.0036 0.0035
//
// Reading is strict: a row with a missing or extra column, a value that is not a
// number, or a time that does not increase is a FatalError naming the source and the
// line. "nan" (the solver's "no fluid under the gauge") is read as NaN: whether that
// matters depends on where it lies, which the analysis decides.

#include <iosfwd>
#include <string>
#include <vector>

namespace swf {

struct ElevationTable
{
    std::string source;                        // file name or "stdin", for messages
    std::vector<double> x;                     // gauge positions [m] from "# Gauge g (x y z)"
    std::vector<double> t;                     // sample times [s], strictly increasing
    std::vector<std::vector<double>> eta;      // eta[g][i]: gauge g at t[i] [m]
    std::vector<int> line;                     // line[i]: file line of sample i

    std::size_t nGauges() const { return eta.size(); }
    std::size_t size() const { return t.size(); }
};

ElevationTable readElevationTable(std::istream& is, const std::string& sourceName);
ElevationTable readElevationTableFile(const std::string& file);

} // namespace swf
