#include "functionObject.H"

#include <cmath>
#include <iostream>
#include <limits>

#include "error.H"

namespace swf {

TankExtent TankExtent::of(const ParticleSet& P)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    TankExtent t;
    t.dx = P.dx;
    t.xWaterMin = t.zWaterMin = t.zMin = inf;
    t.xWaterMax = t.zWaterMax = t.zMax = -inf;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        t.zMin = std::min(t.zMin, P.z[i]);
        t.zMax = std::max(t.zMax, P.z[i]);
        if (!P.isFluid(i)) continue;
        t.hasWater = true;
        t.xWaterMin = std::min(t.xWaterMin, P.x0[i] - 0.5 * P.dx);
        t.xWaterMax = std::max(t.xWaterMax, P.x0[i] + 0.5 * P.dx);
        t.zWaterMin = std::min(t.zWaterMin, P.z0[i] - 0.5 * P.dx);
        t.zWaterMax = std::max(t.zWaterMax, P.z0[i] + 0.5 * P.dx);
    }
    return t;
}

TankExtent TankExtent::of(const SphSolver& solver)
{
    TankExtent t = of(solver.particles());
    if (const DomainDecomposition* d = solver.domain())
    {
        const Communicator& c = d->comm();
        t.xWaterMin = c.min(t.xWaterMin); t.zWaterMin = c.min(t.zWaterMin); t.zMin = c.min(t.zMin);
        t.xWaterMax = c.max(t.xWaterMax); t.zWaterMax = c.max(t.zWaterMax); t.zMax = c.max(t.zMax);
        t.hasWater = c.max(std::int64_t(t.hasWater)) > 0;
    }
    return t;
}

double readSampleInterval(const Dictionary& d, const RunTime& runTime, double deltaT)
{
    const double s = d.getOrDefault<double>("sampleInterval", 0.0);
    if (!(s >= 0) || !std::isfinite(s))
        d.error("sampleInterval", "must be 0 (every time step) or a positive interval [s], found " + shortNumber(s));
    if (s > 0 && deltaT > 0 && s < 0.1 * deltaT)
        d.error("sampleInterval", shortNumber(s) + " s is far below the time step (" + shortNumber(deltaT) +
                                      " s at the start): every step would be sampled; valid: 0 (every step) "
                                      "or at least " + shortNumber(0.1 * deltaT) + " s");
    const double run = runTime.endTime() - runTime.value();
    if (s > run && run > 0)
        std::cerr << "Warning: " << d.fileName() << ':' << d.lineOf("sampleInterval") << ": sampleInterval " << shortNumber(s)
                  << " s is longer than the run (" << shortNumber(run) << " s): one sample only\n";
    return s;
}

double readHeight(const Dictionary& d, const std::string& keyword, double deflt, const TankExtent& tank)
{
    const double z = d.getOrDefault<double>(keyword, deflt);
    if (d.found(keyword) && !(z >= tank.zMin && z <= tank.zMax))
        d.error(keyword, "z = " + shortNumber(z) + " m lies outside the tank; valid: " + shortNumber(tank.zMin) + " <= " + keyword +
                             " <= " + shortNumber(tank.zMax) + " m (the particles' extent)");
    return z;
}

void createOutputDir(const std::filesystem::path& dir, const std::string& functionName)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) fatal(functionName + ": cannot create '" + dir.string() + "': " + ec.message());
}

} // namespace swf
