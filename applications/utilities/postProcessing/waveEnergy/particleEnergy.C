#include "particleEnergy.H"

#include <cmath>

namespace swf {

ParticleEnergy particleEnergy(const ParticleSet& P, double xGauge, double wavelength, double g)
{
    ParticleEnergy e;
    const double half = 0.5 * wavelength;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!P.isFluid(i) || std::abs(P.x[i] - xGauge) > half) continue;
        const double m = P.mass[i];
        e.kinetic += 0.5 * m * (P.u[i] * P.u[i] + P.w[i] * P.w[i]);
        e.potential += m * g * (P.z[i] - P.z0[i]);
        ++e.count;
    }
    e.kinetic /= wavelength;
    e.potential /= wavelength;
    return e;
}

} // namespace swf
