// delta-SPH density diffusion (densityDiffusion.H AntuonoDensityDiffusion, with the
// renormalised density gradient that pairPasses::forces sums in a pass of its own):
//   D_i = delta h c0 sum_j V_j [2 (rho_i - rho_j) - (<grad rho>_i^L + <grad rho>_j^L) . r_ij] F_ij
// is zero for a linear density field, smooths a perturbed one, and moves density between
// particles without creating any (antisymmetric in i, j: sum_i V_i D_i = 0).
// D_i is read as drho/dt at rest (the continuity term is then zero).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kernel.H"
#include "pairPasses.H"
#include "sphTestTools.H"
#include "viscosity.H"

using namespace swf;
using namespace swf::test;

namespace {

constexpr double dx = 0.01, rho0 = 1000, c0 = 20, delta = 0.1;
constexpr int n = 30;

struct Block
{
    ParticleSet P;
    Neighbourhood nb;
    QuinticKernel kernel{1.33 * dx};
    AntuonoDensityDiffusion diffusion;
    std::vector<double> V;    // 1 / sum_k W_jk, summed here over every particle

    Block(double jitter, double (*rho)(double, double))
    {
        P = latticeBlock(n, n, dx, jitter);
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            P.rho[i] = rho(P.x[i], P.z[i]);
            P.mass[i] = rho0 * dx * dx;
        }
        nb.build(P, kernel.support());
        V.resize(P.size());
        for (std::size_t j = 0; j < P.size(); ++j)
        {
            double s = 0;
            for (std::size_t k = 0; k < P.size(); ++k) s += kernel.W(std::hypot(P.x[j] - P.x[k], P.z[j] - P.z[k]));
            V[j] = 1 / s;
        }
        diffusion.delta = delta;
        diffusion.coefficient = delta * kernel.h * c0;     // delta h c0
        pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(kernel, nb.nl, P, nb.f);
        pairPasses::forces(kernel, NoKernelGradientCorrection{}, NoViscosity{}, diffusion, nb.nl, P, nb.f, 0.0, 0.0,
                           true);
    }
    // Two supports from every edge: i's neighbours have full supports themselves.
    bool bulk(std::size_t i) const
    {
        const double m = 2 * kernel.support(), L = n * dx;
        return P.x[i] > m && P.x[i] < L - m && P.z[i] > m && P.z[i] < L - m;
    }
    double D(std::size_t i) const { return nb.f.drhodt[i]; }
    // The largest single-pair term of the Molteni-Colagrossi part of D_i:
    // delta h c0 V_j 2 |rho_i - rho_j| |F_ij|.
    double largestPairTerm(std::size_t i) const
    {
        double t = 0;
        for (std::size_t j = 0; j < P.size(); ++j)
        {
            const double r = std::hypot(P.x[i] - P.x[j], P.z[i] - P.z[j]);
            if (j == i || r >= kernel.support()) continue;
            t = std::max(t, diffusion.coefficient * V[j] * 2 * std::abs(P.rho[i] - P.rho[j]) *
                                std::abs(kernel.gradFactor(r)));
        }
        return t;
    }
};

// A linear field, 4 times steeper than the hydrostatic one at c0 = 20 m/s, with a
// horizontal part (not hydrostatic: Fourtakas' correction would not remove it).
double linear(double x, double z) { return rho0 + 60 * x - 100 * z; }

} // namespace

TEST(DensityDiffusion, deltaSphIsZeroForALinearDensityField)
{
    for (const double jitter : {0.0, 0.2})
    {
        Block b(jitter, linear);
        std::size_t bulk = 0;
        for (std::size_t i = 0; i < b.P.size(); ++i)
        {
            if (!b.bulk(i)) continue;
            ++bulk;
            const double pair = b.largestPairTerm(i);
            ASSERT_GT(pair, 1e-3);
            // Each bracket vanishes: 2 G . r_ij - 2 G . r_ij with <grad rho>^L = G exact.
            // The densities are 1e3 and differ by 1 per pair: 1e-9 of a pair's term is
            // round-off; one wrong factor in the bracket leaves a term of order one.
            EXPECT_NEAR(b.D(i), 0.0, 1e-9 * pair) << "particle " << i << " jitter " << jitter;
        }
        EXPECT_GT(bulk, 150u);
    }
}

namespace {
std::size_t spike = 0;
double spikeX = 0, spikeZ = 0;
double uniformWithASpike(double x, double z) { return std::hypot(x - spikeX, z - spikeZ) < 0.1 * dx ? rho0 + 1 : rho0; }
} // namespace

TEST(DensityDiffusion, deltaSphTakesDensityFromADenserParticle)
{
    spikeX = spikeZ = (n / 2 + 0.5) * dx;
    Block b(0.0, uniformWithASpike);
    for (std::size_t i = 0; i < b.P.size(); ++i)
        if (b.P.rho[i] > rho0) spike = i;
    ASSERT_GT(b.P.rho[spike], rho0);
    // The spike loses density: D = delta h c0 sum_j V_j B_j F_kj with every bracket B_j
    // between 1 and 2 (2 (rho_k - rho_j) = 2, less the gradient's share G_j . r_kj < 1).
    double sumVF = 0;
    for (std::size_t j = 0; j < b.P.size(); ++j)
    {
        const double r = std::hypot(b.P.x[spike] - b.P.x[j], b.P.z[spike] - b.P.z[j]);
        if (j != spike && r < b.kernel.support()) sumVF += b.V[j] * std::abs(b.kernel.gradFactor(r));
    }
    const double scale = b.diffusion.coefficient * sumVF;
    EXPECT_LT(b.D(spike), -1.0 * scale);
    EXPECT_GT(b.D(spike), -2.0 * scale);
    // Its nearest neighbours gain density.
    for (std::size_t j = 0; j < b.P.size(); ++j)
    {
        const double r = std::hypot(b.P.x[spike] - b.P.x[j], b.P.z[spike] - b.P.z[j]);
        if (j != spike && r < 1.5 * dx) { EXPECT_GT(b.D(j), 0.0) << j; }
    }
    // What the spike loses the others gain: sum_i V_i D_i = 0 (round-off of the spike's).
    double total = 0;
    for (std::size_t i = 0; i < b.P.size(); ++i) total += b.V[i] * b.D(i);
    EXPECT_NEAR(total, 0.0, 1e-10 * b.V[spike] * std::abs(b.D(spike)));
}

namespace {
double wave(double x, double z) { return rho0 + std::cos(2 * M_PI * x / (10 * dx)) * std::cos(2 * M_PI * z / (10 * dx)); }
} // namespace

TEST(DensityDiffusion, deltaSphSmoothsADensityWave)
{
    // rho' = cos(kx) cos(kz), wavelength 10 dx: D ~ delta h c0 lap rho' = -2 k^2 delta h c0 rho'
    // where the correction removes the linear part, so D opposes rho' at every crest and
    // trough of the bulk, on the lattice and disordered.
    for (const double jitter : {0.0, 0.2})
    {
        Block b(jitter, wave);
        std::size_t checked = 0;
        for (std::size_t i = 0; i < b.P.size(); ++i)
        {
            const double rhoPrime = b.P.rho[i] - rho0;
            if (!b.bulk(i) || std::abs(rhoPrime) < 0.5) continue;
            ++checked;
            EXPECT_LT(b.D(i) * rhoPrime, 0.0) << i << " jitter " << jitter;
        }
        EXPECT_GT(checked, 20u);
    }
}
