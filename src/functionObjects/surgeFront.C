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
      sampleInterval_(d.getOrDefault<double>("sampleInterval", 0.0)),
      maxHeight_(d.getOrDefault<double>("maxHeight", std::numeric_limits<double>::infinity())),
      minParticles_(d.getOrDefault<int>("minParticles", 3))
{
    const ParticleSet& P = solver.particles();
    if (d.found("bottom"))
        bottom_ = d.get<double>("bottom");
    else
    {
        bottom_ = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.isFluid(i)) bottom_ = std::min(bottom_, P.z[i]);
        if (!std::isfinite(bottom_)) fatal("surgeFront " + name + ": the case has no fluid particle");
        bottom_ -= 0.5 * P.dx;
    }
    if (sampleInterval_ < 0) d.error("sampleInterval", "must not be negative");
    if (!(maxHeight_ > 0)) d.error("maxHeight", "must be positive");
    if (minParticles_ < 1) d.error("minParticles", "must be at least 1");
    d.checkKeys({"type"});

    std::filesystem::create_directories(outputDir());
    out_.open(outputDir() / "surgeFront.dat");
    if (!out_) fatal("surgeFront " + name + ": cannot write " + (outputDir() / "surgeFront.dat").string());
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
