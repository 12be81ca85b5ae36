// Shepard density filter (physics.md eq. 15) as computed in pairPasses::kernelSums:
// rho^_i = sum_j rho_j W_ij / sum_j W_ij, self term included; with V_i and N_i.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "densityFilter.H"
#include "kernel.H"
#include "pairPasses.H"
#include "sphTestTools.H"

using namespace swf;
using namespace swf::test;

namespace {

const double dx = 0.0025, h = 1.33 * dx;
const int nx = 20, nz = 16;

bool fullSupport(const ParticleSet& P, std::size_t i, double support)
{
    return P.x[i] > support && P.x[i] < nx * dx - support && P.z[i] > support && P.z[i] < nz * dx - support;
}

} // namespace

TEST(ShepardFilter, keepsAConstantField)
{
    const QuinticKernel k(h);
    ParticleSet P = latticeBlock(nx, nz, dx, 0.15);   // disordered: exactness must not need symmetry
    for (auto& r : P.rho) r = 1003.7;
    Neighbourhood nb;
    nb.build(P, k.support());
    pairPasses::kernelSums<QuinticKernel, ShepardDensityFilter>(k, nb.nl, P, nb.f);
    // Every particle, edges included. sum_j rho W_j / sum_j W_j: ~45 additions rounding at
    // 1e-16 each; 1e-12 relative is well above that and catches a missing self term in
    // either sum (W(0) / sum W ~ 0.17).
    for (std::size_t i = 0; i < P.size(); ++i)
        EXPECT_NEAR(nb.f.rhoFiltered[i], 1003.7, 1e-12 * 1003.7) << "particle " << i << ", N = " << nb.f.N[i];
}

TEST(ShepardFilter, keepsALinearFieldInTheInterior)
{
    // On a regular lattice the support of an interior particle is symmetric, so
    // sum_j (x_j - x_i) W_ij = 0 and a linear field is kept.
    const QuinticKernel k(h);
    ParticleSet P = latticeBlock(nx, nz, dx);
    auto rhoOf = [](double x, double z) { return 1000 + 400 * x - 900 * z; };   // +-4 % over the block
    for (std::size_t i = 0; i < P.size(); ++i) P.rho[i] = rhoOf(P.x[i], P.z[i]);
    Neighbourhood nb;
    nb.build(P, k.support());
    pairPasses::kernelSums<QuinticKernel, ShepardDensityFilter>(k, nb.nl, P, nb.f);
    int interior = 0, edgeChanged = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const double expect = rhoOf(P.x[i], P.z[i]);
        if (fullSupport(P, i, k.support()))
        {
            ++interior;
            // The odd moments cancel pair by pair up to the rounding of the positions
            // (1e-16 x / dx ~ 1e-15 relative); 1e-12 keeps a margin and is far below the
            // ~1e-2 change of a field filtered with an asymmetric or wrong weight.
            EXPECT_NEAR(nb.f.rhoFiltered[i], expect, 1e-12 * expect);
        }
        else
            edgeChanged += std::abs(nb.f.rhoFiltered[i] - expect) > 1e-6 * expect;
    }
    EXPECT_GT(interior, 50);
    // At the edges the support is one-sided and the filter does move a linear field:
    // the filter is not the identity.
    EXPECT_GT(edgeChanged, 0);
}

TEST(ShepardFilter, matchesTheFormulaOnANoisyField)
{
    // A field the filter must change: random noise on a disordered block, compared with a
    // brute-force evaluation of eq. 15 (all pairs, self included) and of V_i, N_i.
    const QuinticKernel k(h);
    ParticleSet P = latticeBlock(nx, nz, dx, 0.2, 99);
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> U(-5, 5);
    for (auto& r : P.rho) r = 1000 + U(gen);
    Neighbourhood nb;
    nb.build(P, k.support());
    pairPasses::kernelSums<QuinticKernel, ShepardDensityFilter>(k, nb.nl, P, nb.f);
    const double s2 = k.support() * k.support();
    double largestChange = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        double sumW = 0, sumRhoW = 0;
        std::uint32_t n = 0;
        for (std::size_t j = 0; j < P.size(); ++j)
        {
            const double ex = P.x[i] - P.x[j], ez = P.z[i] - P.z[j];
            const double w = k.W(std::sqrt(ex * ex + ez * ez));
            sumW += w;
            sumRhoW += w * P.rho[j];
            n += ex * ex + ez * ez < s2;
        }
        // Same sums in another order (rounding ~1e-15 relative); besides, the pass evaluates
        // the kernel at r + 1e-12 h (its guard against r = 0 in the gradient factor), which
        // lowers sum W by ~1e-12 relative. 1e-11 relative covers both and is far below a
        // wrong weight, a missing self term (~0.17) or a neighbour counted twice (~1e-2).
        EXPECT_NEAR(nb.f.rhoFiltered[i], sumRhoW / sumW, 1e-11 * 1000);
        EXPECT_NEAR(nb.f.V[i], 1 / sumW, 1e-11 / sumW);
        EXPECT_EQ(nb.f.N[i], n);
        largestChange = std::max(largestChange, std::abs(nb.f.rhoFiltered[i] - P.rho[i]));
    }
    EXPECT_GT(largestChange, 1.0);    // the noise (+-5) was smoothed, not passed through
}

TEST(ShepardFilter, noFilterLeavesRhoFilteredUntouched)
{
    const QuinticKernel k(h);
    ParticleSet P = latticeBlock(6, 6, dx);
    Neighbourhood nb;
    nb.build(P, k.support());
    std::fill(nb.f.rhoFiltered.begin(), nb.f.rhoFiltered.end(), -1.0);
    pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(k, nb.nl, P, nb.f);
    for (double r : nb.f.rhoFiltered) EXPECT_EQ(r, -1.0);
}
