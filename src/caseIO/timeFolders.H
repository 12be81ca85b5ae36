#pragma once
// Time folders of a case: 0/, 0.05/, 1.2/ ... named from the time value with a
// fixed significant-digit rule (OpenFOAM's timePrecision), listed and selected.

#include <filesystem>
#include <string>
#include <vector>

namespace swf {

struct TimeFolder
{
    double value = 0;
    std::string name;       // the folder name as found on disk
};

// Name for time t with `precision` significant digits, general format, trailing zeros
// dropped: timeName(3*0.1) == "0.3", timeName(1e-5) == "1e-05", timeName(2) == "2".
std::string timeName(double t, int precision = 6);

// All sub-folders of `caseDir` whose names parse completely as a number, sorted by value.
std::vector<TimeFolder> listTimes(const std::filesystem::path& caseDir);

// Selection as OpenFOAM's -time/-latestTime/-noZero.
struct TimeSelection
{
    std::string ranges;     // "A:B,C,:D,E:" ; empty = all
    bool latestTime = false;
    bool noZero = false;

    // Throws FatalError on a malformed range string ("-time: cannot read '0.x:1' ...").
    std::vector<TimeFolder> select(const std::vector<TimeFolder>& times) const;
};

} // namespace swf
