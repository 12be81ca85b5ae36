#include "waveModel.H"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "atomicFile.H"

namespace swf {

WaveModel::WaveModel(double depth, double g) : depth_(depth), g_(g)
{
    if (!(depth > 0) || !std::isfinite(depth)) throw std::invalid_argument("swf waves: the water depth must be positive");
    if (!(g > 0) || !std::isfinite(g)) throw std::invalid_argument("swf waves: gravity must be positive");
}

double WaveModel::wavelength() const
{
    return wavelengthFromPeriod(period(), depth_, g_);
}

double WaveModel::eta(double x, double t) const
{
    double e = 0;
    for (const auto& c : components_) e += c.amplitude * std::cos(c.k * x - c.omega * t + c.phase);
    return e;
}

// Linear potential flow (Dean & Dalrymple 1991, ch. 3), z from the bottom:
//   u = a omega cosh(kz)/sinh(kd) cos(theta),  w = a omega sinh(kz)/sinh(kd) sin(theta),
// the depth ratios written with e^{k(z-d)} so that short components do not overflow.
// Above the still-water level the same expressions are extrapolated (no stretching).
WaveModel::Velocity WaveModel::velocity(double x, double z, double t) const
{
    Velocity v{0, 0};
    for (const auto& c : components_)
    {
        const double kd = c.k * depth_;
        const double e = std::exp(c.k * (z - depth_)), em = std::exp(-c.k * (z + depth_));
        const double den = -std::expm1(-2 * kd);    // 1 - e^{-2kd}
        const double theta = c.k * x - c.omega * t + c.phase;
        v.u += c.amplitude * c.omega * (e + em) / den * std::cos(theta);
        v.w += c.amplitude * c.omega * (e - em) / den * std::sin(theta);
    }
    return v;
}

void writeTargetSpectrum(const WaveModel& model, const std::string& file)
{
    const auto lines = model.targetSpectrum();
    if (lines.empty()) return;
    const auto& comps = model.components();
    double m0 = 0;
    for (const auto& c : comps) m0 += 0.5 * c.amplitude * c.amplitude;
    writeAtomically(file, [&](std::ostream& os) {
        os << std::setprecision(10);
        os << "# Target spectrum of the wave model '" << model.type() << "' (constant/waveProperties)\n";
        std::ostringstream r;
        model.report(r);
        std::istringstream in(r.str());
        for (std::string line; std::getline(in, line);) os << "#" << line << "\n";
        os << "# Hm0 of the components = 4 sqrt(sum a_n^2 / 2) = " << 4 * std::sqrt(m0) << " m, "
           << comps.size() << " components\n";
        os << "# f [Hz]  S_target [m^2/Hz]  amplitude [m]  phase [rad]\n";
        for (std::size_t n = 0; n < lines.size(); ++n)
            os << lines[n].f << ' ' << lines[n].S << ' ' << (n < comps.size() ? comps[n].amplitude : 0.0) << ' '
               << (n < comps.size() ? comps[n].phase : 0.0) << '\n';
    });
}

} // namespace swf
