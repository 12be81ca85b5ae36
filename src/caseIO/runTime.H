#pragma once
// Run control from system/controlDict, as OpenFOAM's Time:
//
//   application     sphWaveFoam;
//   startFrom       startTime;      // startTime | latestTime
//   startTime       0;
//   stopAt          endTime;
//   endTime         10;
//   writeControl    adjustableRunTime;   // adjustableRunTime (steps shortened to land on
//                                        // write times) | runTime | timeStep
//   writeInterval   0.05;                // seconds, or steps for timeStep
//   timePrecision   6;                   // significant digits of time-folder names
//   maxDeltaT       1;                   // optional upper bound on the step [s]
//   functions       { ... }              // run-time function objects
//
// The step size itself comes from the method's stability limit (system/sphSchemes).

#include <filesystem>
#include <string>

#include "dictionary.H"

namespace swf {

class RunTime
{
public:
    RunTime(const std::filesystem::path& caseDir, const Dictionary& controlDict);

    double startTime() const { return startTime_; }
    const std::string& startTimeName() const { return startTimeName_; }
    double endTime() const { return endTime_; }
    double value() const { return time_; }
    long timeIndex() const { return timeIndex_; }
    std::string timeName() const { return timeName(time_); }
    std::string timeName(double t) const;
    const std::filesystem::path& caseDir() const { return caseDir_; }

    // Is there a step left to take?
    bool running() const { return time_ < endTime_ - 1e-12 * std::max(1.0, std::abs(endTime_)); }

    // The step to take from the stability limit: shortened to land on the next write time
    // (adjustableRunTime) and on endTime, bounded by maxDeltaT.
    double adjustDeltaT(double stableDeltaT) const;

    // Advance the clock by dt; says whether this step ends on a write time.
    void advance(double dt);
    bool writeTime() const { return writeNow_; }
    void requestWrite() { writeNow_ = true; }

    // Restart: continue from time t, step index (as read from the time folder).
    void setTime(double t, long index);

private:
    std::filesystem::path caseDir_;
    std::string writeControl_;
    double startTime_ = 0, endTime_ = 0, writeInterval_ = 0, maxDeltaT_ = 1e300, time_ = 0;
    int precision_ = 6;
    long timeIndex_ = 0;
    bool writeNow_ = false;
    std::string startTimeName_;
    long lastWriteIndex_ = 0;     // for runTime: index of the last write interval passed

    double nextWriteTime() const;
};

} // namespace swf
