#include "waveBreaking.H"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace swf {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
} // namespace

WaveBreaking::Crest WaveBreaking::fastestCrestParticle(const ParticleSet& P, double celerity, double xMin,
                                                       double xMax, double zMin)
{
    Crest c{nan, nan};
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i) && P.z[i] > zMin && P.x[i] >= xMin && P.x[i] <= xMax)
        {
            const double uc = P.u[i] / celerity;
            if (!(uc <= c.uByC)) c = {uc, P.x[i]};   // NaN c.uByC: the first candidate
        }
    return c;
}

WaveBreaking::WaveBreaking(const std::string& name, const Dictionary& d, const RunTime& runTime,
                           const SphSolver& solver)
    : FunctionObject(name, runTime),
      sampleInterval_(readSampleInterval(d, runTime, solver.stableDeltaT())),
      celerity_(d.getOrDefault<double>("celerity", solver.properties().waveCelerity)),
      xMin_(d.getOrDefault<double>("xMin", -inf))
{
    d.checkKeys({"type", "sampleInterval", "celerity", "xMin", "xMax", "stillWaterLevel", "crestHeight"});
    const ParticleSet& P = solver.particles();
    const TankExtent tank = TankExtent::of(P);
    if (!tank.hasWater) fatal("waveBreaking " + name + ": the case has no fluid particle");
    if (d.found("xMax"))
        xMax_ = d.get<double>("xMax");
    else
    {
        // The end of the flat bottom: the lowest row of fluid particles at the start.
        const double zLow = tank.zWaterMin + 0.5 * P.dx;
        xMax_ = -inf;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.isFluid(i) && P.z0[i] < zLow + 0.5 * P.dx) xMax_ = std::max(xMax_, P.x0[i]);
    }
    const double level = readHeight(d, "stillWaterLevel", solver.properties().stillWaterLevel, tank);
    const double crestHeight = d.getOrDefault<double>("crestHeight", 0.0);
    zMin_ = level + crestHeight;
    std::ostringstream range;
    range << std::setprecision(6) << tank.xWaterMin << " .. " << tank.xWaterMax << " m";
    if (!(celerity_ > 0) || !std::isfinite(celerity_))
        d.error("celerity", d.found("celerity") ? "must be a positive phase speed [m/s]"
                                                : "the phase speed is not known: constant/waveProperties has no "
                                                  "wavemaker; give celerity <c [m/s]>;");
    if (d.found("xMin") && !(xMin_ <= tank.xWaterMax))
        d.error("xMin", "lies beyond the water (x = " + range.str() + " at rest): no particle could be counted");
    if (d.found("xMax") && !(xMax_ >= tank.xWaterMin))
        d.error("xMax", "lies before the water (x = " + range.str() + " at rest): no particle could be counted");
    if (!(xMax_ > xMin_)) d.error("xMax", "must be larger than xMin");
    if (!(crestHeight >= 0) || !(zMin_ < tank.zMax))
        d.error("crestHeight", "must be at least 0 and keep stillWaterLevel + crestHeight below the top of the tank, "
                               "z = " + std::to_string(tank.zMax) + " m");
}

void WaveBreaking::start(const SphSolver& solver, const RunTime& runTime)
{
    createOutputDir(outputDir(), "waveBreaking " + name());
    out_.open(outputDir() / "waveBreaking.dat");
    if (!out_) fatal("waveBreaking " + name() + ": cannot write " + (outputDir() / "waveBreaking.dat").string());
    out_ << "# Kinematic breaking criterion u > c: largest u/c of the fluid particles with " << xMin_
         << " <= x <= " << xMax_ << " m and z > " << zMin_ << " m, c = " << celerity_ << " m/s\n";
    out_ << "# Time  maxUByC  x\n";
    nextSample_ = runTime.value();
    write(solver, runTime.value());
}

void WaveBreaking::write(const SphSolver& solver, double t)
{
    const Crest c = fastestCrestParticle(solver.particles(), celerity_, xMin_, xMax_, zMin_);
    out_ << std::setprecision(8) << t << ' ' << std::setprecision(6) << c.uByC << ' ' << std::setprecision(6) << c.x
         << '\n' << std::flush;
    ++samples_;
    if (std::isfinite(c.uByC) && !(c.uByC <= ucMax_)) { ucMax_ = c.uByC; tMax_ = t; xAtMax_ = c.x; }
    if (c.uByC > 1)
    {
        ++samplesBroken_;
        if (!broke_)
        {
            broke_ = true;
            tFirst_ = t; xFirst_ = c.x; ucFirst_ = c.uByC;
            std::ostringstream os;    // its own precision: the solver's log sets std::cout's
            os << std::setprecision(6) << "waveBreaking: waves broke at t = " << t << " s, x = " << c.x
               << " m (u/c = " << std::setprecision(3) << c.uByC << ")";
            std::cout << os.str() << std::endl;
        }
    }
    if (sampleInterval_ > 0)
        while (nextSample_ <= t + 1e-12) nextSample_ += sampleInterval_;
    else
        nextSample_ = t;
}

void WaveBreaking::execute(const SphSolver& solver, const RunTime& runTime)
{
    const double t = runTime.value();
    if (t < nextSample_ - 1e-12) return;
    write(solver, t);
}

void WaveBreaking::end()
{
    std::ostringstream os;
    os << std::setprecision(6) << "\nwaveBreaking: ";
    if (broke_)
        os << "the waves broke (u > c): first at t = " << tFirst_ << " s, x = " << xFirst_ << " m (u/c = "
           << std::setprecision(3) << ucFirst_ << std::setprecision(6) << "); u > c in " << samplesBroken_ << " of "
           << samples_ << " samples";
    else
        os << "the waves did not break: u/c stayed below 1 in " << samples_ << " samples";
    os << "; largest u/c = " << std::setprecision(3) << ucMax_ << std::setprecision(6) << " at t = " << tMax_
       << " s, x = " << xAtMax_ << " m (c = " << celerity_ << " m/s, " << xMin_ << " <= x <= " << xMax_ << " m)";
    std::cout << os.str() << "\n";
}

} // namespace swf
