#include "progressLog.H"
#include "threading.H"

#include <sys/resource.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <iostream>

namespace swf {

namespace {
std::string duration(double s)
{
    if (!std::isfinite(s) || s < 0) return "?";
    std::ostringstream os;
    const long t = long(std::llround(s));
    if (t >= 3600) os << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
    else if (t >= 60) os << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
    else os << std::fixed << std::setprecision(1) << s << "s";
    return os.str();
}
} // namespace

ProgressLog::ProgressLog(std::ostream& os, const SphCase& tank, const SphSolver& solver, double interval)
    : os_(os), tank_(tank), solver_(solver), interval_(interval)
{
    start_ = lastLine_ = std::chrono::steady_clock::now();
    startTime_ = tank.runTime->value();
    const ParticleSet& P = solver.particles();
    // Counts over every rank (collective calls: every rank constructs the log).
    const std::size_t fluid = solver.particleCount(ParticleType::fluid), wall = solver.particleCount(ParticleType::wall),
                      body = solver.particleCount(ParticleType::body);
    os_ << "Particles " << fluid + wall + body << " (fluid " << fluid << ", wall " << wall << ", body " << body
        << "), dx = " << P.dx << " m, h = " << solver.h() << " m, support " << solver.support() << " m\n";
    if (const DomainDecomposition* d = solver.domain())
    {
        const auto most = d->comm().max(std::int64_t(d->nOwned())), fewest = d->comm().min(std::int64_t(d->nOwned()));
        os_ << "Decomposition: " << d->comm().size() << " slabs along x, cuts at";
        for (double c : d->slabs().cuts()) os_ << " " << c;
        os_ << " m; " << fewest << " to " << most << " particles per rank; halo " << solver.haloWidth() << " m ("
            << DomainDecomposition::haloDepth << " supports + skin); rebalanced above an imbalance of "
            << d->rebalanceThreshold() << "\n";
    }
    os_ << "Schemes (system/sphSchemes, as this case resolves them)\n" << solver.schemes().summary();
    os_ << "Step (SphSolver::step):";
    for (const auto& name : solver.stageNames()) os_ << " " << name;
    os_ << "\n";
    for (const auto& b : solver.bodies()) b->report(os_);
    const double g = std::hypot(tank.properties.gx, tank.properties.gz);
    const double c0 = solver.c0();
    os_ << "Sound speed c0 = " << c0 << " m/s";
    if (tank.properties.stillWaterLevel > 0)
    {
        const double d = tank.properties.stillWaterLevel;
        const double compression = g * d / (c0 * c0);
        os_ << "; hydrostatic compression at the bottom rho0 g d/(rho0 c0^2) = " << compression * 100 << " %";
        if (compression > 0.01)
            os_ << "\n    warning: above 1 %: c0 is too small for this depth (c0 >= 10 sqrt(g d) = " << 10 * std::sqrt(g * d)
                << " m/s)";
    }
    os_ << "\n";
    os_ << (tank.restart ? "Restart" : "Start") << " at time " << tank.runTime->timeName() << " (step "
        << tank.runTime->timeIndex() << "), end time " << tank.runTime->endTime() << " s\n\n";
}

double ProgressLog::wallSeconds() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLog::step(double dt)
{
    ++steps_;
    lastDt_ = dt;
    const auto now = std::chrono::steady_clock::now();
    bool print = steps_ == 1 || std::chrono::duration<double>(now - lastLine_).count() >= interval_ ||
                 !tank_.runTime->running();
    // The line's numbers are reductions: every rank prints when rank 0 would (its clock decides).
    if (const DomainDecomposition* d = solver_.domain()) print = d->comm().max(std::int64_t(print && d->comm().master())) > 0;
    if (print)
    {
        lastLine_ = now;
        line();
    }
}

void ProgressLog::line()
{
    const RunTime& rt = *tank_.runTime;
    const double wall = wallSeconds();
    const double rate = steps_ * double(solver_.particleCount()) / std::max(wall, 1e-9);
    const double simulated = rt.value() - startTime_;
    const double eta = simulated > 0 ? wall * (rt.endTime() - rt.value()) / simulated : NAN;
    const double vmax = solver_.maxSpeed();
    os_ << "Step " << rt.timeIndex() << "  t = " << std::setprecision(6) << rt.value() << " s  dt = "
        << std::setprecision(3) << lastDt_ << " s  wall " << duration(wall) << "  " << std::setprecision(3) << rate
        << " particle-steps/s  left " << duration(eta) << "  |v|max " << vmax << " m/s  Ma " << vmax / solver_.c0()
        << "  max|rho/rho0-1| " << solver_.maxDensityDeviation() << "  free surface " << solver_.freeSurfaceCount()
        << std::endl;
}

void ProgressLog::blowUp(const BlowUp& b, double dt) const
{
    const RunTime& rt = *tank_.runTime;
    if (rt.timeIndex() == tank_.startIndex)
    {
        std::cerr << "\n--> sphWaveFoam: the start time " << rt.timeName() << " is not a valid state: particle "
                  << b.particleId << " at (" << b.x << ", " << b.z << "): " << b.reason << ".\n    Nothing was run.\n";
        return;
    }
    std::cerr << "\n--> sphWaveFoam: the run blew up at step " << rt.timeIndex() << ", time " << rt.value()
              << " s (dt = " << dt << " s): particle " << b.particleId << " at (" << b.x << ", " << b.z
              << "): " << b.reason << ".\n    The last good time folder is kept; nothing after it was written.\n"
              << "    Try a smaller CFL, a larger sound-speed coefficient, or more corrections in system/sphSchemes.\n";
}

void ProgressLog::finish() const
{
    const double wall = wallSeconds();
    const std::size_t n = solver_.particleCount();
    os_ << "\nEnd: " << steps_ << " steps in " << duration(wall) << ", " << std::setprecision(4)
        << 1000 * wall / std::max(1L, steps_) << " ms per step on " << threadCount() << " thread"
        << (threadCount() > 1 ? "s, " : ", ") << steps_ * double(n) / std::max(wall, 1e-9)
        << " particle-steps/s (" << n << " particles), " << solver_.neighbourBuilds()
        << " neighbour searches\n";
    // The pairs of the neighbour list (skin included) at the end, and the peak resident
    // memory of the process (getrusage: kilobytes on Linux).
    const double pairs = double(solver_.totalPairCount());
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peakBytes = double(usage.ru_maxrss) * 1024;
    if (const DomainDecomposition* d = solver_.domain())
    {
        const auto ghosts = d->comm().sum(std::int64_t(d->nGhosts()));
        const auto migrated = d->comm().sum(std::int64_t(d->migrated()));
        os_ << "Decomposition: " << d->comm().size() << " ranks, " << ghosts << " ghosts at the end ("
            << std::setprecision(3) << double(ghosts) / double(std::max<std::size_t>(1, n)) << " per particle), "
            << migrated << " migrations, " << d->rebalances() << " rebalances; the profile is rank 0's\n";
    }
    os_ << "Pairs: " << std::setprecision(4) << pairs / std::max<double>(1, double(n)) << " per particle (skin included), "
        << pairs * double(steps_) / std::max(wall, 1e-9) << " pair interactions/s; peak memory "
        << peakBytes / (1024 * 1024) << " MiB, " << peakBytes / std::max<double>(1, double(n)) << " bytes per particle\n";
    double total = 0;
    for (const auto& [name, seconds] : solver_.profile()) total += seconds;
    os_ << "Time per stage:\n";
    for (const auto& [name, seconds] : solver_.profile())
        os_ << "    " << std::left << std::setw(30) << name << std::right << std::setw(8) << std::setprecision(3)
            << seconds << " s  " << std::setw(5) << std::setprecision(3) << 100 * seconds / std::max(wall, 1e-9)
            << " %\n";
    os_ << "    " << std::left << std::setw(30) << "other (output...)" << std::right << std::setw(8)
        << std::setprecision(3) << wall - total << " s\n";
}

} // namespace swf
