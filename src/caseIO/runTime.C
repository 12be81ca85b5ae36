#include "runTime.H"

#include <cmath>

#include "timeFolders.H"

namespace swf {

RunTime::RunTime(const std::filesystem::path& caseDir, const Dictionary& d) : caseDir_(caseDir)
{
    precision_ = d.getOrDefault<int>("timePrecision", 6);
    const std::string startFrom = d.getWordOrDefault("startFrom", {"startTime", "latestTime"}, "startTime");
    if (startFrom == "latestTime")
    {
        const auto times = listTimes(caseDir);
        if (times.empty()) fatal(d.fileName() + ": startFrom latestTime, but the case " + caseDir.string() + " has no time folder");
        startTime_ = times.back().value;
        startTimeName_ = times.back().name;
        d.found("startTime");
    }
    else
    {
        startTime_ = d.getOrDefault<double>("startTime", 0.0);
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
    writeControl_ = d.getWordOrDefault("writeControl", {"adjustableRunTime", "runTime", "timeStep"}, "adjustableRunTime");
    writeInterval_ = d.get<double>("writeInterval");
    if (!(writeInterval_ > 0)) d.error("writeInterval", "must be positive");
    maxDeltaT_ = d.getOrDefault<double>("maxDeltaT", 1e300);
    d.getOrDefault<std::string>("application", "");
    d.found("functions");
    time_ = startTime_;
    lastWriteIndex_ = long(std::floor(startTime_ / writeInterval_ + 1e-9));
}

std::string RunTime::timeName(double t) const { return swf::timeName(t, precision_); }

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
}

void RunTime::setTime(double t, long index)
{
    time_ = t;
    timeIndex_ = index;
    lastWriteIndex_ = long(std::floor(t / writeInterval_ + 1e-6));
}

} // namespace swf
