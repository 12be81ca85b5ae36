#pragma once
// Run control from system/controlDict, as OpenFOAM's Time:
//
//   application     sphWaveFoam;
//   startFrom       startTime;      // startTime | latestTime
//   startTime       0;
//   stopAt          endTime;
//   endTime         10;                  // after startTime
//   writeControl    adjustableRunTime;   // adjustableRunTime (steps shortened to land on
//                                        // write times) | runTime | timeStep
//   writeInterval   0.05;                // seconds, or a whole number of steps for timeStep
//   timePrecision   6;                   // significant digits of time-folder names (1 to 17)
//   maxDeltaT       1;                   // optional upper bound on the step [s]
//   functions       { ... }              // run-time function objects
//
// The step size itself comes from the method's stability limit (system/sphSchemes).
// Every other keyword is refused ("did you mean"); OpenFOAM's deltaT, writeFormat, ...
// are refused with what takes their place here.
//
// Two written times never share a folder name: when timePrecision is too small to tell
// the write times apart (timePrecision 1, writeInterval 0.02), the precision is raised
// to the smallest that does, with a warning, as OpenFOAM does; with writeControl timeStep
// (write times not known in advance) the same is done at the write that needs it. A
// name must also stand for its time, to a tenth of the spacing of the writes (folder 0.1
// never holds t = 0.14).
//
// endTime before startTime is an error. With startFrom latestTime, a case whose latest
// time is at or after endTime has nothing to do: the constructor throws NothingToDo, and
// the solver says so and exits 0 (OpenFOAM's solvers also exit 0, silently).

#include <filesystem>
#include <stdexcept>
#include <string>

#include "dictionary.H"

namespace swf {

// "Nothing to do": the case is already at endTime. Not an error.
class NothingToDo : public std::runtime_error
{
public:
    explicit NothingToDo(const std::string& message) : std::runtime_error(message) {}
};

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
    int timePrecision() const { return precision_; }     // as used (may exceed the dictionary's)

    // Is there a step left to take?
    bool running() const { return time_ < endTime_ - 1e-12 * std::max(1.0, std::abs(endTime_)); }

    // The step to take from the stability limit: shortened to land on the next write time
    // (adjustableRunTime) and on endTime, bounded by maxDeltaT.
    double adjustDeltaT(double stableDeltaT) const;

    // Advance the clock by dt; says whether this step ends on a write time.
    void advance(double dt);
    bool writeTime() const { return writeNow_; }
    void requestWrite();          // write at this step too (a signal)

    // Restart: continue from time t, step index (as read from the time folder).
    void setTime(double t, long index);

private:
    std::filesystem::path caseDir_;
    std::string controlDictFile_;
    int precisionLine_ = 0;
    std::string writeControl_;
    double startTime_ = 0, endTime_ = 0, writeInterval_ = 0, maxDeltaT_ = 1e300, time_ = 0;
    int precision_ = 6;
    long timeIndex_ = 0;
    bool writeNow_ = false;
    std::string startTimeName_;
    std::string lastWriteName_;   // the folder name of the last write (or of the start)
    double lastWriteValue_ = 0;   // and its time
    long lastWriteIndex_ = 0;     // for runTime: index of the last write interval passed

    double nextWriteTime() const;
    // Does `name` stand for time t, written after tPrevious (named previousName)? It must
    // differ from the previous name and lie within a tenth of the spacing of t.
    static bool namesApart(double t, const std::string& name, double tPrevious, const std::string& previousName);
    // The smallest precision >= precision_ that names every write time of
    // (startTime, endTime] so (adjustableRunTime and runTime).
    int precisionForWriteTimes() const;
    void warnPrecision(int from, const std::string& why) const;
};

} // namespace swf
