// The force pass (pairPasses::forces) against physics.md eqs. 10-14 written out pair by
// pair over every particle within the support (no neighbour list): continuity and
// momentum with the laminar viscous term, with the Bonet-Lok correction applied to each
// pair's gradient (the pass applies L_i to the sums instead) and without it, with and
// without Fourtakas density diffusion (which takes the uncorrected gradient), on a
// disordered block with wall rows (boundary particles: continuity only, no correction).

#include <gtest/gtest.h>

#include <cmath>

#include "densityDiffusion.H"
#include "kernel.H"
#include "pairPasses.H"
#include "sphTestTools.H"
#include "viscosity.H"

using namespace swf;
using namespace swf::test;

namespace {

constexpr double dx = 0.01, nu = 1e-6, gz = -9.81;

ParticleSet movingBlock()
{
    ParticleSet P = latticeBlock(30, 20, dx, 0.2);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.z[i] < 3 * dx) P.type[i] = std::uint8_t(ParticleType::wall);
        P.rho[i] = 1000 * (1 + 2e-3 * std::sin(40 * P.x[i] + 10 * P.z[i]));
        P.p[i] = 9810 * (0.2 - P.z[i]) + 50 * std::cos(25 * P.x[i]);
        P.mass[i] = 1000 * dx * dx * (1 + 0.05 * std::sin(17 * P.z[i]));
        P.u[i] = 0.02 * std::sin(30 * P.z[i]) + 0.01 * P.x[i];
        P.w[i] = 0.02 * std::cos(20 * P.x[i]);
    }
    return P;
}

struct Rates
{
    std::vector<double> drhodt, ax, az;
    std::size_t corrected = 0;    // fluid particles whose L differs from the identity
};

template<class Correction, class Diffusion = NoDensityDiffusion>
void expectEqualToThePairSums(const Correction& correction, bool corrected, const Diffusion& diffusion = {})
{
    ParticleSet P = movingBlock();
    const QuinticKernel kernel(1.33 * dx);
    Neighbourhood nb;
    nb.build(P, kernel.support());
    pairPasses::kernelSums<QuinticKernel, NoDensityFilter, CachedGradientFactors>(kernel, nb.nl, P, nb.f);
    const double eta2 = 0.01 * kernel.h * kernel.h;
    pairPasses::forces<CachedGradientFactors>(kernel, correction, LaminarViscosity{nu, eta2}, diffusion, nb.nl, P,
                                              nb.f, 0.0, gz, true);

    // The reference, pair by pair.
    const double support = kernel.support();
    Rates ref;
    double scaleA = 0, scaleRho = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const bool fluid = P.type[i] == std::uint8_t(ParticleType::fluid);
        double Lxx = 1, Lxz = 0, Lzz = 1;
        if (corrected && fluid)
        {
            double Mxx = 0, Mxz = 0, Mzz = 0;
            for (std::size_t j = 0; j < P.size(); ++j)
            {
                const double ex = P.x[i] - P.x[j], ez = P.z[i] - P.z[j], r = std::hypot(ex, ez);
                if (j == i || r >= support) continue;
                const double s = -nb.f.V[j] * kernel.gradFactor(r);
                Mxx += s * ex * ex;
                Mxz += s * ex * ez;
                Mzz += s * ez * ez;
            }
            const double det = Mxx * Mzz - Mxz * Mxz;
            if (double(nb.f.N[i]) >= 30 && det > 0.1)
            {
                Lxx = Mzz / det;
                Lxz = -Mxz / det;
                Lzz = Mxx / det;
                ++ref.corrected;
            }
        }
        double dRho = 0, ax = 0, az = 0;
        for (std::size_t j = 0; j < P.size(); ++j)
        {
            const double ex = P.x[i] - P.x[j], ez = P.z[i] - P.z[j], r = std::hypot(ex, ez);
            if (j == i || r >= support) continue;
            const double F = kernel.gradFactor(r);
            const double gx = Lxx * F * ex + Lxz * F * ez, gzc = Lxz * F * ex + Lzz * F * ez;
            const double du = P.u[i] - P.u[j], dw = P.w[i] - P.w[j];
            dRho += P.mass[j] * (du * gx + dw * gzc);
            if constexpr (Diffusion::enabled)
                if (fluid && P.type[j] == std::uint8_t(ParticleType::fluid))
                    dRho += diffusion.coefficient * nb.f.V[j] *
                            (P.rho[i] - P.rho[j] - diffusion.hydrostatic(P.z[j] - P.z[i])) * F;
            const double Pi = -16 * nu / (P.rho[i] + P.rho[j]) * (du * ex + dw * ez) / (r * r + eta2);
            const double coef =
                P.mass[j] * (P.p[i] / (P.rho[i] * P.rho[i]) + P.p[j] / (P.rho[j] * P.rho[j]) + Pi);
            ax -= coef * gx;
            az -= coef * gzc;
        }
        ref.drhodt.push_back(dRho);
        ref.ax.push_back(fluid ? ax : 0.0);
        ref.az.push_back(fluid ? az + gz : 0.0);
        scaleA = std::max(scaleA, std::hypot(ax, az));
        scaleRho = std::max(scaleRho, std::abs(dRho));
    }
    ASSERT_GT(scaleA, 1.0);     // pressure gradients of the order of g: not a trivial state
    ASSERT_GT(scaleRho, 1e-3);
    if (corrected) { ASSERT_GT(ref.corrected, P.size() / 3); }    // the correction acts on most of the fluid

    for (std::size_t i = 0; i < P.size(); ++i)
    {
        EXPECT_NEAR(nb.f.drhodt[i], ref.drhodt[i], 1e-10 * scaleRho) << "particle " << i;
        EXPECT_NEAR(nb.f.ax[i], ref.ax[i], 1e-10 * scaleA) << "particle " << i;
        EXPECT_NEAR(nb.f.az[i], ref.az[i], 1e-10 * scaleA) << "particle " << i;
    }
}

} // namespace

TEST(Forces, equalThePairSumsWithoutCorrection) { expectEqualToThePairSums(NoKernelGradientCorrection{}, false); }

TEST(Forces, equalThePairSumsWithCorrection)
{
    BonetLokCorrection correction;
    correction.minNeighbours = 30;
    expectEqualToThePairSums(correction, true);
}

// Diffusion for c0 = 40 m/s, delta 0.1; the block's density waves make it a sizeable part
// of drho/dt (checked below), and it must not go through L_i.
FourtakasDensityDiffusion diffusionForTheBlock()
{
    FourtakasDensityDiffusion d;
    const double c0 = 40, gamma = 7, B = 1000 * c0 * c0 / gamma;
    d.coefficient = 2 * d.delta * 1.33 * dx * c0;
    d.gOverB = 1000 * 9.81 / B;
    d.invGamma = 1 / gamma;
    return d;
}

TEST(Forces, equalThePairSumsWithCorrectionAndDiffusion)
{
    BonetLokCorrection correction;
    correction.minNeighbours = 30;
    expectEqualToThePairSums(correction, true, diffusionForTheBlock());
}

TEST(Forces, diffusionChangesTheContinuityRate)
{
    // Guards the test above: without this, a diffusion term lost in the pass and in the
    // reference alike would go unseen.
    ParticleSet P = movingBlock();
    const QuinticKernel kernel(1.33 * dx);
    Neighbourhood nb;
    nb.build(P, kernel.support());
    pairPasses::kernelSums<QuinticKernel, NoDensityFilter, CachedGradientFactors>(kernel, nb.nl, P, nb.f);
    const LaminarViscosity viscosity{nu, 0.01 * kernel.h * kernel.h};
    pairPasses::forces<CachedGradientFactors>(kernel, NoKernelGradientCorrection{}, viscosity, NoDensityDiffusion{}, nb.nl,
                                              P, nb.f, 0.0, gz, true);
    const std::vector<double> without = nb.f.drhodt;
    pairPasses::forces<CachedGradientFactors>(kernel, NoKernelGradientCorrection{}, viscosity, diffusionForTheBlock(),
                                              nb.nl, P, nb.f, 0.0, gz, true);
    double largest = 0, change = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        largest = std::max(largest, std::abs(without[i]));
        change = std::max(change, std::abs(nb.f.drhodt[i] - without[i]));
    }
    EXPECT_GT(change, 0.05 * largest);
}

TEST(Forces, artificialViscosityWithoutSoundSpeedsIsAnError)
{
    ParticleSet P = movingBlock();
    const QuinticKernel kernel(1.33 * dx);
    Neighbourhood nb;
    nb.build(P, kernel.support());    // SphFields without sound speeds
    pairPasses::kernelSums<QuinticKernel, NoDensityFilter, CachedGradientFactors>(kernel, nb.nl, P, nb.f);
    ArtificialViscosity viscosity;
    viscosity.h = kernel.h;
    viscosity.eta2 = 0.01 * kernel.h * kernel.h;
    EXPECT_THROW((pairPasses::forces<CachedGradientFactors>(kernel, NoKernelGradientCorrection{}, viscosity,
                                                            NoDensityDiffusion{}, nb.nl, P, nb.f, 0.0, gz, true)),
                 std::logic_error);
}
