#pragma once
// The weakly compressible SPH solver of the regular-wave tank (physics.md sec. 5):
// the particle state, the method's choices, and the sub-steps of one time step of
// the predictor-corrector scheme (eq. 18), each a named member so that the
// application's loop reads like the paper's algorithm.

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "bodyMotion.H"
#include "cellList.H"
#include "equationOfState.H"
#include "neighbourList.H"
#include "particleSet.H"
#include "sphFields.H"
#include "sphSchemes.H"

namespace swf {

struct PhysicalProperties
{
    double rho0 = 1000;              // constant/transportProperties
    double nu = 1e-6;
    double gx = 0, gz = -9.81;       // constant/g
    double waveCelerity = 0;         // lambda/T of the wavemaker, 0 without one
    double stillWaterLevel = 0;      // z of the still surface (hydrostatic start)
};

// Why a run must stop, with the particle and the step (see SphSolver::check).
struct BlowUp
{
    bool happened = false;
    std::string reason;
    std::int64_t particleId = -1;
    double x = 0, z = 0;
};

class SphSolver
{
public:
    SphSolver(ParticleSet& particles, const SphSchemes& schemes, const PhysicalProperties& props,
              std::vector<std::unique_ptr<BodyMotion>> bodies);

    // Fresh start: hydrostatic density and pressure below the still-water level, and
    // masses rho dx^2 (no start-up shock).
    void setHydrostaticState();
    // Put the bodies at their pose of time t (start and restart).
    void initialiseBodies(double t) { moveBodies(t); }

    // -- The sub-steps of one step (physics.md sec. 5) --------------------------------
    void searchNeighbours();                    // 1. cell sort and neighbour list on r^n
                                                //    (kept while every particle moved < skin/2)
    // The next searchNeighbours() rebuilds: after a write, so that a restart from that
    // time and the run that goes on sort and search alike (bit-identical restarts).
    void requestNeighbourRebuild() { rebuild_ = true; }
    long neighbourBuilds() const { return builds_; }
    void evaluateRates(bool filterDensity);     // 2-3 / 5. V, L, free surface, p, drho/dt, dv/dt
    void predict(double t, double dt);          // 4. v, r, rho to n+1/2; bodies to t + dt/2
    void correct(double dt);                    // 6. v, rho to n+1
    void correctFreeSurfaceVelocity();          // 7. eq. 16 on flagged particles
    void updatePositions(double t, double dt);  // 8. r^(n+1); bodies to t + dt
    void shift(double dt);                      // 9. eq. 17

    // Stable step: CFL h / (c0 + celerity or vmax), and 0.25 sqrt(h / |a|max).
    double stableDeltaT() const;

    // NaN, a particle outside the domain, or a density outside the band.
    BlowUp check() const;

    // -- Numbers for the log -------------------------------------------------------
    double maxSpeed() const;                    // over fluid particles
    double maxDensityDeviation() const;         // max |rho/rho0 - 1| over fluid
    double totalFluidMass() const;
    std::size_t freeSurfaceCount() const { return freeSurfaceCount_; }
    std::size_t pairCount() const { return neighbours_.pairs(); }

    double c0() const { return eos_.c0; }
    double h() const { return h_; }
    double support() const;
    const TaitEquationOfState& eos() const { return eos_; }
    const ParticleSet& particles() const { return P_; }
    const SphFields& fields() const { return f_; }
    const SphSchemes& schemes() const { return schemes_; }
    const std::vector<std::unique_ptr<BodyMotion>>& bodies() const { return bodies_; }
    const PhysicalProperties& properties() const { return props_; }

    // Wall-clock seconds per phase, for the end-of-run profile.
    enum Phase { neighbourSearch, kernelSums, forces, corrections, integration, nPhases };
    static const char* phaseName(int p);
    const std::array<double, nPhases>& phaseSeconds() const { return phaseSeconds_; }

private:
    ParticleSet& P_;
    SphSchemes schemes_;
    PhysicalProperties props_;
    std::vector<std::unique_ptr<BodyMotion>> bodies_;
    TaitEquationOfState eos_;
    KernelChoice kernel_;
    ViscosityChoice viscosity_;
    double dx_ = 0, h_ = 0, skin_ = 0;
    CellList cells_;
    NeighbourList neighbours_;
    SphFields f_;
    std::uint32_t nMax_ = 0;
    std::size_t freeSurfaceCount_ = 0;
    double domainXmin_ = 0, domainXmax_ = 0, domainZmin_ = 0, domainZmax_ = 0;
    std::array<double, nPhases> phaseSeconds_{};
    double bodyTime_ = 0;               // time of the bodies' current pose
    bool rebuild_ = true;
    double lastStepMotion_ = 0;
    long builds_ = 0;
    std::vector<double> xBuild_, zBuild_;   // positions at the last neighbour search

    void moveBodies(double t);
    void updatePressure();
    void updateMass();
    void addTime(Phase p, std::chrono::steady_clock::time_point since);
};

// c0 from the choice of system/sphSchemes (coefficient x reference speed).
double soundSpeed(const SphSchemes& schemes, const PhysicalProperties& props);

} // namespace swf
