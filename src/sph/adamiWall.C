#include "adamiWall.H"

#include <variant>

#include "sphSolver.H"

namespace swf {

void AdamiWall::apply(SphSolver& solver, BoundarySet set) const
{
    ParticleSet& P = solver.particlesForUpdate();
    SphFields& f = solver.fieldsForUpdate();
    // The fluid and this set's particles show their own velocity until the extrapolation
    // mirrors it; another set's (the other treatment's of wallsAndBodies.H) are its own.
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == std::uint8_t(ParticleType::fluid) || inBoundarySet(set, P.type[i]))
        {
            f.uVisc[i] = P.u[i];
            f.wVisc[i] = P.w[i];
        }
    const auto& bodies = solver.bodies();
    const double t = solver.bodyTime();
    const auto bodyAcceleration = [&](std::size_t i, double& ax, double& az) {
        ax = az = 0;
        for (const auto& b : bodies)
            if (P.bodyId[i] == b->bodyId())
            {
                // Body accelerations at the body's current pose time; the motion is
                // prescribed, so its kinematics are exact at any t.
                const auto k = b->kinematics(P.x0[i], P.z0[i], t);
                ax = k.ax;
                az = k.az;
            }
    };
    const PhysicalProperties& props = solver.properties();
    std::visit([&](const auto& kernel) {
        extrapolateWallPressure(kernel, solver.neighbours(), P, f, solver.eos(), props.gx, props.gz, bodyAcceleration, set);
    }, solver.kernel());
}

} // namespace swf
