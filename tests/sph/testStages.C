// Stages of the step (stage.H): a stage added through the registry runs at its hook,
// inside SphSolver::step, without any change to the step or to the application.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "dictionary.H"
#include "sphSolver.H"
#include "stage.H"

using namespace swf;

namespace {

// A still block of water in a box of wall particles, without gravity: at rest, at rho0,
// every force is zero, so what a stage adds is all there is.
ParticleSet boxOfWater(double dx)
{
    ParticleSet P;
    P.dx = dx;
    const int nx = 12, nz = 8, layers = 3;
    for (int k = -layers; k < nz + layers; ++k)
        for (int i = -layers; i < nx + layers; ++i)
        {
            const bool inside = i >= 0 && i < nx && k >= 0 && k < nz;
            P.add((i + 0.5) * dx, (k + 0.5) * dx, inside ? ParticleType::fluid : ParticleType::wall);
        }
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        P.rho[i] = 1000;
        P.mass[i] = 1000 * dx * dx;
    }
    return P;
}

struct Tank
{
    ParticleSet P = boxOfWater(0.01);
    std::unique_ptr<SphSolver> solver;
    Tank()
    {
        const SphSchemes schemes = SphSchemes::read(
            Dictionary::parse("soundSpeed { reference flowSpeed; speed 1; coefficient 10; }\n"
                              "viscosity { type laminar; }\n",     // no wall friction: only the stage's force
                              "system/sphSchemes"));
        PhysicalProperties props;
        props.gz = 0;
        solver = std::make_unique<SphSolver>(P, schemes, props, std::vector<std::unique_ptr<BodyMotion>>{});
    }
};

} // namespace

TEST(Stages, aStageFromTheRegistryRunsInTheStep)
{
    Tank tank;
    const Dictionary models = Dictionary::parse("drive { type uniformBodyForce; value (0.5 0 -0.25); }\n",
                                                "constant/sphModels");
    const Dictionary& d = models.subDict("drive");
    tank.solver->addStage(stageRegistry().select(d, "type", "", "drive", d, *tank.solver));

    // It sits at its hook: inside the rates (afterForces), not as a stage of its own.
    const auto names = tank.solver->stageNames();
    EXPECT_EQ(std::count(names.begin(), names.end(), "drive"), 0);

    const double dt = 1e-4;
    tank.solver->step(0.0, [&](double) { return dt; });
    // v^(n+1) = v^n + dt a^(n+1/2) with a = the body force, for every fluid particle (to
    // 1e-3 of it: the particles next to the no-slip walls feel the viscous drag of the
    // first step, 1e-6 of it). Run twice per evaluation, or not at all, it is off by 100 %.
    for (std::size_t i = 0; i < tank.P.size(); ++i)
        if (tank.P.isFluid(i))
        {
            EXPECT_NEAR(tank.P.u[i], 0.5 * dt, 1e-3 * 0.5 * dt) << i;
            EXPECT_NEAR(tank.P.w[i], -0.25 * dt, 1e-3 * 0.25 * dt) << i;
        }
        else
            EXPECT_EQ(tank.P.u[i], 0.0);
}

TEST(Stages, withoutTheStageTheWaterStaysAtRest)
{
    Tank tank;
    tank.solver->step(0.0, [](double) { return 1e-4; });
    for (std::size_t i = 0; i < tank.P.size(); ++i) EXPECT_NEAR(tank.P.u[i], 0.0, 1e-12) << i;
}

namespace {
// A stage written in the test itself, registered at run time: what a new model does.
class CountSteps : public Stage
{
public:
    CountSteps(const std::string& name, int* counter) : name_(name), counter_(counter) {}
    const std::string& name() const override { return name_; }
    StageHook hook() const override { return StageHook::afterStep; }
    void run(StepContext&) override { ++*counter_; }

private:
    std::string name_;
    int* counter_;
};
int counted = 0;
} // namespace

TEST(Stages, aNewStageTypeIsOneRegistryLine)
{
    if (!stageRegistry().has("countSteps"))
        stageRegistry().add("countSteps", [](const std::string& n, const Dictionary&, const SphSolver&) {
            return std::unique_ptr<Stage>(std::make_unique<CountSteps>(n, &counted));
        });
    Tank tank;
    const Dictionary d = Dictionary::parse("type countSteps;\n", "constant/sphModels");
    tank.solver->addStage(stageRegistry().select(d, "type", "", "counter", d, *tank.solver));
    const auto names = tank.solver->stageNames();
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(names.back(), "counter");     // afterStep: the last stage of the step
    counted = 0;
    for (int n = 0; n < 3; ++n) tank.solver->step(n * 1e-4, [](double) { return 1e-4; });
    EXPECT_EQ(counted, 3);
}

TEST(Stages, anUnknownStageTypeListsTheValidOnes)
{
    Tank tank;
    const Dictionary d = Dictionary::parse("type uniformBodyForse;\n", "constant/sphModels");
    try
    {
        tank.solver->addStage(stageRegistry().select(d, "type", "", "x", d, *tank.solver));
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("constant/sphModels:1"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'uniformBodyForce'"), std::string::npos) << m;
    }
}
