// The two ways of getting the pairs' kernel gradient factors (gradientFactors.H) give the
// same rates: the force pass with factors computed where used equals the one that reads
// the kernel-sum pass's cache, for every particle, with the gradient correction on (the
// factors then also build L_i) and off, on a disordered block with wall rows.

#include <gtest/gtest.h>

#include <cmath>

#include "kernel.H"
#include "pairPasses.H"
#include "sphTestTools.H"
#include "viscosity.H"

using namespace swf;
using namespace swf::test;

namespace {

struct Rates
{
    std::vector<double> drhodt, ax, az;
};

template<class GradientFactors, class Correction>
Rates rates(const Correction& correction)
{
    const double dx = 0.01;
    ParticleSet P = latticeBlock(30, 20, dx, 0.15);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.z[i] < 3 * dx) P.type[i] = std::uint8_t(ParticleType::wall);
        P.rho[i] = 1000 * (1 + 1e-3 * std::sin(40 * P.x[i]));
        P.p[i] = 9810 * (0.2 - P.z[i]);
        P.mass[i] = P.rho[i] * dx * dx;
        P.u[i] = 0.01 * std::sin(30 * P.z[i]);
        P.w[i] = 0.01 * std::cos(20 * P.x[i]);
    }
    const QuinticKernel kernel(1.33 * dx);
    Neighbourhood nb;
    nb.build(P, kernel.support());
    nb.f.uVisc = P.u;
    nb.f.wVisc = P.w;
    pairPasses::kernelSums<QuinticKernel, NoDensityFilter, GradientFactors>(kernel, nb.nl, P, nb.f);
    const LaminarViscosity viscosity{1e-6, 0.01 * kernel.h * kernel.h};
    pairPasses::forces<GradientFactors>(kernel, correction, viscosity, NoDensityDiffusion{}, nb.nl, P, nb.f, 0.0, -9.81,
                                        true);
    return {nb.f.drhodt, nb.f.ax, nb.f.az};
}

template<class Correction>
void expectSame(const Correction& correction)
{
    const Rates cached = rates<CachedGradientFactors>(correction);
    const Rates computed = rates<ComputedGradientFactors>(correction);
    ASSERT_EQ(cached.ax.size(), computed.ax.size());
    double scaleA = 0, scaleRho = 0;
    for (std::size_t i = 0; i < cached.ax.size(); ++i)
    {
        scaleA = std::max(scaleA, std::hypot(cached.ax[i], cached.az[i]));
        scaleRho = std::max(scaleRho, std::abs(cached.drhodt[i]));
    }
    ASSERT_GT(scaleA, 1.0);      // the block is not at rest: the rates are not trivially equal
    ASSERT_GT(scaleRho, 1e-3);
    // The same arithmetic on the same operands: equal to round-off of the sums.
    for (std::size_t i = 0; i < cached.ax.size(); ++i)
    {
        EXPECT_NEAR(computed.ax[i], cached.ax[i], 1e-12 * scaleA) << "particle " << i;
        EXPECT_NEAR(computed.az[i], cached.az[i], 1e-12 * scaleA) << "particle " << i;
        EXPECT_NEAR(computed.drhodt[i], cached.drhodt[i], 1e-12 * scaleRho) << "particle " << i;
    }
}

} // namespace

TEST(GradientFactors, computedEqualsCachedWithoutCorrection) { expectSame(NoKernelGradientCorrection{}); }

TEST(GradientFactors, computedEqualsCachedWithCorrection)
{
    BonetLokCorrection correction;
    correction.minNeighbours = 30;
    expectSame(correction);
}
