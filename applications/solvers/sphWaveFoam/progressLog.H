#pragma once
// What sphWaveFoam tells the user: the case at start, a progress line every few
// seconds of wall time, the blow-up report, and the profile at the end (with the
// thread count; the banner says where it and the wait policy came from).

#include <chrono>
#include <iosfwd>

#include "sphCase.H"

namespace swf {

class ProgressLog
{
public:
    ProgressLog(std::ostream& os, const SphCase& tank, const SphSolver& solver, double intervalSeconds = 5);

    void step(double dt);
    void blowUp(const BlowUp& b, double dt) const;
    void finish() const;

private:
    std::ostream& os_;
    const SphCase& tank_;
    const SphSolver& solver_;
    double interval_;
    long steps_ = 0;
    double lastDt_ = 0;
    std::chrono::steady_clock::time_point start_, lastLine_;
    double startTime_ = 0;
    std::chrono::steady_clock::time_point lastWrite_;

    double wallSeconds() const;
    void line();
};

} // namespace swf
