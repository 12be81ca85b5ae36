// Free-surface detection by neighbour count (freeSurface.H, physics.md eq. 16):
// N_i < threshold * max_k N_k, fluid only; and the velocity correction's formula.

#include <gtest/gtest.h>

#include <cmath>

#include "freeSurface.H"
#include "kernel.H"
#include "pairPasses.H"
#include "sphTestTools.H"

using namespace swf;
using namespace swf::test;

namespace {

const double dx = 0.0025, h = 1.33 * dx;
const int nx = 30, nz = 12, layers = 4;

// A still-water tank on one lattice: nx x nz fluid, 4 wall rows below and 4 wall
// columns on each side up to the water level. Row k of the fluid is at (k+1/2) dx.
ParticleSet tank()
{
    ParticleSet P;
    P.dx = dx;
    for (int k = -layers; k < nz; ++k)
        for (int i = -layers; i < nx + layers; ++i)
        {
            const bool wall = k < 0 || i < 0 || i >= nx;
            P.add((i + 0.5) * dx, (k + 0.5) * dx, wall ? ParticleType::wall : ParticleType::fluid);
        }
    for (auto& r : P.rho) r = 1000;
    return P;
}

int rowOf(const ParticleSet& P, std::size_t i) { return int(std::lround(P.z[i] / dx - 0.5)); }

} // namespace

TEST(FreeSurface, topRowFlaggedSecondRowNot)
{
    const QuinticKernel k(h);
    ParticleSet P = tank();
    Neighbourhood nb;
    nb.build(P, k.support());
    const std::uint32_t nMax = pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(k, nb.nl, P, nb.f);
    // physics.md eq. 16: the full support holds 45 lattice particles, the top row 26
    // (below 0.65 x 45 = 29.25: flagged), the second 33 (not flagged); the third 40.
    EXPECT_EQ(nMax, 45u);
    const std::size_t flagged = detectFreeSurface(P, nb.f, nMax, 0.65);
    EXPECT_EQ(flagged, std::size_t(nx));
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!P.isFluid(i))
        {
            // Walls are never flagged, however few neighbours they have (the outer corner
            // of the wall has fewer than the top row of the water).
            EXPECT_FALSE(nb.f.freeSurface[i]);
            continue;
        }
        const int fromTop = nz - 1 - rowOf(P, i);
        const std::uint32_t expectN[] = {26, 33, 40, 45};
        EXPECT_EQ(nb.f.N[i], expectN[std::min(fromTop, 3)]) << "fluid row " << fromTop << " from the top";
        EXPECT_EQ(bool(nb.f.freeSurface[i]), fromTop == 0) << "fluid row " << fromTop << " from the top";
    }
    // The limit moves with the threshold: 0.75 x 45 = 33.75 takes the second row too,
    // 0.9 x 45 = 40.5 the third.
    EXPECT_EQ(detectFreeSurface(P, nb.f, nMax, 0.75), std::size_t(2 * nx));
    EXPECT_EQ(detectFreeSurface(P, nb.f, nMax, 0.9), std::size_t(3 * nx));
}

TEST(FreeSurface, largestCountIsOverFluidOnly)
{
    // max_k N_k runs over fluid particles (physics.md eq. 16). A clump of wall particles at
    // half the spacing, away from the water, has ~4 x 45 neighbours each: counted, it
    // would flag the whole tank.
    const QuinticKernel k(h);
    ParticleSet P = tank();
    for (int a = 0; a < 20; ++a)
        for (int b = 0; b < 20; ++b) P.add((nx + 20 + 0.5 * a) * dx, (0.5 * b) * dx, ParticleType::wall);
    Neighbourhood nb;
    nb.build(P, k.support());
    const std::uint32_t nMax = pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(k, nb.nl, P, nb.f);
    std::uint32_t wallMax = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (!P.isFluid(i)) wallMax = std::max(wallMax, nb.f.N[i]);
    EXPECT_GT(wallMax, 100u);
    EXPECT_EQ(nMax, 45u);
    EXPECT_EQ(detectFreeSurface(P, nb.f, nMax, 0.65), std::size_t(nx));
}

TEST(FreeSurface, velocityCorrectionFollowsTheFormula)
{
    // dv_i = sum_j (v_j - v_i) W_ij / sum_j W_ij, v_i += eps dv_i, flagged particles only.
    const QuinticKernel k(h);
    ParticleSet P = tank();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        P.u[i] = std::sin(100 * P.x[i]) + 0.3 * P.z[i] / dx;
        P.w[i] = std::cos(70 * P.x[i] + 30 * P.z[i]);
    }
    Neighbourhood nb;
    nb.build(P, k.support());
    const std::uint32_t nMax = pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(k, nb.nl, P, nb.f);
    detectFreeSurface(P, nb.f, nMax, 0.65);
    const ParticleSet before = P;
    const double eps = 0.3;
    correctFreeSurfaceVelocity(k, nb.nl, P, nb.f, eps);
    double largest = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!nb.f.freeSurface[i])
        {
            EXPECT_EQ(P.u[i], before.u[i]);
            EXPECT_EQ(P.w[i], before.w[i]);
            continue;
        }
        double du = 0, dw = 0, sumW = 0;
        for (std::size_t j = 0; j < P.size(); ++j)
        {
            const double W = k.W(std::hypot(before.x[i] - before.x[j], before.z[i] - before.z[j]));
            du += (before.u[j] - before.u[i]) * W;
            dw += (before.w[j] - before.w[i]) * W;
            sumW += W;
        }
        // Velocities O(1), sums of ~30 terms in another order: 1e-13 absolute.
        EXPECT_NEAR(P.u[i], before.u[i] + eps * du / sumW, 1e-13);
        EXPECT_NEAR(P.w[i], before.w[i] + eps * dw / sumW, 1e-13);
        largest = std::max(largest, std::abs(du / sumW));
    }
    EXPECT_GT(largest, 0.1);     // the correction did something to check
}
