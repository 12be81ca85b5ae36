#include "runTime.H"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>

#include "timeFolders.H"

namespace swf {

namespace {

// OpenFOAM's controlDict keywords that have no meaning here, and what takes their place.
const std::map<std::string, std::string>& openFoamOnly()
{
    static const std::map<std::string, std::string> m{
        {"deltaT", "the step comes from the stability limit, timeStep { CFL ...; } in system/sphSchemes; "
                   "bound it with maxDeltaT"},
        {"adjustTimeStep", "the step always follows the stability limit, timeStep { CFL ...; } in system/sphSchemes"},
        {"maxCo", "the Courant number is timeStep { CFL ...; } in system/sphSchemes"},
        {"maxAlphaCo", "the Courant number is timeStep { CFL ...; } in system/sphSchemes"},
        {"writeFormat", "particles are always written as binary VTK PolyData (.vtp)"},
        {"writePrecision", "particles are always written as binary VTK PolyData (.vtp), in full precision"},
        {"writeCompression", "particles are always written zlib-compressed"},
        {"timeFormat", "time-folder names use the general format with timePrecision digits"},
        {"runTimeModifiable", "the dictionaries are read once, at the start"},
        {"purgeWrite", "every written time is kept"},
        {"graphFormat", "function objects write plain-text tables"},
        {"libs", "the function objects and models are built in"},
    };
    return m;
}

double nameValue(const std::string& name) { return std::strtod(name.c_str(), nullptr); }

} // namespace

RunTime::RunTime(const std::filesystem::path& caseDir, const Dictionary& d)
    : caseDir_(caseDir), controlDictFile_(d.fileName())
{
    // Foreign keywords first: "deltaT" deserves its own hint rather than "did you mean".
    for (const std::string& key : d.keys())
        if (const auto it = openFoamOnly().find(key); it != openFoamOnly().end())
            d.error(key, "OpenFOAM's " + key + " is not used by sphWaveFoam (" + it->second + "): remove it");
    // Unknown keywords before missing ones: "writeIntervall" is a typo, not a missing writeInterval.
    d.checkKeys({"application", "startFrom", "startTime", "stopAt", "endTime", "writeControl", "writeInterval",
                 "timePrecision", "maxDeltaT", "functions"});

    precision_ = d.getOrDefault<int>("timePrecision", 6);
    precisionLine_ = d.lineOf("timePrecision");
    if (precision_ < 1 || precision_ > 17)
        d.error("timePrecision", "must be between 1 and 17 (significant digits of a time-folder name), found " +
                                     std::to_string(precision_));

    const std::string startFrom = d.getWordOrDefault("startFrom", {"startTime", "latestTime"}, "startTime");
    const double configuredStart = d.getOrDefault<double>("startTime", 0.0);
    if (!std::isfinite(configuredStart)) d.error("startTime", "must be a finite number");
    if (startFrom == "latestTime")
    {
        const auto times = listTimes(caseDir);
        if (times.empty())
            d.error("startFrom", "latestTime, but the case " + caseDir.string() + " has no time folder (run "
                                 "blockParticles first)");
        startTime_ = times.back().value;
        startTimeName_ = times.back().name;
    }
    else
    {
        startTime_ = configuredStart;
        startTimeName_ = timeName(startTime_);
        bool found = false;
        for (const auto& t : listTimes(caseDir))
            if (std::abs(t.value - startTime_) <= 1e-12 * std::max(1.0, std::abs(startTime_)))
            {
                startTimeName_ = t.name;
                found = true;
            }
        if (!found)
            d.error("startTime", "no time folder " + startTimeName_ + " in " + caseDir.string() +
                                     " (run blockParticles first, or use startFrom latestTime)");
    }
    d.getWordOrDefault("stopAt", {"endTime"}, "endTime");

    endTime_ = d.get<double>("endTime");
    const double tolStart = 1e-12 * std::max(1.0, std::abs(configuredStart));
    if (!std::isfinite(endTime_) || endTime_ < configuredStart - tolStart ||
        (startFrom == "startTime" && endTime_ <= configuredStart + tolStart))
        d.error("endTime", "must be after startTime " + timeName(configuredStart) + ", found " +
                               toString(Token::makeNumber(endTime_)) + ": nothing would run");

    writeControl_ =
        d.getWordOrDefault("writeControl", {"adjustableRunTime", "runTime", "timeStep"}, "adjustableRunTime");
    writeInterval_ = d.get<double>("writeInterval");
    if (!(writeInterval_ > 0) || !std::isfinite(writeInterval_))
        d.error("writeInterval", "must be positive, found " + toString(Token::makeNumber(writeInterval_)));
    if (writeControl_ == "timeStep" && writeInterval_ != std::floor(writeInterval_))
        d.error("writeInterval", "with writeControl timeStep it counts steps: give a whole number >= 1, found " +
                                     toString(Token::makeNumber(writeInterval_)));
    maxDeltaT_ = d.getOrDefault<double>("maxDeltaT", 1e300);
    if (!(maxDeltaT_ > 0)) d.error("maxDeltaT", "must be positive, found " + toString(Token::makeNumber(maxDeltaT_)));
    d.getOrDefault<std::string>("application", "");

    time_ = startTime_;
    lastWriteName_ = startTimeName_;
    lastWriteValue_ = startTime_;
    lastWriteIndex_ = long(std::floor(startTime_ / writeInterval_ + 1e-9));

    if (writeControl_ != "timeStep")
    {
        const int p = precisionForWriteTimes();
        if (p > 17)
            d.error("writeInterval", toString(Token::makeNumber(writeInterval_)) +
                                         " s is too small to name the write times up to endTime " +
                                         toString(Token::makeNumber(endTime_)) + " s apart, even with 17 digits");
        if (p > precision_)
        {
            const int from = precision_;
            precision_ = p;
            warnPrecision(from, "the write times apart (every " + swf::timeName(writeInterval_, 17) + " s up to " +
                                    swf::timeName(endTime_, 17) + " s)");
        }
    }

    if (startFrom == "latestTime" && !running())
        throw NothingToDo("the latest time " + startTimeName_ + " of " + caseDir.string() +
                          " is at or after endTime " + timeName(endTime_) + " (" + d.fileName() + ":" +
                          std::to_string(d.lineOf("endTime")) + "): nothing to do; raise endTime to continue the run");
}

std::string RunTime::timeName(double t) const { return swf::timeName(t, precision_); }

int RunTime::precisionForWriteTimes() const
{
    // Write times: start, k w in (start, end), end. Consecutive names must differ; the
    // closest pairs lie at the largest times, so a long run checks its first and last
    // write times only (advance() checks every write as it comes).
    const double w = writeInterval_;
    if (!(std::abs(endTime_) / w < 1e15 && std::abs(startTime_) / w < 1e15)) return 18;
    const long kFirst = long(std::floor(startTime_ / w + 1e-9)) + 1;
    const long kLast = std::max(kFirst - 1, long(std::ceil(endTime_ / w - 1e-9)) - 1);
    constexpr long span = 5000;
    std::vector<std::vector<double>> runs(1, std::vector<double>{startTime_});
    for (long k = kFirst; k <= kLast; ++k)
    {
        if (k == kFirst + span && kLast - k >= span)
        {
            k = kLast - span;
            runs.emplace_back();
        }
        runs.back().push_back(double(k) * w);
    }
    runs.back().push_back(endTime_);

    for (int p = precision_; p <= 17; ++p)
    {
        bool apart = true;
        for (const auto& t : runs)
            for (std::size_t i = 1; i < t.size() && apart; ++i)
                apart = t[i] - t[i - 1] <= 1e-12 * std::max(1.0, std::abs(t[i])) ||
                        namesApart(t[i], swf::timeName(t[i], p), t[i - 1], swf::timeName(t[i - 1], p));
        if (apart) return p;
    }
    return 18;
}

bool RunTime::namesApart(double t, const std::string& name, double tPrevious, const std::string& previousName)
{
    const double v = nameValue(name);
    return v != nameValue(previousName) && std::abs(v - t) <= 0.1 * std::abs(t - tPrevious);
}

void RunTime::warnPrecision(int from, const std::string& why) const
{
    std::cerr << "Warning: " << controlDictFile_;
    if (precisionLine_ > 0) std::cerr << ':' << precisionLine_;
    std::cerr << ": timePrecision " << from << " cannot name " << why << ": using timePrecision " << precision_
              << "\n";
}

double RunTime::nextWriteTime() const
{
    return (double(lastWriteIndex_) + 1.0) * writeInterval_;
}

double RunTime::adjustDeltaT(double dt) const
{
    dt = std::min(dt, maxDeltaT_);
    double target = endTime_;
    if (writeControl_ == "adjustableRunTime") target = std::min(target, nextWriteTime());
    const double left = target - time_;
    if (left <= 0) return dt;
    // Stretch the last few steps evenly rather than leave a tiny one.
    const double steps = std::ceil(left / dt * (1 - 1e-9));
    return left / std::max(steps, 1.0);
}

void RunTime::advance(double dt)
{
    const double next = nextWriteTime();
    time_ += dt;
    ++timeIndex_;
    writeNow_ = false;
    const double tol = 1e-9 * writeInterval_;
    if (writeControl_ == "timeStep")
        writeNow_ = timeIndex_ % std::max(1L, long(std::llround(writeInterval_))) == 0;
    else if (time_ >= next - tol)
    {
        writeNow_ = true;
        lastWriteIndex_ = long(std::floor(time_ / writeInterval_ + 1e-6));
        // Snap to the write time so that folder names and restarts are exact.
        if (writeControl_ == "adjustableRunTime" && std::abs(time_ - next) < tol) time_ = next;
    }
    if (!running()) writeNow_ = true;
    if (writeNow_)
    {
        writeNow_ = false;
        requestWrite();
    }
}

void RunTime::requestWrite()
{
    if (writeNow_) return;
    writeNow_ = true;
    // Never two times in one folder: raise the precision (OpenFOAM's Time does the same).
    const int from = precision_;
    while (precision_ < 17 && !namesApart(time_, timeName(), lastWriteValue_, lastWriteName_)) ++precision_;
    if (precision_ != from)
        warnPrecision(from, "the write time " + swf::timeName(time_, 17) + " s apart from the previous one, " +
                                swf::timeName(lastWriteValue_, 17) + " s");
    lastWriteName_ = timeName();
    lastWriteValue_ = time_;
}

void RunTime::setTime(double t, long index)
{
    time_ = t;
    lastWriteValue_ = t;
    timeIndex_ = index;
    lastWriteIndex_ = long(std::floor(t / writeInterval_ + 1e-6));
}

} // namespace swf
