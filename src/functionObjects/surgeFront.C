#include "surgeFront.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>

namespace swf {

double SurgeFront::front(const ParticleSet& P, double bottom, double maxHeight, int minParticles)
{
    // Fluid particles sorted by x; candidates are taken from the largest x down, each
    // counting its neighbours within 2 dx in the window |x_j - x_i| <= 2 dx.
    struct Point { double x, z; };
    std::vector<Point> pts;
    pts.reserve(P.size());
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i)) pts.push_back({P.x[i], P.z[i]});
    std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.x < b.x; });

    const double r = 2 * P.dx, r2 = r * r * (1 + 1e-9);
    for (std::size_t k = pts.size(); k-- > 0;)
    {
        const Point& c = pts[k];
        if (c.z - bottom > maxHeight) continue;
        int n = 0;
        for (std::size_t j = k + 1; j < pts.size() && pts[j].x - c.x <= r; ++j)
            if ((pts[j].x - c.x) * (pts[j].x - c.x) + (pts[j].z - c.z) * (pts[j].z - c.z) <= r2) ++n;
        for (std::size_t j = k + 1; j-- > 0 && c.x - pts[j].x <= r;)
            if ((pts[j].x - c.x) * (pts[j].x - c.x) + (pts[j].z - c.z) * (pts[j].z - c.z) <= r2) ++n;
        if (n >= minParticles) return c.x;   // n includes c itself (j == k)
    }
    return std::numeric_limits<double>::quiet_NaN();
}

SurgeFront::SurgeFront(const std::string& name, const Dictionary& d, const RunTime& runTime, const SphSolver& solver)
    : FunctionObject(name, runTime),
      sampleInterval_(readSampleInterval(d, runTime, solver.stableDeltaT())),
      maxHeight_(d.getOrDefault<double>("maxHeight", std::numeric_limits<double>::infinity())),
      minParticles_(d.getOrDefault<int>("minParticles", 3))
{
    d.checkKeys({"type", "sampleInterval", "maxHeight", "bottom", "minParticles"});
    const ParticleSet& P = solver.particles();
    const TankExtent tank = TankExtent::of(P);
    if (!tank.hasWater) fatal("surgeFront " + name + ": the case has no fluid particle");
    // The lowest fluid particle at the start less dx/2: the wall surface under it.
    bottom_ = readHeight(d, "bottom", tank.zWaterMin, tank);
    if (!(maxHeight_ > 0))
        d.error("maxHeight", "must be positive [m above the bottom], found " + std::to_string(maxHeight_));
    // The lattice points within 2 dx of a point, itself included, are 13: more can never be found.
    if (minParticles_ < 1 || minParticles_ > 13)
        d.error("minParticles", "must be between 1 and 13 (the lattice points within 2 dx), found " +
                                    std::to_string(minParticles_));
}

void SurgeFront::start(const SphSolver& solver, const RunTime& runTime)
{
    const ParticleSet& P = solver.particles();
    createOutputDir(outputDir(), "surgeFront " + name());
    out_.open(outputDir() / "surgeFront.dat");
    if (!out_) fatal("surgeFront " + name() + ": cannot write " + (outputDir() / "surgeFront.dat").string());
    out_ << "# Surge front: largest x of a fluid particle within " << maxHeight_ << " m of the bottom z = "
         << bottom_ << " m with at least " << minParticles_ << " fluid particles within 2 dx = " << 2 * P.dx
         << " m of it\n";
    out_ << "# Time  xFront\n";
    nextSample_ = runTime.value();
    write(solver, runTime.value());
}

void SurgeFront::write(const SphSolver& solver, double t)
{
    const double xf = front(solver.particles(), bottom_, maxHeight_, minParticles_);
    out_ << std::setprecision(8) << t << ' ' << std::setprecision(8) << xf << '\n' << std::flush;
    if (sampleInterval_ > 0)
        while (nextSample_ <= t + 1e-12) nextSample_ += sampleInterval_;
    else
        nextSample_ = t;
}

void SurgeFront::execute(const SphSolver& solver, const RunTime& runTime)
{
    const double t = runTime.value();
    if (t < nextSample_ - 1e-12) return;
    write(solver, t);
}

} // namespace swf
