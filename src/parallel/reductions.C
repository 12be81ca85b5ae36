#include "reductions.H"

#include <algorithm>
#include <cmath>

namespace swf {

double globalTimeStep(const Communicator& comm, double localDt) { return comm.min(localDt); }

double globalMaxSpeed(const Communicator& comm, const ParticleSet& P, std::size_t nOwned, std::optional<ParticleType> type)
{
    double v2 = 0;
    for (std::size_t i = 0; i < nOwned; ++i)
        if (!type || P.type[i] == std::uint8_t(*type)) v2 = std::max(v2, P.u[i] * P.u[i] + P.w[i] * P.w[i]);
    return std::sqrt(comm.max(v2));
}

double globalMass(const Communicator& comm, const ParticleSet& P, std::size_t nOwned, std::optional<ParticleType> type)
{
    double m = 0;
    for (std::size_t i = 0; i < nOwned; ++i)
        if (!type || P.type[i] == std::uint8_t(*type)) m += P.mass[i];
    return comm.sum(m);
}

GlobalBlowUp globalBlowUp(const Communicator& comm, std::int64_t lowestFlaggedId)
{
    GlobalBlowUp b;
    b.id = comm.min(lowestFlaggedId);
    if (b.id == noBlowUp) { b.id = -1; return b; }
    b.found = true;
    b.rank = int(comm.min(std::int64_t(lowestFlaggedId == b.id ? comm.rank() : comm.size())));
    return b;
}

std::int64_t lowestNonFiniteId(const ParticleSet& P, std::size_t nOwned)
{
    std::int64_t lowest = noBlowUp;
    for (std::size_t i = 0; i < nOwned; ++i)
        if (!(std::isfinite(P.x[i]) && std::isfinite(P.z[i]) && std::isfinite(P.u[i]) && std::isfinite(P.w[i]) &&
              std::isfinite(P.rho[i]) && std::isfinite(P.p[i])))
            lowest = std::min(lowest, P.id[i]);
    return lowest;
}

} // namespace swf
