#include "mdbcWall.H"

#include <algorithm>
#include <variant>

#include "error.H"
#include "sphSolver.H"

namespace swf {

std::string MdbcWall::describe() const
{
    return std::string("mdbc, density ") + (m_.clampDensity ? "clamped at >= rho0" : "not clamped") + ", " +
           (m_.freeSlip ? "freeSlip" : "noSlip") + ", boundary velocity " + (m_.mirroredVelocity ? "mirrored" : "wall") +
           ", Shepard below det " + std::to_string(m_.determinantLimit);
}

void MdbcWall::apply(SphSolver& solver, BoundarySet set) const
{
    ParticleSet& P = solver.particlesForUpdate();
    if (!P.hasGhostOffsets() || P.ghostOffsetX.size() != P.size())
    {
        // Nothing to do for a set without particles (the bodies' of a tank without one).
        if (std::none_of(P.type.begin(), P.type.end(), [set](std::uint8_t t) { return inBoundarySet(set, t); }))
            return;
        fatal("wallTreatment mdbc: the particles carry no ghost offsets (the file <time>/ghostOffset that "
              "blockParticles writes into 0/)");
    }
    const MdbcGhostNodes ghosts{P, solver.bodies(), solver.bodyTime()};
    std::visit([&](const auto& kernel) {
        extrapolateMdbcDensity(kernel, solver.cells(), P, solver.fieldsForUpdate(), solver.eos(), m_, ghosts, set);
    }, solver.kernel());
}

} // namespace swf
