// The dynamic wall's density clamp (dynamicWall.H), chosen as
//   wallTreatment { type dynamic; clampDensity yes; }   (or no)
// yes: boundary particles keep rho >= rho0, so p >= 0 and a wall never pulls the fluid;
// no:  a boundary particle below rho0 keeps its density and gets the negative pressure
//      of the equation of state, and pulls the fluid next to it.

#include <gtest/gtest.h>

#include <memory>

#include "dictionary.H"
#include "sphSolver.H"

using namespace swf;

namespace {

constexpr double dx = 0.01, rho0 = 1000;

// Water at rest at rho0 (p = 0) in an open box with four rows of wall particles, no
// gravity: every force on the fluid comes from the walls' pressure.
ParticleSet openBox()
{
    ParticleSet P;
    P.dx = dx;
    const int nx = 12, nz = 8, layers = 4;
    for (int k = -layers; k < nz; ++k)
        for (int i = -layers; i < nx + layers; ++i)
        {
            const bool inside = i >= 0 && i < nx && k >= 0;
            P.add((i + 0.5) * dx, (k + 0.5) * dx, inside ? ParticleType::fluid : ParticleType::wall);
        }
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        P.rho[i] = rho0;
        P.mass[i] = rho0 * dx * dx;
    }
    return P;
}

struct Tank
{
    ParticleSet P = openBox();
    std::unique_ptr<SphSolver> solver;
    explicit Tank(const std::string& clamp)
    {
        const SphSchemes schemes = SphSchemes::read(Dictionary::parse(
            "soundSpeed { reference flowSpeed; speed 1; coefficient 10; }\n"
            "densityDiffusion { type none; }\n"
            "wallTreatment { type dynamic; clampDensity " + clamp + "; }\n",
            "system/sphSchemes"));
        PhysicalProperties props;
        props.gz = 0;
        solver = std::make_unique<SphSolver>(P, schemes, props, std::vector<std::unique_ptr<BodyMotion>>{});
    }
    // Boundary particles below rho0 (as behind a flap moving away), one of them above.
    void expandWalls()
    {
        for (std::size_t i = 0; i < P.size(); ++i)
            if (!P.isFluid(i)) P.rho[i] = 0.995 * rho0;
        P.rho[0] = 1.003 * rho0;
    }
    void rates()
    {
        solver->searchNeighbours();
        solver->evaluateRates(false);
    }
};

} // namespace

TEST(WallDensityClamp, yesKeepsBoundaryDensityAtOrAboveRho0)
{
    Tank tank("yes");
    EXPECT_NE(tank.solver->schemes().wallTreatment->describe().find("clamped"), std::string::npos);
    tank.expandWalls();
    const std::int64_t denser = tank.P.id[0];
    tank.rates();
    const TaitEquationOfState& eos = tank.solver->eos();
    for (std::size_t i = 0; i < tank.P.size(); ++i)
    {
        if (tank.P.isFluid(i)) continue;
        EXPECT_GE(tank.P.rho[i], rho0) << i;
        EXPECT_GE(tank.P.p[i], 0.0) << i;
        if (tank.P.id[i] == denser)
        {
            EXPECT_EQ(tank.P.rho[i], 1.003 * rho0) << "a denser wall particle keeps its density";
            EXPECT_NEAR(tank.P.p[i], eos.pressure(1.003 * rho0), 1e-9 * eos.B);
            EXPECT_GT(tank.P.p[i], 0.0);
        }
        else
            EXPECT_EQ(tank.P.rho[i], rho0);
    }
    // The walls push or do nothing: no fluid particle is pulled towards the floor.
    for (std::size_t i = 0; i < tank.P.size(); ++i)
        if (tank.P.isFluid(i)) { EXPECT_GE(tank.solver->fields().az[i], -1e-9) << i; }
}

TEST(WallDensityClamp, noLetsTheBoundaryKeepItsDensityAndANegativePressure)
{
    Tank tank("no");
    EXPECT_NE(tank.solver->schemes().wallTreatment->describe().find("not clamped"), std::string::npos);
    tank.expandWalls();
    tank.rates();
    const TaitEquationOfState& eos = tank.solver->eos();
    // p = B [(rho/rho0)^7 - 1] at rho = 0.995 rho0: -0.0345 B.
    const double pExpanded = eos.B * (std::pow(0.995, 7) - 1);
    std::size_t expanded = 0;
    for (std::size_t i = 0; i < tank.P.size(); ++i)
    {
        if (tank.P.isFluid(i) || tank.P.rho[i] != 0.995 * rho0) continue;
        ++expanded;
        EXPECT_NEAR(tank.P.p[i], pExpanded, 1e-9 * eos.B) << i;
    }
    EXPECT_EQ(expanded, tank.P.count(ParticleType::wall) - 1);
    // The floor's suction pulls the bottom fluid row down (a pressure gradient of
    // -pExpanded over a few dx: tens of m/s^2 here; the bound is 1 % of p / (rho0 dx)).
    double az = 0;
    for (std::size_t i = 0; i < tank.P.size(); ++i)
        if (tank.P.isFluid(i) && tank.P.z[i] < dx && tank.P.x[i] > 4 * dx && tank.P.x[i] < 8 * dx)
            az = std::min(az, tank.solver->fields().az[i]);
    EXPECT_LT(az, 0.01 * pExpanded / (rho0 * dx));
}
