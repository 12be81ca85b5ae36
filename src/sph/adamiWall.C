#include "adamiWall.H"

#include <variant>

#include "sphSolver.H"

namespace swf {

void AdamiWall::apply(SphSolver& solver) const
{
    ParticleSet& P = solver.particlesForUpdate();
    SphFields& f = solver.fieldsForUpdate();
    std::copy(P.u.begin(), P.u.end(), f.uVisc.begin());
    std::copy(P.w.begin(), P.w.end(), f.wVisc.begin());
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
        extrapolateWallPressure(kernel, solver.neighbours(), P, f, solver.eos(), props.gx, props.gz, bodyAcceleration);
    }, solver.kernel());
}

} // namespace swf
