#include "sphSolver.H"

#include <algorithm>
#include <cmath>
#include <limits>

#include "freeSurface.H"
#include "pairPasses.H"
#include "runTime.H"
#include "shifting.H"
#include "timeIntegrator.H"
#include "wallTreatment.H"

namespace swf {

namespace {
using Clock = std::chrono::steady_clock;
constexpr std::uint8_t fluidType = std::uint8_t(ParticleType::fluid);

// Whether the chosen viscous term reads local sound speeds (SphFields::c).
bool needsSoundSpeed(const ViscosityChoice& v)
{
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::needsSoundSpeed; }, v);
}
} // namespace

double soundSpeed(const SphSchemes& s, const PhysicalProperties& props)
{
    if (s.soundSpeed.reference == "waterDepth")
    {
        if (!(props.stillWaterLevel > 0))
            fatal("soundSpeed: reference waterDepth (the default preset's) needs the waterDepth of a wavemaker in "
                  "constant/waveProperties; for a case without waves use soundSpeed { reference flowSpeed; speed "
                  "<largest expected speed, e.g. sqrt(g d)>; coefficient 10; } in system/sphSchemes");
        return s.soundSpeed.coefficient * std::sqrt(std::hypot(props.gx, props.gz) * props.stillWaterLevel);
    }
    if (s.soundSpeed.reference == "waveCelerity")
    {
        if (!(props.waveCelerity > 0))
            fatal("soundSpeed: reference waveCelerity needs a wavemaker in constant/waveProperties; for a case "
                  "without waves use soundSpeed { reference flowSpeed; speed <largest expected speed>; "
                  "coefficient 10; } in system/sphSchemes");
        return s.soundSpeed.coefficient * props.waveCelerity;
    }
    return s.soundSpeed.coefficient * s.soundSpeed.speed;
}

SphSolver::SphSolver(ParticleSet& particles, const SphSchemes& schemes, const PhysicalProperties& props,
                     std::vector<std::unique_ptr<BodyMotion>> bodies, DomainDecomposition* domain)
    : P_(particles), domain_(domain), schemes_(schemes), props_(props), bodies_(std::move(bodies))
{
    dx_ = P_.dx;
    if (!(dx_ > 0)) fatal("the particles carry no spacing dx: regenerate them with blockParticles");
    h_ = schemes_.smoothingLengthRatio * dx_;
    eos_ = TaitEquationOfState(props_.rho0, swf::soundSpeed(schemes_, props_));
    kernel_ = makeKernel(schemes_, h_);
    viscosity_ = makeViscosity(schemes_, h_, props_.nu, eos_.c0);
    // The neighbour list holds pairs within support + skin and is kept until some
    // particle has moved skin/2: about 20 steps at Mach 0.01 and CFL 0.4.
    skin_ = 0.15 * h_;
    if (auto* dd = std::get_if<AntuonoDensityDiffusion>(&schemes_.densityDiffusion))
        dd->coefficient = dd->delta * h_ * eos_.c0;
    if (auto* dd = std::get_if<FourtakasDensityDiffusion>(&schemes_.densityDiffusion))
    {
        dd->coefficient = 2.0 * dd->delta * h_ * eos_.c0;
        dd->rho0 = props_.rho0;
        dd->gOverB = props_.rho0 * std::hypot(props_.gx, props_.gz) / eos_.B;
        dd->invGamma = 1.0 / eos_.gamma;
    }
    f_.resize(P_.size(), schemes_.wallTreatment->ghostVelocities(), needsSoundSpeed(viscosity_),
              schemes_.wallTreatment->continuitySeesGhostVelocity());
    // The high-pass continuity correction's averaging time: meanPeriods of the wavemaker's
    // period. The default preset's correction is a wave tank's: a case without a wavemaker (a
    // dam break, a tank at rest, a sloshing tank) keeps the plain equation. Its running mean
    // travels with the particles (a restart has read it from the time folder: kept).
    if (auto* hp = std::get_if<BonetLokHighPassContinuityCorrection>(&schemes_.gradientCorrection))
    {
        if (hp->meanPeriods > 0 && !(props_.wavePeriod > 0) && !hp->presetChoice)
            fatal("system/sphSchemes: kernelGradientCorrection's meanPeriods counts the wavemaker's periods, and "
                  "this case has no wavemaker (constant/waveProperties): give the averaging time as meanTime [s]");
        if (hp->meanPeriods > 0) hp->meanTime = hp->meanPeriods * props_.wavePeriod;
        if (hp->meanTime > 0) P_.holdContinuityCorrectionMean();
        else schemes_.gradientCorrection = NoKernelGradientCorrection{};
    }
    if (schemes_.wallTreatment->needsGhostOffsetsFor(P_) && (!P_.hasGhostOffsets() || P_.ghostOffsetX.size() != P_.size()))
        fatal("wallTreatment " + schemes_.wallTreatment->typeName() + " needs the ghost-node offsets of the boundary "
              "particles (<case>/0/ghostOffset, written by blockParticles): rerun blockParticles");

    // The domain: the boundary particles' box, with room above for splashes.
    double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
    bool anyBoundary = false;
    for (std::size_t i = 0; i < P_.size(); ++i)
        if (P_.type[i] != fluidType)
        {
            anyBoundary = true;
            xmin = std::min(xmin, P_.x[i]); xmax = std::max(xmax, P_.x[i]);
            zmin = std::min(zmin, P_.z[i]); zmax = std::max(zmax, P_.z[i]);
        }
    xmin = globalMin(xmin); zmin = globalMin(zmin); xmax = globalMax(xmax); zmax = globalMax(zmax);
    anyBoundary = globalMax(anyBoundary ? 1.0 : 0.0) > 0;
    if (!anyBoundary) fatal("the case has no wall or body particles: the fluid would fall forever");
    const double margin = 10 * h_;
    domainXmin_ = xmin - margin;
    domainXmax_ = xmax + margin;
    domainZmin_ = zmin - margin;
    domainZmax_ = zmax + std::max(margin, zmax - zmin);
    buildStages();
}

SphSolver::~SphSolver() = default;

IntegrationState SphSolver::integrationState()
{
    return IntegrationState::of(P_, f_, schemes_.wallTreatment->integratesDensity());
}

double SphSolver::support() const
{
    return std::visit([](const auto& k) { return k.support(); }, kernel_);
}

std::size_t SphSolver::timer(const std::string& name)
{
    for (std::size_t k = 0; k < timers_.size(); ++k)
        if (timers_[k].first == name) return k;
    timers_.emplace_back(name, 0.0);
    return timers_.size() - 1;
}

void SphSolver::addTime(std::size_t t, Clock::time_point since)
{
    timers_[t].second += std::chrono::duration<double>(Clock::now() - since).count();
}

std::vector<std::pair<std::string, double>> SphSolver::profile() const
{
    std::vector<std::pair<std::string, double>> p;
    for (const auto& t : timers_)
        if (t.second > 0) p.push_back(t);
    return p;
}

void SphSolver::addStage(std::unique_ptr<Stage> stage)
{
    if (steps_ > 0) throw std::logic_error("SphSolver::addStage after the first step");
    added_.push_back(std::move(stage));
    buildStages();
}

void SphSolver::runHook(StageHook hook, StepContext& step)
{
    for (auto& s : added_)
        if (s->hook() == hook) s->run(step);
}

namespace {

// The shifting models as stages of the step.
using ShiftingStageRegistry = Registry<std::function<void(StepContext&)>(SphSolver*)>;
const ShiftingStageRegistry& shiftingStages()
{
    static const auto r = [] {
        ShiftingStageRegistry reg("shifting type");
        reg.add("xu", [](SphSolver* s) {
            return std::function<void(StepContext&)>([s](StepContext& c) {
                const ShiftingScheme& sh = s->schemes().shifting;
                shiftParticles(s->neighbours(), c.particles, c.fields, s->support(), sh.coefficient, s->maxSpeed(), c.dt,
                               sh.shiftFreeSurface, sh.fullSupportFraction * double(s->largestNeighbourCount()));
            });
        });
        reg.add("deltaPlus", [](SphSolver* s) {
            return std::function<void(StepContext&)>([s](StepContext& c) {
                const ShiftingScheme& sh = s->schemes().shifting;
                const double support = s->support();
                // C CFL Ma (2h)^2, with the step's own CFL number c0 dt / h.
                const double scale = sh.coefficient * (s->c0() * c.dt / s->h()) * (s->maxSpeed() / s->c0()) *
                                     support * support;
                std::visit([&](const auto& kernel) {
                    shiftParticlesDeltaPlus(kernel, s->neighbours(), c.particles, c.fields, s->dx(), scale,
                                            sh.surfaceFraction * double(s->largestNeighbourCount()),
                                            sh.taylorCorrection);
                }, s->kernel());
            });
        });
        return reg;
    }();
    return r;
}

} // namespace

// The step of the paper (physics.md sec. 5), stage by stage; the hooks run the stages
// of constant/sphModels. What a model that is off would do is not in the list.
void SphSolver::buildStages()
{
    stages_.clear();
    const auto add = [&](const std::string& name, std::function<void(StepContext&)> run) {
        stages_.push_back({name, std::move(run), timer(name)});
    };
    const auto hook = [&](StageHook h) {
        for (auto& s : added_)
            if (s->hook() == h)
            {
                Stage* stage = s.get();
                add(stage->name(), [stage](StepContext& c) { stage->run(c); });
            }
    };
    const TimeIntegrator& integrator = *schemes_.timeIntegration;

    add("neighbourSearch", [this](StepContext&) { searchNeighbours(); });
    hook(StageHook::beforeStep);
    timerKernelSums_ = timer("kernelSums");
    timerBoundary_ = timer("boundary");
    timerForces_ = timer("forces");
    // The rates time their own parts; the afterForces stages run inside them (once per
    // evaluation) and are timed together.
    const std::size_t hooksTimer = timer("afterForces stages");
    const auto ratesAndHooks = [this, hooksTimer](StepContext& c, bool filter, double tEval) {
        evaluateRates(filter);
        c.tEval = tEval;
        const auto t0 = Clock::now();
        for (auto& s : added_)
            if (s->hook() == StageHook::afterForces) s->run(c);
        addTime(hooksTimer, t0);
    };
    stages_.push_back({"rates", [=](StepContext& c) { ratesAndHooks(c, false, c.t); }, hooksTimer});
    add("predict", [this, &integrator](StepContext& c) {
        // Bound on a particle's motion in this step (shifting moves it far less), for the next search.
        lastStepMotion_ = 1.5 * maxSpeed() * c.dt;
        IntegrationState state = integrationState();
        integrator.predict(state, c.dt);
        moveBodies(c.t + 0.5 * c.dt);
    });
    stages_.push_back({"ratesFiltered", [=](StepContext& c) { ratesAndHooks(c, true, c.t + 0.5 * c.dt); },
                       hooksTimer});
    add("correct", [this, &integrator](StepContext& c) {
        IntegrationState state = integrationState();
        integrator.correct(state, c.dt);
    });
    if (const auto* hp = std::get_if<BonetLokHighPassContinuityCorrection>(&schemes_.gradientCorrection))
        add("continuityCorrectionMean", [this, T = hp->meanTime](StepContext& c) {
            updateContinuityCorrectionMean(P_.continuityCorrectionMean, f_.continuityIncrement, P_.type, c.dt / T);
        });
    hook(StageHook::afterCorrector);
    if (schemes_.freeSurfaceCorrection.enabled)
        add("freeSurfaceVelocityCorrection", [this](StepContext&) {
            const double epsilon = schemes_.freeSurfaceCorrection.factor(dx_);
            std::visit([&](const auto& kernel) { correctFreeSurfaceVelocity(kernel, neighbours_, P_, f_, epsilon); },
                       kernel_);
        });
    add("positions", [this, &integrator](StepContext& c) {
        IntegrationState state = integrationState();
        integrator.updatePositions(state, c.dt);
        moveBodies(c.t + c.dt);
    });
    if (schemes_.shifting.enabled) add("shifting", shiftingStages().make(schemes_.shifting.type, this));
    if (schemes_.densityReinitialisation.enabled)
        add("densityReinitialisation", [this](StepContext&) {
            if ((steps_ + 1) % schemes_.densityReinitialisation.interval == 0) reinitialiseDensity();
        });
    hook(StageHook::afterStep);
    if (domain_) insertHaloRefreshes();
}

std::vector<std::string> SphSolver::stageNames() const
{
    std::vector<std::string> names;
    for (const auto& s : stages_) names.push_back(s.name);
    return names;
}

double SphSolver::step(RunTime& runTime)
{
    return step(runTime.value(), [&](double stable) { return runTime.adjustDeltaT(stable); });
}

double SphSolver::step(double t, const std::function<double(double)>& chooseDeltaT)
{
    StepContext c{*this, P_, f_, t, 0.0, t};
    bool dtChosen = false;
    for (auto& stage : stages_)
    {
        // The step size is known once the rates of t^n are (the force limit reads a^n).
        if (!dtChosen && stage.name == "predict")
        {
            c.dt = chooseDeltaT(stableDeltaT());
            dtChosen = true;
        }
        const auto t0 = Clock::now();
        stage.run(c);
        if (stage.name != "rates" && stage.name != "ratesFiltered") addTime(stage.timer, t0);
    }
    ++steps_;
    return c.dt;
}

void SphSolver::setHydrostaticState()
{
    double zs = props_.stillWaterLevel;
    if (!(zs > 0))
    {
        zs = -1e300;
        for (std::size_t i = 0; i < P_.size(); ++i)
            if (P_.type[i] == fluidType) zs = std::max(zs, P_.z[i]);
        zs = globalMax(zs) + 0.5 * dx_;
    }
    const double g = std::hypot(props_.gx, props_.gz);
    for (std::size_t i = 0; i < P_.size(); ++i)
    {
        P_.rho[i] = eos_.hydrostaticDensity(zs - P_.z[i], g);
        P_.p[i] = eos_.pressure(P_.rho[i]);
        P_.mass[i] = P_.rho[i] * dx_ * dx_;
    }
}

void SphSolver::searchNeighbours()
{
    if (!rebuild_)
    {
        // A pair can close in by twice the largest displacement since the search, and the
        // list serves until the end of the step: allow for one more step's motion.
        double d2 = 0;
#pragma omp parallel for schedule(static) reduction(max : d2)
        for (std::size_t i = 0; i < P_.size(); ++i)
            if (owned(i))
            {
                const double ex = P_.x[i] - xBuild_[i], ez = P_.z[i] - zBuild_[i];
                d2 = std::max(d2, ex * ex + ez * ez);
            }
        rebuild_ = 2.0 * (std::sqrt(globalMax(d2)) + lastStepMotion_) >= skin_;
    }
    if (rebuild_)
    {
        if (domain_) rebuildDecomposition();
        cells_.sortByCell(P_, support() + skin_);
        if (domain_) domain_->reorder(cells_.order());
        neighbours_.build(cells_, P_, support() + skin_);
        xBuild_ = P_.x;
        zBuild_ = P_.z;
        rebuild_ = false;
        ++builds_;
    }
}

void SphSolver::updatePressure()
{
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P_.size(); ++i)
        if (P_.type[i] == fluidType) P_.p[i] = eos_.pressure(P_.rho[i]);
}

void SphSolver::updateMass()
{
    // Paper (physics.md eq. 14 text): m_i = rho_i / sum_j W_ij, every evaluation.
    if (schemes_.massRule != MassRule::numberDensity) return;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P_.size(); ++i) P_.mass[i] = P_.rho[i] * f_.V[i];
}

void SphSolver::evaluateRates(bool filterDensity)
{
    auto t0 = Clock::now();
    const DensityFilterChoice filter = filterDensity ? schemes_.densityFilter : DensityFilterChoice{NoDensityFilter{}};
    nMax_ = std::visit(
        [&](const auto& kernel, auto flt, auto factors) {
            return pairPasses::kernelSums<std::decay_t<decltype(kernel)>, decltype(flt), decltype(factors)>(
                kernel, neighbours_, P_, f_);
        },
        kernel_, filter, schemes_.gradientFactors);
    if (domain_) nMax_ = std::uint32_t(globalMax(double(nMax_)));
    if (filterDensity && std::holds_alternative<ShepardDensityFilter>(schemes_.densityFilter)) takeFilteredDensity();
    freeSurfaceCount_ = schemes_.freeSurface.detect ? detectFreeSurface(P_, f_, nMax_, schemes_.freeSurface.threshold) : 0;
    if (!schemes_.freeSurface.detect) std::fill(f_.freeSurface.begin(), f_.freeSurface.end(), 0);
    if (domain_) freeSurfaceCount_ = ownedFreeSurfaceCount();
    addTime(timerKernelSums_, t0);

    t0 = Clock::now();
    updateMass();
    updatePressure();
    schemes_.wallTreatment->apply(*this);
    if (needsSoundSpeed(viscosity_))
    {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < P_.size(); ++i) f_.c[i] = eos_.soundSpeed(P_.rho[i]);
    }
    addTime(timerBoundary_, t0);

    t0 = Clock::now();
    std::visit([&](auto& c) {
        if constexpr (std::decay_t<decltype(c)>::enabled)
        {
            const double full = c.momentsMeasure ? 1.0 : double(nMax_);
            c.minNeighbours = c.fullSupportFraction * full;
            c.blendNeighbours = c.blendFraction * full;
        }
    }, schemes_.gradientCorrection);
    if (std::holds_alternative<BonetLokHighPassContinuityCorrection>(schemes_.gradientCorrection))
        f_.continuityCorrectionMean = P_.continuityCorrectionMean.data();
    const bool boundaryContinuity = schemes_.wallTreatment->integratesDensity();
    const bool continuityGhostVelocity = schemes_.wallTreatment->continuitySeesGhostVelocity();
    std::visit(
        [&](const auto& kernel, const auto& correction, const auto& viscosity, const auto& diffusion, auto factors) {
            pairPasses::forces<decltype(factors)>(kernel, correction, viscosity, diffusion, neighbours_, P_, f_,
                                                  props_.gx, props_.gz, boundaryContinuity, continuityGhostVelocity);
        },
        kernel_, schemes_.gradientCorrection, viscosity_, schemes_.densityDiffusion, schemes_.gradientFactors);
    addTime(timerForces_, t0);
}

void SphSolver::takeFilteredDensity()
{
    const bool boundaryDensity = schemes_.wallTreatment->integratesDensity();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P_.size(); ++i)
        if (boundaryDensity || P_.type[i] == fluidType) P_.rho[i] = f_.rhoFiltered[i];
}

void SphSolver::reinitialiseDensity()
{
    std::visit(
        [&](const auto& kernel) {
            pairPasses::kernelSums<std::decay_t<decltype(kernel)>, ShepardDensityFilter, ComputedGradientFactors>(
                kernel, neighbours_, P_, f_);
        },
        kernel_);
    takeFilteredDensity();
}

void SphSolver::moveBodies(double t)
{
    bodyTime_ = t;
    for (const auto& b : bodies_) b->move(P_, t);
}

double SphSolver::maxSpeed() const
{
    double v2 = 0;
#pragma omp parallel for schedule(static) reduction(max : v2)
    for (std::size_t i = 0; i < P_.size(); ++i)
        if (P_.type[i] == fluidType && owned(i)) v2 = std::max(v2, P_.u[i] * P_.u[i] + P_.w[i] * P_.w[i]);
    return std::sqrt(globalMax(v2));
}

double SphSolver::maxDensityDeviation() const
{
    double d = 0;
#pragma omp parallel for schedule(static) reduction(max : d)
    for (std::size_t i = 0; i < P_.size(); ++i)
        if (P_.type[i] == fluidType && owned(i)) d = std::max(d, std::abs(P_.rho[i] / props_.rho0 - 1.0));
    return globalMax(d);
}

double SphSolver::totalFluidMass() const
{
    double m = 0;
    for (std::size_t i = 0; i < P_.size(); ++i)
        if (P_.type[i] == fluidType && owned(i)) m += P_.mass[i];
    return globalSum(m);
}

double SphSolver::stableDeltaT() const
{
    const double vRef = (schemes_.timeStep.velocity == "waveCelerity" && props_.waveCelerity > 0)
                            ? props_.waveCelerity
                            : maxSpeed();
    double dt = schemes_.timeStep.CFL * h_ / (eos_.c0 + vRef);
    double a2 = 0;
#pragma omp parallel for schedule(static) reduction(max : a2)
    for (std::size_t i = 0; i < P_.size(); ++i)
        if (P_.type[i] == fluidType && owned(i)) a2 = std::max(a2, f_.ax[i] * f_.ax[i] + f_.az[i] * f_.az[i]);
    a2 = globalMax(a2);
    if (a2 > 0) dt = std::min(dt, 0.25 * std::sqrt(h_ / std::sqrt(a2)));
    return dt;
}

BlowUp SphSolver::check() const
{
    BlowUp b;
    const double lo = schemes_.densityMin * props_.rho0, hi = schemes_.densityMax * props_.rho0;
    for (std::size_t i = 0; i < P_.size(); ++i)
    {
        if (P_.type[i] != fluidType || !owned(i)) continue;
        const double vals[] = {P_.x[i], P_.z[i], P_.u[i], P_.w[i], P_.rho[i]};
        std::string reason;
        if (!std::all_of(std::begin(vals), std::end(vals), [](double v) { return std::isfinite(v); }))
            reason = "a position, velocity or density is not a number";
        else if (P_.x[i] < domainXmin_ || P_.x[i] > domainXmax_ || P_.z[i] < domainZmin_ || P_.z[i] > domainZmax_)
            reason = "the particle left the domain";
        else if (P_.rho[i] < lo || P_.rho[i] > hi)
            reason = "density " + std::to_string(P_.rho[i]) + " kg/m^3 is outside the band (" + std::to_string(lo) +
                     ", " + std::to_string(hi) + ") of system/sphSchemes checks.densityRange";
        if (!reason.empty() && (!b.happened || P_.id[i] < b.particleId))
        {
            b.happened = true;
            b.reason = reason;
            b.particleId = P_.id[i];
            b.x = P_.x[i];
            b.z = P_.z[i];
        }
    }
    return domain_ ? agreeOnBlowUp(b) : b;
}

} // namespace swf
