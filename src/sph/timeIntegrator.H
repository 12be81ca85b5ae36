#pragma once
// Time integration of the particle state, chosen in system/sphSchemes:
//
//   timeIntegration { type predictorCorrector; }   // the paper (physics.md eq. 18)
//   timeIntegration { type symplectic; }            // position half-step from v^n
//
// Both evaluate the rates twice a step (at t^n and t^n + dt/2) and differ in the
// half-step position only:
//   predictorCorrector:  v^(n+1/2) = v^n + dt/2 a^n,  r^(n+1/2) = r^n + dt/2 v^(n+1/2)
//   symplectic:          r^(n+1/2) = r^n + dt/2 v^n,  v^(n+1/2) = v^n + dt/2 a^n
// then, for both,
//   rho^(n+1/2) = rho^n + dt/2 (drho/dt)^n;   v^(n+1) = v^n + dt a^(n+1/2);
//   rho^(n+1) = rho^n + dt (drho/dt)^(n+1/2); r^(n+1) = r^(n+1/2) + dt/2 v^(n+1).
// The symplectic form is the position Verlet (drift-kick-drift) scheme of Leimkuhler &
// Reich (2004), as DualSPHysics' Symplectic: for a force that depends on the positions
// only, r^(n+1) = r^n + dt v^n + dt^2/2 a(r^(n+1/2)), time-reversible, and an oscillator
// keeps its amplitude; the paper's form reads the half-step velocity in the drift and
// loses amplitude (tests/sph/testTimeIntegration.C).
//
// Fluid particles move; boundary particles move only with their body (the solver sets
// their pose); their density is integrated when the wall treatment says so.

#include <memory>
#include <string>

#include <cstddef>
#include <cstdint>

namespace swf {

struct ParticleSet;
struct SphFields;

// The arrays a time integrator updates, over n particles.
struct IntegrationState
{
    std::size_t n = 0;
    double *x, *z, *u, *w, *rho;
    const double *ax, *az, *drhodt;     // the rates of the last evaluation
    double *uOld, *wOld, *rhoOld;       // the state of t^n, kept through the step
    const std::uint8_t* type;
    bool boundaryDensity = true;        // boundary particles integrate their density

    static IntegrationState of(ParticleSet& P, SphFields& f, bool boundaryDensity);
};

class TimeIntegrator
{
public:
    virtual ~TimeIntegrator() = default;
    virtual std::string typeName() const = 0;
    // v, r, rho to n+1/2 (keeping the state of t^n in uOld, wOld, rhoOld).
    virtual void predict(IntegrationState& s, double dt) const = 0;
    // v, rho to n+1 from the state of t^n and the rates at n+1/2.
    void correct(IntegrationState& s, double dt) const;
    // r^(n+1) = r^(n+1/2) + dt/2 v^(n+1).
    void updatePositions(IntegrationState& s, double dt) const;
};

class PredictorCorrector : public TimeIntegrator
{
public:
    std::string typeName() const override { return "predictorCorrector"; }
    void predict(IntegrationState& s, double dt) const override;
};

class Symplectic : public TimeIntegrator
{
public:
    std::string typeName() const override { return "symplectic"; }
    void predict(IntegrationState& s, double dt) const override;
};

} // namespace swf
