#include "adaptiveThreads.H"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace swf {

AdaptiveThreads::AdaptiveThreads(int maxThreads) : AdaptiveThreads(maxThreads, Settings{}) {}

AdaptiveThreads::AdaptiveThreads(int maxThreads, const Settings& settings)
    : s_(settings), max_(std::max(1, maxThreads)), current_(max_), probe_(max_), interval_(settings.firstProbeAfter),
      stepsOn_(std::size_t(max_) + 1, 0)
{
}

int AdaptiveThreads::nextProbe()
{
    if (current_ == max_) lastProbeDown_ = true;
    else if (current_ == 1) lastProbeDown_ = false;
    else lastProbeDown_ = !lastProbeDown_;
    return lastProbeDown_ ? current_ - 1 : current_ + 1;
}

bool AdaptiveThreads::record(double seconds)
{
    ++stepsOn_[std::size_t(threads())];
    if (max_ < 2) return false;
    // The first step back from a probe is not counted: the probe's last step may still
    // hold a neighbour search or a write's effects on the caches.
    if (skipNext_)
    {
        skipNext_ = false;
        return false;
    }
    windowTime_ += seconds;
    ++windowCount_;
    const bool full = probing_ ? windowCount_ >= s_.probeSteps && windowTime_ >= s_.probeSeconds
                               : windowCount_ >= s_.windowSteps && windowTime_ >= s_.windowSeconds;
    if (!full) return false;
    const double windowTime = windowTime_, mean = windowTime_ / double(windowCount_);
    windowTime_ = 0;
    windowCount_ = 0;

    if (!probing_)
    {
        reference_ = mean;
        sinceProbe_ += windowTime;
        if (sinceProbe_ < interval_) return false;
        probe_ = nextProbe();
        probing_ = true;
        ++probes_;
        return true;
    }

    probing_ = false;
    sinceProbe_ = 0;
    if (mean < (1.0 - s_.gain) * reference_)
    {
        char text[200];
        std::snprintf(text, sizeof text, "threads %d -> %d: %.3g ms per step on %d against %.3g ms on %d%s", current_,
                      probe_, 1e3 * mean, probe_, 1e3 * reference_, current_,
                      probe_ < current_ ? " (another process shares the cores)" : " (cores free again)");
        lastChange_ = text;
        current_ = probe_;
        reference_ = mean;
        interval_ = s_.firstProbeAfter;
        ++adoptions_;
        return false;   // the probe's count stays
    }
    interval_ = std::min(2.0 * interval_, s_.maxProbeInterval);
    skipNext_ = true;
    return true;
}

std::string AdaptiveThreads::summary() const
{
    long total = 0;
    for (long n : stepsOn_) total += n;
    std::ostringstream os;
    os << "adaptive, from " << max_ << ":" << std::setprecision(3);
    for (int t = max_; t >= 1; --t)
        if (const long n = stepsOn_[std::size_t(t)]; n > 0)
            os << " " << 100.0 * double(n) / double(std::max(1L, total)) << " % of the steps on " << t << ",";
    os << " " << probes_ << " probes, " << adoptions_ << " changes";
    return os.str();
}

} // namespace swf
