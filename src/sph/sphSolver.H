#pragma once
// The weakly compressible SPH solver of the regular-wave tank (physics.md sec. 5): the
// particle state, the method's choices, and one time step as an ordered list of named
// stages (step()), so that the step reads like the paper's algorithm and a case adds a
// stage (constant/sphModels, stage.H) without editing it.
//
// The stages of a step, in order (those of a model that is off are not in the list):
//   neighbourSearch       cell sort and neighbour list on r^n (kept while every particle
//                         moved < skin/2)
//   <beforeStep hooks>
//   rates                 kernel sums (V, N, L), free surface, mass, boundary (wall
//                         treatment), p, forces: drho/dt^n, a^n      <afterForces hooks>
//   deltaT                CFL and force limits; the run control's adjustment
//   predict               the time integrator's half step; bodies to t + dt/2
//   rates (filtered)      the same at n+1/2, with the density filter   <afterForces hooks>
//   correct               v, rho to n+1                                 <afterCorrector hooks>
//   freeSurfaceVelocityCorrection   eq. 16
//   positions             r^(n+1); bodies to t + dt
//   shifting              eq. 17
//   densityReinitialisation   the Shepard filter applied to the state, every N steps
//   <afterStep hooks>
//
// A parallel run (mpirun -np N sphWaveFoam -parallel) gives the solver its
// DomainDecomposition: the search then migrates particles and builds the halo, halo
// refreshes join the step, and the numbers over the particles (time step, speeds,
// counts, the blow-up check) are reduced over the ranks (sphSolverParallel.C).

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bodyMotion.H"
#include "cellList.H"
#include "domainDecomposition.H"
#include "equationOfState.H"
#include "neighbourList.H"
#include "particleSet.H"
#include "sphFields.H"
#include "sphSchemes.H"
#include "stage.H"

namespace swf {

class RunTime;

struct PhysicalProperties
{
    double rho0 = 1000;              // constant/transportProperties
    double nu = 1e-6;
    double gx = 0, gz = -9.81;       // constant/g
    double waveCelerity = 0;         // lambda/T of the wavemaker, 0 without one
    double wavePeriod = 0;           // T of the wavemaker (Tp of a spectrum), 0 without one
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
    // `domain`: the decomposition of a parallel run (nullptr: serial); the particles are
    // then this rank's share, already distributed.
    SphSolver(ParticleSet& particles, const SphSchemes& schemes, const PhysicalProperties& props,
              std::vector<std::unique_ptr<BodyMotion>> bodies, DomainDecomposition* domain = nullptr);
    ~SphSolver();

    // Fresh start: hydrostatic density and pressure below the still-water level, and
    // masses rho dx^2 (no start-up shock).
    void setHydrostaticState();
    // Put the bodies at their pose of time t (start and restart).
    void initialiseBodies(double t) { moveBodies(t); }

    // Adds a stage at its hook (before the first step).
    void addStage(std::unique_ptr<Stage> stage);

    // One time step from t = runTime.value(): every stage in order. The step size is
    // the stable step adjusted by the run control (write times, end time); returns it.
    double step(RunTime& runTime);
    // The same from time t, with chooseDeltaT(stable step) giving the step size.
    double step(double t, const std::function<double(double)>& chooseDeltaT);

    // The stage names in order, with their hooks, for the log.
    std::vector<std::string> stageNames() const;

    // -- The sub-steps the stages call (public for tests and for stages) -----------------
    void searchNeighbours();
    // The next searchNeighbours() rebuilds: after a write, so that a restart from that
    // time and the run that goes on sort and search alike (bit-identical restarts).
    void requestNeighbourRebuild() { rebuild_ = true; }
    long neighbourBuilds() const { return builds_; }
    void evaluateRates(bool filterDensity);     // V, L, free surface, p, drho/dt, dv/dt
    void moveBodies(double t);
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
    std::uint32_t largestNeighbourCount() const { return nMax_; }

    double c0() const { return eos_.c0; }
    double h() const { return h_; }
    double dx() const { return dx_; }
    double support() const;
    double bodyTime() const { return bodyTime_; }
    const TaitEquationOfState& eos() const { return eos_; }
    const KernelChoice& kernel() const { return kernel_; }
    const NeighbourList& neighbours() const { return neighbours_; }
    // The cell list of the last neighbour search (cells of support + skin).
    const CellList& cells() const { return cells_; }
    const ParticleSet& particles() const { return P_; }
    const SphFields& fields() const { return f_; }
    const SphSchemes& schemes() const { return schemes_; }
    const std::vector<std::unique_ptr<BodyMotion>>& bodies() const { return bodies_; }
    const PhysicalProperties& properties() const { return props_; }
    // The state itself, for the wall treatment, the time integrator and the stages.
    ParticleSet& particlesForUpdate() { return P_; }
    SphFields& fieldsForUpdate() { return f_; }

    // -- A parallel run (sphSolverParallel.C) -------------------------------------------
    // The decomposition, nullptr in a serial run.
    const DomainDecomposition* domain() const { return domain_; }
    // Slot i is a particle of this rank, not a ghost (every slot of a serial run).
    bool owned(std::size_t i) const { return !domain_ || domain_->owned(i); }
    // Over every rank's particles (collective in a parallel run).
    std::size_t particleCount() const;
    std::size_t particleCount(ParticleType type) const;
    std::size_t totalPairCount() const;
    double haloWidth() const;

    // Wall-clock seconds per stage (the rates split into kernel sums, boundary and
    // forces), for the end-of-run profile.
    std::vector<std::pair<std::string, double>> profile() const;

private:
    struct NamedStage
    {
        std::string name;
        std::function<void(StepContext&)> run;
        std::size_t timer;                      // index into timers_
    };

    ParticleSet& P_;
    DomainDecomposition* domain_ = nullptr;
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
    double bodyTime_ = 0;               // time of the bodies' current pose
    bool rebuild_ = true;
    double lastStepMotion_ = 0;
    long builds_ = 0;
    long steps_ = 0;
    std::vector<double> xBuild_, zBuild_;   // positions at the last neighbour search

    std::vector<std::unique_ptr<Stage>> added_;          // from constant/sphModels or addStage
    std::vector<NamedStage> stages_;                     // the step, in order
    std::vector<std::pair<std::string, double>> timers_;
    std::size_t timerKernelSums_ = 0, timerBoundary_ = 0, timerForces_ = 0;

    void buildStages();
    void runHook(StageHook hook, StepContext& step);
    std::size_t timer(const std::string& name);
    void addTime(std::size_t timer, std::chrono::steady_clock::time_point since);
    void updatePressure();
    void updateMass();
    IntegrationState integrationState();
    void takeFilteredDensity();       // rho = rho^ (the Shepard filter's)
    void reinitialiseDensity();       // the filter applied to the state

    // The parallel path's hooks (sphSolverParallel.C); the identity in a serial run.
    double globalMax(double v) const;
    double globalMin(double v) const;
    double globalSum(double v) const;
    void rebuildDecomposition();                   // ghosts out, migrate, rebalance, ghosts in
    void insertHaloRefreshes();                    // the refresh stages of the step
    std::size_t ownedFreeSurfaceCount() const;
    BlowUp agreeOnBlowUp(const BlowUp& local) const;   // every rank gets the same report
};

// c0 from the choice of system/sphSchemes (coefficient x reference speed).
double soundSpeed(const SphSchemes& schemes, const PhysicalProperties& props);

} // namespace swf
