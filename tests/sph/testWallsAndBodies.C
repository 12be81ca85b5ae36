// One wall treatment for the fixed walls and another for the moving bodies
// (wallsAndBodies.H), read from
//   wallTreatment { type dynamic; clampDensity no; bodies { type mdbc; clampDensity no; } }
// In a box whose left wall is a body: the body's particles take mDBC's density from the
// fluid (a linear field, reproduced exactly), the fixed walls keep the density they
// integrate (dynamic), each with the pressure of its density. Swapping the two sets, or
// applying either treatment to every boundary particle, fails the test.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dictionary.H"
#include "sphSolver.H"
#include "wallsAndBodies.H"

using namespace swf;

namespace {

constexpr double dx = 0.01, rho0 = 1000;
constexpr int nx = 16, nz = 12, layers = 4;

// Fluid with rho = rho0 + 500 x [kg/m^3, x in m] over x in (0, nx dx), z in (0, nz dx); a
// floor of fixed wall particles, a left wall of body particles (ghost nodes mirrored
// through x = 0) and a right wall of fixed ones; boundary particles at 0.995 rho0.
ParticleSet boxWithBodyWall()
{
    ParticleSet P;
    P.dx = dx;
    for (int k = -layers; k < nz; ++k)
        for (int i = -layers; i < nx + layers; ++i)
        {
            const bool fluid = i >= 0 && i < nx && k >= 0, body = i < 0 && k >= 0;
            P.add((i + 0.5) * dx, (k + 0.5) * dx,
                  fluid ? ParticleType::fluid : body ? ParticleType::body : ParticleType::wall);
        }
    P.holdGhostOffsets();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        P.mass[i] = rho0 * dx * dx;
        P.rho[i] = P.isFluid(i) ? rho0 + 500 * P.x[i] : 0.995 * rho0;
        if (P.type[i] == std::uint8_t(ParticleType::body)) P.ghostOffsetX[i] = -2 * P.x[i];
        if (P.type[i] == std::uint8_t(ParticleType::wall)) P.ghostOffsetZ[i] = P.z[i] < 0 ? -2 * P.z[i] : 0;
    }
    return P;
}

SphSchemes schemes(const std::string& wallTreatment)
{
    return SphSchemes::read(Dictionary::parse("soundSpeed { reference flowSpeed; speed 1; coefficient 10; }\n"
                                              "densityDiffusion { type none; }\n" + wallTreatment + "\n",
                                              "system/sphSchemes"));
}

} // namespace

TEST(WallsAndBodies, eachTreatmentWritesItsOwnBoundaryParticles)
{
    ParticleSet P = boxWithBodyWall();
    const SphSchemes s =
        schemes("wallTreatment { type dynamic; clampDensity no; bodies { type mdbc; clampDensity no; } }");
    ASSERT_NE(dynamic_cast<const WallsAndBodies*>(s.wallTreatment.get()), nullptr);
    PhysicalProperties props;
    props.gz = 0;
    SphSolver solver(P, s, props, std::vector<std::unique_ptr<BodyMotion>>{});
    solver.searchNeighbours();
    solver.evaluateRates(false);
    const TaitEquationOfState& eos = solver.eos();
    int bodies = 0, walls = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.isFluid(i)) continue;
        EXPECT_NEAR(P.p[i], eos.pressure(P.rho[i]), 1e-9 * (1 + std::abs(P.p[i])));
        if (P.type[i] == std::uint8_t(ParticleType::wall))
        {
            ++walls;
            EXPECT_EQ(P.rho[i], 0.995 * rho0) << "fixed wall particle at (" << P.x[i] / dx << ", " << P.z[i] / dx << ") dx";
        }
        else if (P.z[i] < 0.5 * nz * dx)
        {
            // The lower half: ghosts well under the free surface. mDBC: the linear field at
            // the particle (0.995 rho0 would be the dynamic wall's value, rho0 + 500 x_g
            // the ghost's without the gradient).
            ++bodies;
            EXPECT_NEAR(P.rho[i], rho0 + 500 * P.x[i], 1e-6) << "body particle at (" << P.x[i] / dx << ", "
                                                              << P.z[i] / dx << ") dx";
        }
    }
    EXPECT_EQ(walls, layers * (nx + 2 * layers) + layers * nz);
    EXPECT_EQ(bodies, layers * nz / 2);
}

TEST(WallsAndBodies, unionOfWhatEitherTreatmentNeeds)
{
    const SphSchemes s = schemes("wallTreatment { type dynamic; clampDensity no; bodies { type mdbc; } }");
    EXPECT_EQ(s.wallTreatment->describe(),
              "dynamic, density not clamped; bodies: mdbc, density clamped at >= rho0, noSlip, boundary velocity wall, "
              "Shepard below det 0.001000");
    EXPECT_TRUE(s.wallTreatment->integratesDensity());      // the walls' dynamic
    EXPECT_TRUE(s.wallTreatment->needsGhostOffsets());      // the bodies' mDBC
    EXPECT_FALSE(s.wallTreatment->ghostVelocities());
    const SphSchemes adami = schemes("wallTreatment { type mdbc; bodies { type adami; } }");
    EXPECT_FALSE(adami.wallTreatment->integratesDensity());
    EXPECT_TRUE(adami.wallTreatment->ghostVelocities());
    EXPECT_TRUE(adami.wallTreatment->needsGhostOffsets());
    // The preset's clamp applies to a dynamic body as to dynamic walls.
    const SphSchemes paper = schemes("preset paper;\nwallTreatment { type mdbc; bodies { type dynamic; } }");
    EXPECT_NE(paper.wallTreatment->describe().find("bodies: dynamic, density clamped"), std::string::npos);
}

TEST(WallsAndBodies, aTypoInTheBodiesEntryNamesItsKeyword)
{
    try
    {
        schemes("wallTreatment { type dynamic; bodies { type mdbc; clampDensty no; } }");
        FAIL() << "an unknown keyword in bodies was accepted";
    }
    catch (const std::exception& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("clampDensty"), std::string::npos) << what;
        EXPECT_NE(what.find("clampDensity"), std::string::npos) << what;    // the near miss
    }
    try
    {
        schemes("wallTreatment { type dynamic; bodies { type mdcb; } }");
        FAIL() << "an unknown type in bodies was accepted";
    }
    catch (const std::exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("mdbc"), std::string::npos) << e.what();
    }
}
