// The paper's mass rule (massRule numberDensity; physics.md eq. 14 text, SphSolver::
// updateMass): m_i = rho_i V_i = rho_i / sum_j W_ij at every evaluation of the rates.
// On a full lattice that is rho_i dx^2 to within the kernel's partition-of-unity error;
// at the free surface the truncated sum makes it larger, which is why the rule does not
// conserve mass (physics.md, uncertain point 7).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dictionary.H"
#include "kernel.H"
#include "sphSolver.H"

using namespace swf;

namespace {

constexpr double dx = 0.01, rho0 = 1000;
constexpr int nx = 20, nz = 12, layers = 4;

// An open box: fluid rows k = 0 .. nz-1 on the lattice, four wall rows below and four
// wall columns at each side up to the top fluid row, nothing above.
ParticleSet openBox()
{
    ParticleSet P;
    P.dx = dx;
    for (int k = -layers; k < nz; ++k)
        for (int i = -layers; i < nx + layers; ++i)
        {
            const bool inside = i >= 0 && i < nx && k >= 0;
            P.add((i + 0.5) * dx, (k + 0.5) * dx, inside ? ParticleType::fluid : ParticleType::wall);
        }
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        // A density that varies, so that m_i = rho_i V_i is seen to take rho_i.
        P.rho[i] = rho0 * (1 + 0.002 * std::sin(37 * P.x[i] + 11 * P.z[i]));
        P.mass[i] = rho0 * dx * dx;
    }
    return P;
}

// sum_j W(|r_j|) dx^2 over the lattice points (a dx, b dx), self included, with b <= bMax:
// the kernel's partition of unity on the lattice (bMax large) or its truncation at a
// free surface bMax rows above.
double latticeSum(const QuinticKernel& kernel, int bMax)
{
    const int n = int(std::ceil(kernel.support() / dx)) + 1;
    double s = 0;
    for (int a = -n; a <= n; ++a)
        for (int b = -n; b <= std::min(n, bMax); ++b) s += kernel.W(std::hypot(a * dx, b * dx)) * dx * dx;
    return s;
}

struct Tank
{
    ParticleSet P = openBox();
    std::unique_ptr<SphSolver> solver;
    explicit Tank(const std::string& rule)
    {
        const SphSchemes schemes = SphSchemes::read(Dictionary::parse(
            "soundSpeed { reference flowSpeed; speed 1; coefficient 10; }\n"
            "kernel quintic;\nsmoothingLengthRatio 1.33;\nmassRule " + rule + ";\n",
            "system/sphSchemes"));
        PhysicalProperties props;
        props.gz = 0;
        solver = std::make_unique<SphSolver>(P, schemes, props, std::vector<std::unique_ptr<BodyMotion>>{});
        solver->searchNeighbours();
    }
    // The fluid lattice row of slot i (0 at the bottom).
    int row(std::size_t i) const { return int(std::floor(P.z[i] / dx)); }
};

} // namespace

TEST(MassRule, numberDensityMassIsRhoDx2OnAFullLattice)
{
    Tank tank("numberDensity");
    const std::vector<double> rho = tank.P.rho;
    tank.solver->evaluateRates(false);
    const QuinticKernel kernel(1.33 * dx);
    const double S = latticeSum(kernel, 1000);
    // The quintic at h = 1.33 dx: sum W dx^2 = 0.99999 (physics.md eq. 9).
    ASSERT_NEAR(S, 1.0, 1e-4);
    std::size_t full = 0;
    for (std::size_t i = 0; i < tank.P.size(); ++i)
    {
        // Rows with the whole support below the surface: 3h = 3.99 dx, so row nz-5 and below.
        if (!tank.P.isFluid(i) || tank.row(i) > nz - 5) continue;
        ++full;
        const double ratio = tank.P.mass[i] / (rho[i] * dx * dx);
        // m = rho_i / sum W with rho_i itself; 1e-10: the pass evaluates W at r + 1e-12 h.
        EXPECT_NEAR(ratio, 1.0 / S, 1e-10) << i;
        EXPECT_NEAR(ratio, 1.0, std::abs(1.0 / S - 1.0) + 1e-10) << i;
    }
    EXPECT_EQ(full, std::size_t(nx * (nz - 4)));
}

TEST(MassRule, numberDensityMassIsLargerAtTheFreeSurface)
{
    Tank tank("numberDensity");
    const std::vector<double> rho = tank.P.rho;
    tank.solver->evaluateRates(false);
    const QuinticKernel kernel(1.33 * dx);
    // The top row sees the half lattice below it and its own row: sum W dx^2 = 0.5 +
    // (its row's share)/2, between 1/2 and 1, so its mass is between 1 and 2 rho dx^2:
    // 1/0.7103 = 1.408 times rho dx^2 for the quintic at h = 1.33 dx (41 % more). The
    // row below gains less, and the rows 4 dx down nothing.
    const double sTop = latticeSum(kernel, 0), sSecond = latticeSum(kernel, 1);
    ASSERT_GT(sTop, 0.5);
    ASSERT_LT(sTop, sSecond);
    std::size_t top = 0;
    for (std::size_t i = 0; i < tank.P.size(); ++i)
    {
        if (!tank.P.isFluid(i)) continue;
        const double ratio = tank.P.mass[i] / (rho[i] * dx * dx);
        if (tank.row(i) == nz - 1)
        {
            ++top;
            EXPECT_GT(ratio, 1.3) << i;
            EXPECT_LT(ratio, 1.5) << i;
            EXPECT_NEAR(ratio, 1.0 / sTop, 1e-10) << i;
        }
        else if (tank.row(i) == nz - 2)
        {
            EXPECT_GT(ratio, 1.02) << i;    // 1.046 for the quintic
            EXPECT_LT(ratio, 1.0 / sTop) << i;
            EXPECT_NEAR(ratio, 1.0 / sSecond, 1e-10) << i;
        }
    }
    EXPECT_EQ(top, std::size_t(nx));
}

TEST(MassRule, constantMassIsLeftAsItIs)
{
    Tank tank("constant");
    tank.solver->evaluateRates(false);
    for (std::size_t i = 0; i < tank.P.size(); ++i) EXPECT_EQ(tank.P.mass[i], rho0 * dx * dx) << i;
}
