#pragma once
// The thread count of a run, adapted to what else the machine runs.
//
// When another process keeps a core busy, a step on all cores waits at every barrier
// for the thread that lost its time slice, and fewer threads can be faster (the 2-core
// tutorial case: 6.4 ms per step on 2 threads against 6.0 on 1, docs/performance.md).
// The solver therefore measures itself: it times its steps in windows, and now and then
// runs a short probe window on one thread fewer (or one more, up to the cores it started
// with). A probe that is faster by more than `gain` becomes the thread count; one that is
// not is given up, and the next probe waits twice as long (up to maxProbeInterval of
// step time), so that on an idle machine the probes cost a fraction of a percent.
// The results do not depend on the thread count (every parallel loop writes only its own
// particle: pairLoop.H), so neither does a run that changes it.
//
// Used only when the user did not choose the thread count (-threads, OMP_NUM_THREADS:
// threading.H); the solver applies threads() before its next step and logs each change.
//
//   AdaptiveThreads adaptive(threadCount());
//   ... const double s = seconds of the step ...
//   if (adaptive.record(s)) { useThreads(adaptive.threads()); log << adaptive.lastChange(); }

#include <string>
#include <vector>

namespace swf {

class AdaptiveThreads
{
public:
    struct Settings
    {
        int windowSteps = 8;             // a measuring window: at least these steps
        double windowSeconds = 0.2;      // ... and this much step time
        int probeSteps = 3;              // a probe window: at least these steps
        double probeSeconds = 0.03;      // ... and this much step time
        double firstProbeAfter = 1.0;    // seconds of step time before the first probe
        double maxProbeInterval = 60.0;  // the longest wait between probes
        double gain = 0.03;              // a probe must be this much faster (fraction)
    };

    explicit AdaptiveThreads(int maxThreads);
    AdaptiveThreads(int maxThreads, const Settings& settings);

    // The step just done took `seconds` of wall time on threads() threads. Returns true
    // when the thread count for the next step changed (a probe starts or ends).
    bool record(double seconds);

    int threads() const { return probing_ ? probe_ : current_; }
    int chosen() const { return current_; }          // the count outside probes
    int maxThreads() const { return max_; }
    long probes() const { return probes_; }
    long adoptions() const { return adoptions_; }
    // Why the chosen count last changed, e.g. "threads 2 -> 1: 6.01 ms per step on 1
    // against 6.42 ms on 2 (another process shares the cores)"; empty when it did not.
    const std::string& lastChange() const { return lastChange_; }
    // Steps run on each count (index = threads, 1 .. maxThreads).
    const std::vector<long>& stepsOn() const { return stepsOn_; }
    // One line for the end of the log: the steps on each count, probes and changes.
    std::string summary() const;

private:
    Settings s_;
    int max_ = 1, current_ = 1, probe_ = 1;
    bool probing_ = false, skipNext_ = false, lastProbeDown_ = false;
    double windowTime_ = 0, reference_ = 0, sinceProbe_ = 0, interval_ = 0;
    long windowCount_ = 0, probes_ = 0, adoptions_ = 0;
    std::vector<long> stepsOn_;
    std::string lastChange_;

    int nextProbe();
};

} // namespace swf
