#pragma once
// Dynamic boundary particles (the paper; Crespo, Gomez-Gesteira & Dalrymple 2007):
//
//   wallTreatment { type dynamic; clampDensity yes; }
//
// The boundary particles' density is integrated by the continuity equation (eq. 10)
// with the fluid's, their pressure comes from the equation of state (eq. 4), and they
// show the fluid their own velocity (no-slip). clampDensity (default yes, as
// DualSPHysics): the density is kept at or above rho0, so that a wall never pulls the
// fluid; `no` lets the wall hold the fluid that a decelerating flap would otherwise
// leave behind (negative pressure, as the fluid has).

#include <algorithm>

#include "sphSolver.H"
#include "wallTreatment.H"

namespace swf {

class DynamicWall : public WallTreatment
{
public:
    explicit DynamicWall(bool clampDensity) : clampDensity_(clampDensity) {}
    std::string typeName() const override { return "dynamic"; }
    bool integratesDensity() const override { return true; }
    std::string describe() const override
    {
        return std::string("dynamic, density ") + (clampDensity_ ? "clamped at >= rho0" : "not clamped");
    }
    void apply(SphSolver& solver, BoundarySet set) const override
    {
        ParticleSet& P = solver.particlesForUpdate();
        const TaitEquationOfState& eos = solver.eos();
        const double rho0 = eos.rho0;
        const bool clamp = clampDensity_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < P.size(); ++i)
            if (inBoundarySet(set, P.type[i]))
            {
                if (clamp) P.rho[i] = std::max(P.rho[i], rho0);
                P.p[i] = eos.pressure(P.rho[i]);
            }
    }

private:
    bool clampDensity_ = true;
};

} // namespace swf
