#pragma once
// A stage of the time step: a named piece of work that the solver runs at a hook point
// of SphSolver::step(). The method's own sub-steps (search, kernel sums, boundary,
// forces, predict, correct, corrections) are the fixed frame of the step; what a case
// adds (a damping zone, a relaxation zone, a body coupling, a uniform body force) is a
// Stage registered at one of the hooks, not an edit of the step or of main.
//
//   constant/sphModels              (optional; one entry per added stage)
//   dampingZone { type dampingZone; ... }      // the stage's own keywords
//
// Each type is one line of stageRegistry() (stages.C). A stage sees the solver's state
// through StepContext and may change the particles' velocities, positions or
// accelerations at its hook; it must not reorder particles.

#include <memory>
#include <string>

#include "registry.H"

namespace swf {

class SphSolver;
struct ParticleSet;
struct SphFields;

// Where in the step a stage runs (SphSolver::step()).
enum class StageHook
{
    beforeStep,       // after the neighbour search of r^n, before any rate
    afterForces,      // after every evaluation of the rates (twice a step for the
                      // predictor-corrector: a^n, a^(n+1/2)): a body force adds to ax, az
    afterCorrector,   // after v^(n+1), rho^(n+1), before the corrections (a damping zone)
    afterStep         // after the positions and the corrections of r^(n+1)
};
const char* hookName(StageHook hook);

// What a stage sees: the solver (read-only numbers: h, dx, c0, the schemes), the
// particles and the derived fields to change, and the step's times.
struct StepContext
{
    const SphSolver& solver;
    ParticleSet& particles;
    SphFields& fields;
    double t;       // time at the start of the step, t^n
    double dt;      // the step
    double tEval;   // time of the state being evaluated (t^n or t^n + dt/2 at afterForces)
};

class Stage
{
public:
    virtual ~Stage() = default;
    virtual const std::string& name() const = 0;     // the entry's name in constant/sphModels
    virtual StageHook hook() const = 0;
    virtual void run(StepContext& step) = 0;
    // One line for the log: what the stage does, in numbers.
    virtual std::string describe() const { return name(); }
};

// The stage types of constant/sphModels: name -> factory(entry name, entry, solver).
using StageRegistry = Registry<std::unique_ptr<Stage>(const std::string&, const Dictionary&, const SphSolver&)>;
StageRegistry& stageRegistry();

} // namespace swf
