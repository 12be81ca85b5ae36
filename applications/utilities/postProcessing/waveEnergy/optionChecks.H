#pragma once
// The command-line options of waveEnergy, parsed and range-checked in one place before
// any file is read. Every refusal names the option, the value given and the valid range:
//
//   option               valid                                  default
//   -gauge N             1 .. number of gauges in the table     1
//   -window "t0 t1"      0 <= t0 < t1, finite, inside the record automatic
//   -reflectorDistance L finite, beyond the primary gauge       5 lambda
//   -margin P            0 .. 100 periods                       2
//   -zeroCrossingBand    "lo hi", 0 <= lo < 1 < hi <= 50, or none   "0.5 4.5"
//   -hysteresis h        0 .. 1 (of the band-passed std)        0.1
//   -segments N          1 .. 1000 (irregular)                  8, none longer than 10 T_p
//   -overlap r           0 .. 0.9 (irregular)                   0.5
//   -band "lo hi"        0 <= lo < 1 < hi <= 50 (irregular)     "0.5 4.5"
//   -reflectionGauges    "i j k", three different gauges (irregular)   best conditioned
//   -targetSpectrum FILE an existing file (irregular)           postProcessing/*/targetSpectrum.dat
//
// The options that only an irregular analysis uses are refused for a regular one (and
// the regular-only -reflectorDistance for an irregular one), so none is silently ignored.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "argList.H"
#include "elevationTable.H"
#include "waveAnalysis.H"
#include "waveTank.H"

namespace swf {

struct CheckedOptions
{
    int gauge = 1;
    std::optional<std::pair<double, double>> window;
    std::optional<double> reflectorDistance;
    double margin = 2.0;
    ZeroCrossingChoice crossings;
    bool irregularFlag = false;
    std::optional<std::filesystem::path> targetSpectrum;   // given with -targetSpectrum
    int segments = 8;
    bool segmentsGiven = false;
    double overlap = 0.5;
    std::pair<double, double> band{0.5, 4.5};
    std::optional<std::array<int, 3>> reflectionGauges;    // 1-based
    bool irregularOnlyGiven = false;                      // one of -segments -overlap -band -reflectionGauges
    std::string irregularOnlyName;

    // -irregular, a -targetSpectrum, or exactly one postProcessing/*/targetSpectrum.dat.
    bool irregular(const std::filesystem::path& caseDir) const;
};

// Parses and checks what needs no table or tank; FatalError otherwise.
CheckedOptions checkOptions(const ArgList& args);

// The 0-based primary gauge; FatalError when -gauge is beyond the table.
std::size_t checkGauge(const CheckedOptions& o, const ElevationTable& table);

// What needs the table and the tank: -window inside the record, the reflector beyond the
// primary gauge, no irregular-only option.
void checkRegularOptions(const CheckedOptions& o, const ElevationTable& table, const WaveTank& tank);

// The one postProcessing/*/targetSpectrum.dat of the case, if any; FatalError for several.
std::optional<std::filesystem::path> findTargetSpectrum(const std::filesystem::path& caseDir);

} // namespace swf
