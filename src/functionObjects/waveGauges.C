#include "waveGauges.H"

#include <cmath>
#include <iomanip>

namespace swf {

std::vector<double> WaveGauges::readPositions(const Dictionary& d)
{
    std::vector<double> x = d.getOrDefault<std::vector<double>>("x", {});
    if (d.found("line"))
    {
        const Dictionary& line = d.subDict("line");
        const double a = line.get<double>("start"), b = line.get<double>("end");
        const int n = line.get<int>("nPoints");
        if (n < 1) line.error("nPoints", "must be at least 1");
        for (int k = 0; k < n; ++k) x.push_back(n == 1 ? a : a + (b - a) * k / (n - 1));
        line.checkNoUnknownKeys();
    }
    if (x.empty()) d.error("x", "no gauge: give x (x0 x1 ...) or line { start; end; nPoints; }");
    return x;
}

void WaveGauges::writeHeader(std::ostream& os, const std::vector<double>& x, double stillWaterLevel)
{
    os << "# Surface elevation eta = z* - " << stillWaterLevel
       << " [m], z* where the SPH fluid fraction on the vertical through the gauge is 1/2\n";
    for (std::size_t g = 0; g < x.size(); ++g) os << "# Gauge " << g << " (" << x[g] << " 0 0)\n";
    os << "# Time";
    for (std::size_t g = 0; g < x.size(); ++g) os << "  eta" << g;
    os << "\n";
}

WaveGauges::WaveGauges(const std::string& name, const Dictionary& d, const RunTime& runTime, const SphSolver& solver)
    : FunctionObject(name, runTime),
      x_(readPositions(d)),
      sampleInterval_(d.getOrDefault<double>("sampleInterval", 0.0)),
      elevation_(makeKernel(solver.schemes(), solver.h()), solver.particles().dx,
                 d.getOrDefault<double>("stillWaterLevel", solver.properties().stillWaterLevel))
{
    d.checkKeys({"type"});
    std::filesystem::create_directories(outputDir());
    out_.open(outputDir() / "surfaceElevation.dat");
    if (!out_) fatal("waveGauges " + name + ": cannot write " + (outputDir() / "surfaceElevation.dat").string());
    writeHeader(out_, x_, elevation_.stillWaterLevel());
    nextSample_ = runTime.value();
}

void WaveGauges::execute(const SphSolver& solver, const RunTime& runTime)
{
    const double t = runTime.value();
    if (t < nextSample_ - 1e-12) return;
    const auto eta = elevation_.elevations(solver.particles(), x_);
    out_ << std::setprecision(8) << t;
    for (double e : eta) out_ << ' ' << std::setprecision(8) << e;
    out_ << '\n' << std::flush;
    if (sampleInterval_ > 0)
        while (nextSample_ <= t + 1e-12) nextSample_ += sampleInterval_;
}

} // namespace swf
