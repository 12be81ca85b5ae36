#pragma once
// One wall treatment for the fixed walls and another for the moving bodies (the paddle):
//
//   wallTreatment { type dynamic; clampDensity no; bodies { type mdbc; clampDensity yes; } }
//
// `bodies` takes any wallTreatment type with its own keywords; the enclosing entry is the
// fixed walls'. Why: the paddle's boundary sets the phase and the height of the wave it
// makes, the walls' the tank's stability. At lambda/50 (H/lambda 0.02, the continuity
// correction on) the dynamic paddle's progressive wave leaves it 12 degrees early and 1.07
// times linear wavemaker theory's (a piston's 1.15 times); with
// `bodies { type mdbc; clampDensity yes; }` 4 degrees late and 1.04 times (a piston with
// mDBC on every wall: 1.06).
// But the mDBC paddle holds only the fluid's own pressure: at H/lambda 0.1 the water leaves
// its top rows by up to 8 dx on the back stroke and presses onto its particle line on the
// forward one, and the wave at 2 lambda is 5 points lower than the dynamic paddle's; with
// clampDensity no a surface particle of the ctest steep wave (lambda/20, H/lambda 0.12)
// gets through the flap. So the default keeps the dynamic paddle (docs/validation.md, "The
// paddle's boundary").
//
// Each treatment writes its own set of boundary particles (BoundarySet walls / bodies);
// the fields both read are the union of what either needs: a boundary particle's density
// is integrated if either treatment integrates it (a treatment that extrapolates sets it
// afresh at every evaluation), and a particle whose treatment shows no ghost velocity
// shows its own.

#include <algorithm>
#include <memory>
#include <string>

#include "sphSolver.H"
#include "wallTreatment.H"

namespace swf {

class WallsAndBodies : public WallTreatment
{
public:
    WallsAndBodies(std::shared_ptr<const WallTreatment> walls, std::shared_ptr<const WallTreatment> bodies)
        : walls_(std::move(walls)), bodies_(std::move(bodies))
    {
    }
    std::string typeName() const override { return walls_->typeName() + "+bodies:" + bodies_->typeName(); }
    bool integratesDensity() const override { return walls_->integratesDensity() || bodies_->integratesDensity(); }
    bool ghostVelocities() const override { return walls_->ghostVelocities() || bodies_->ghostVelocities(); }
    bool continuitySeesGhostVelocity() const override
    {
        return walls_->continuitySeesGhostVelocity() || bodies_->continuitySeesGhostVelocity();
    }
    bool needsGhostOffsets() const override { return walls_->needsGhostOffsets() || bodies_->needsGhostOffsets(); }
    bool needsGhostOffsetsFor(const ParticleSet& P) const override
    {
        const auto any = [&](ParticleType t) { return std::find(P.type.begin(), P.type.end(), std::uint8_t(t)) != P.type.end(); };
        return (walls_->needsGhostOffsets() && any(ParticleType::wall)) ||
               (bodies_->needsGhostOffsets() && any(ParticleType::body));
    }
    std::string describe() const override { return walls_->describe() + "; bodies: " + bodies_->describe(); }
    const WallTreatment& walls() const { return *walls_; }
    const WallTreatment& bodies() const { return *bodies_; }

    void apply(SphSolver& solver, BoundarySet set) const override
    {
        // The ghost velocities default to each particle's own, for the set whose treatment
        // has none (the fixed walls' dynamic treatment beside an Adami paddle, say).
        ParticleSet& P = solver.particlesForUpdate();
        SphFields& f = solver.fieldsForUpdate();
        if (f.uVisc.size() == P.size())
        {
            std::copy(P.u.begin(), P.u.end(), f.uVisc.begin());
            std::copy(P.w.begin(), P.w.end(), f.wVisc.begin());
        }
        if (f.uDiv.size() == P.size())
        {
            std::copy(P.u.begin(), P.u.end(), f.uDiv.begin());
            std::copy(P.w.begin(), P.w.end(), f.wDiv.begin());
        }
        if (set != BoundarySet::bodies) walls_->apply(solver, BoundarySet::walls);
        if (set != BoundarySet::walls) bodies_->apply(solver, BoundarySet::bodies);
    }

private:
    std::shared_ptr<const WallTreatment> walls_, bodies_;
};

} // namespace swf
