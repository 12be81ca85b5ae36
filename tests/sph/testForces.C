// The force pass (pairPasses::forces) against physics.md eqs. 10-14 written out pair by
// pair over every particle within the support (no neighbour list): continuity and
// momentum with the laminar viscous term, with the Bonet-Lok correction applied to each
// pair's gradient (the pass applies L_i to the sums instead) and without it, with and
// without Fourtakas density diffusion (which takes the uncorrected gradient), on a
// disordered block with wall rows (boundary particles: continuity only, no correction).
// The reference takes nothing from the code but the kernel: V_j = 1 / sum_k W_jk is
// summed here, and the diffusion is built from its inputs (delta, h, c0, rho0, g, gamma),
// while the pass gets the diffusion as SphSolver configures it from system/sphSchemes.

#include <gtest/gtest.h>

#include <cmath>

#include "densityDiffusion.H"
#include "dictionary.H"
#include "kernel.H"
#include "pairPasses.H"
#include "sphSolver.H"
#include "sphTestTools.H"
#include "viscosity.H"

using namespace swf;
using namespace swf::test;

namespace {

constexpr double dx = 0.01, nu = 1e-6, gz = -9.81;
// Density diffusion of the block: c0 = 40 m/s, delta 0.1 (physics.md eq. 4 and
// densityDiffusion.H); the block's density waves make it a sizeable part of drho/dt
// (checked below), and it must not go through L_i.
constexpr double rho0 = 1000, c0 = 40, gammaEos = 7, delta = 0.1, h = 1.33 * dx;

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

// Fourtakas et al.'s term for the pair (i, j) from physics: 2 delta h c0 V_j [(rho_i - rho_j)
// - (rho_i - rho_j)^H] F_ij, (rho_i - rho_j)^H = rho0 [(1 + rho0 g (z_j - z_i)/B)^(1/gamma) - 1],
// B = rho0 c0^2 / gamma. `bound` gets what the code's second-order expansion of the power
// may differ by: the third-order term, (1/gamma)(1 - 1/gamma)(2 - 1/gamma)/6 rho0 |x|^3.
double fourtakasPairTerm(double rhoI, double rhoJ, double zi, double zj, double Vj, double F, double& bound)
{
    const double B = rho0 * c0 * c0 / gammaEos, a = 1 / gammaEos;
    const double x = rho0 * -gz * (zj - zi) / B;
    const double hydrostatic = rho0 * (std::pow(1 + x, a) - 1);
    const double coefficient = 2 * delta * h * c0;
    bound += std::abs(coefficient * Vj * F) * 1.01 * a * (1 - a) * (2 - a) / 6 * rho0 * std::abs(x * x * x);
    return coefficient * Vj * (rhoI - rhoJ - hydrostatic) * F;
}

// V_j = 1 / sum_k W_jk over every particle, self included (physics.md eq. 14).
std::vector<double> volumes(const ParticleSet& P, const QuinticKernel& kernel)
{
    std::vector<double> V(P.size());
    for (std::size_t j = 0; j < P.size(); ++j)
    {
        double s = 0;
        for (std::size_t k = 0; k < P.size(); ++k) s += kernel.W(std::hypot(P.x[j] - P.x[k], P.z[j] - P.z[k]));
        V[j] = 1 / s;
    }
    return V;
}

// momentumCorrected false: L_i on the continuity equation's gradient only (apply continuity).
template<class Correction, class Diffusion = NoDensityDiffusion>
void expectEqualToThePairSums(const Correction& correction, bool corrected, const Diffusion& diffusion = {},
                              bool momentumCorrected = true)
{
    ParticleSet P = movingBlock();
    const QuinticKernel kernel(h);
    Neighbourhood nb;
    nb.build(P, kernel.support());
    pairPasses::kernelSums<QuinticKernel, NoDensityFilter, CachedGradientFactors>(kernel, nb.nl, P, nb.f);
    const double eta2 = 0.01 * kernel.h * kernel.h;
    pairPasses::forces<CachedGradientFactors>(kernel, correction, LaminarViscosity{nu, eta2}, diffusion, nb.nl, P,
                                              nb.f, 0.0, gz, true);

    // The reference, pair by pair.
    const double support = kernel.support();
    const std::vector<double> V = volumes(P, kernel);
    Rates ref;
    std::vector<double> diffusionBound(P.size(), 0.0);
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
                const double s = -V[j] * kernel.gradFactor(r);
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
            const double gMx = momentumCorrected ? gx : F * ex, gMz = momentumCorrected ? gzc : F * ez;
            if constexpr (Diffusion::enabled)
                if (fluid && P.type[j] == std::uint8_t(ParticleType::fluid))
                    dRho += fourtakasPairTerm(P.rho[i], P.rho[j], P.z[i], P.z[j], V[j], F, diffusionBound[i]);
            const double Pi = -16 * nu / (P.rho[i] + P.rho[j]) * (du * ex + dw * ez) / (r * r + eta2);
            const double coef =
                P.mass[j] * (P.p[i] / (P.rho[i] * P.rho[i]) + P.p[j] / (P.rho[j] * P.rho[j]) + Pi);
            ax -= coef * gMx;
            az -= coef * gMz;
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
        EXPECT_NEAR(nb.f.drhodt[i], ref.drhodt[i], 1e-10 * scaleRho + diffusionBound[i]) << "particle " << i;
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

// apply continuity: the continuity rate with L_i, the accelerations with the plain
// gradient (a pass that corrected both, or neither, fails here).
TEST(Forces, equalThePairSumsWithTheContinuityCorrectedAlone)
{
    BonetLokContinuityCorrection correction;
    correction.minNeighbours = 30;
    expectEqualToThePairSums(correction, true, NoDensityDiffusion{}, false);
}

// The high-pass form (meanTime): drho/dt = plain + c - cbar, c the correction's increment
// (L_i S - plain), stored for the running mean's update once a step,
// cbar <- cbar + (dt/T)(c - cbar) for the fluid. cbar = 0 is the corrected rate, cbar = c
// the plain one (a pass that dropped the mean, or stored another increment, fails).
TEST(Forces, theHighPassContinuityCorrectionTakesOutItsRunningMean)
{
    ParticleSet P = movingBlock();
    const QuinticKernel kernel(h);
    Neighbourhood nb;
    nb.build(P, kernel.support());
    pairPasses::kernelSums<QuinticKernel, NoDensityFilter, CachedGradientFactors>(kernel, nb.nl, P, nb.f);
    const LaminarViscosity viscosity{nu, 0.01 * kernel.h * kernel.h};
    const auto rate = [&](const auto& correction) {
        pairPasses::forces<CachedGradientFactors>(kernel, correction, viscosity, NoDensityDiffusion{}, nb.nl, P, nb.f,
                                                  0.0, gz, true);
        return nb.f.drhodt;
    };
    BonetLokContinuityCorrection cc;
    cc.minNeighbours = 30;
    const std::vector<double> plain = rate(NoKernelGradientCorrection{});
    const std::vector<double> corrected = rate(cc);
    BonetLokHighPassContinuityCorrection hp{cc};
    hp.meanTime = 1;
    EXPECT_THROW(rate(hp), std::logic_error);    // no state handed over

    double largestIncrement = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
        largestIncrement = std::max(largestIncrement, std::abs(corrected[i] - plain[i]));
    ASSERT_GT(largestIncrement, 1e-3);    // the correction changes the rates here
    const double tol = 1e-12 * largestIncrement;

    std::vector<double> mean(P.size(), 0.0);
    nb.f.continuityCorrectionMean = mean.data();
    std::vector<double> r = rate(hp);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        EXPECT_NEAR(r[i], corrected[i], tol) << i;
        if (P.type[i] == std::uint8_t(ParticleType::fluid))
        {
            EXPECT_NEAR(nb.f.continuityIncrement[i], corrected[i] - plain[i], tol) << i;
        }
    }
    // Two steps of the update with dt/T = 0.25, then the rate with that mean.
    updateContinuityCorrectionMean(mean, nb.f.continuityIncrement, P.type, 0.25);
    updateContinuityCorrectionMean(mean, nb.f.continuityIncrement, P.type, 0.25);
    r = rate(hp);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const bool fluid = P.type[i] == std::uint8_t(ParticleType::fluid);
        const double expectedMean = fluid ? (1 - 0.75 * 0.75) * (corrected[i] - plain[i]) : 0.0;
        EXPECT_NEAR(mean[i], expectedMean, tol) << i;
        EXPECT_NEAR(r[i], corrected[i] - expectedMean, tol) << i;
    }
    updateContinuityCorrectionMean(mean, nb.f.continuityIncrement, P.type, 1.0);
    r = rate(hp);
    for (std::size_t i = 0; i < P.size(); ++i) EXPECT_NEAR(r[i], plain[i], tol) << i;
}

// The running mean's update, once a step with the weight dt/T, is a first-order filter of
// time constant T: what the continuity equation keeps of an increment c = cos(w t), c - cbar,
// is the high-pass of gain w T / sqrt(1 + (w T)^2) and phase lead atan(1 / (w T)) (0.84 and
// 32 degrees for the default's T = P/4, 0.99 and 9 degrees for T = P: gradientCorrection.H),
// and a constant increment is taken out with the time constant T. An update with twice the
// weight (a mean updated at both evaluations of a step with the whole dt) fails it.
TEST(Forces, theContinuityCorrectionMeanIsAFirstOrderFilterOfItsTime)
{
    const double pi = std::acos(-1.0), period = 0.4, w = 2 * pi / period;
    const int stepsPerPeriod = 2000;
    const double dt = period / stepsPerPeriod;
    const std::vector<std::uint8_t> fluid(2, std::uint8_t(ParticleType::fluid));
    for (const double periods : {0.25, 1.0})
    {
        const double T = periods * period, wT = w * T;
        std::vector<double> mean(2, 0.0), increment(2, 0.0);
        double cosSum = 0, sinSum = 0;
        const int settle = 20 * stepsPerPeriod, measure = 4 * stepsPerPeriod;
        for (int n = 0; n < settle + measure; ++n)
        {
            const double t = n * dt;
            increment[0] = std::cos(w * t);
            increment[1] = 1.0;    // a constant increment: the drift
            updateContinuityCorrectionMean(mean, increment, fluid, dt / T);
            if (n >= settle)
            {
                const double kept = increment[0] - mean[0];    // what drho/dt keeps of c
                cosSum += kept * std::cos(w * t);
                sinSum += kept * std::sin(w * t);
            }
        }
        const double a = 2 * cosSum / measure, b = 2 * sinSum / measure;    // kept = a cos + b sin
        const double gain = std::hypot(a, b), lead = std::atan2(-b, a);
        EXPECT_NEAR(gain, wT / std::sqrt(1 + wT * wT), 5e-3) << "T = " << periods << " P";
        EXPECT_NEAR(lead, std::atan(1 / wT), 1e-2) << "T = " << periods << " P";
        EXPECT_NEAR(mean[1], 1.0, 1e-6) << "the constant increment is not taken out, T = " << periods << " P";
    }
    // After one time constant a constant increment is 1 - 1/e of the way out.
    std::vector<double> mean(1, 0.0);
    const std::vector<double> one(1, 1.0);
    const std::vector<std::uint8_t> fluid1(1, std::uint8_t(ParticleType::fluid));
    for (int n = 0; n < 1000; ++n) updateContinuityCorrectionMean(mean, one, fluid1, 1e-3);
    EXPECT_NEAR(mean[0], 1 - std::exp(-1.0), 1e-3);
}

// The diffusion as SphSolver sets it up from system/sphSchemes, for the block's dx, c0
// and g.
template<class Diffusion>
Diffusion diffusionFromTheSolver(const std::string& type)
{
    ParticleSet P = movingBlock();
    const SphSchemes schemes = SphSchemes::read(Dictionary::parse(
        "kernel quintic;\nsmoothingLengthRatio 1.33;\n"
        "soundSpeed { reference flowSpeed; speed 4; coefficient 10; }\n"
        "densityDiffusion { type " + type + "; delta 0.1; }\n",
        "system/sphSchemes"));
    PhysicalProperties props;
    props.rho0 = rho0;
    props.gz = gz;
    const SphSolver solver(P, schemes, props, std::vector<std::unique_ptr<BodyMotion>>{});
    EXPECT_DOUBLE_EQ(solver.c0(), c0);
    return std::get<Diffusion>(solver.schemes().densityDiffusion);
}

FourtakasDensityDiffusion diffusionForTheBlock() { return diffusionFromTheSolver<FourtakasDensityDiffusion>("fourtakas"); }

TEST(Forces, equalThePairSumsWithCorrectionAndDiffusion)
{
    BonetLokCorrection correction;
    correction.minNeighbours = 30;
    expectEqualToThePairSums(correction, true, diffusionForTheBlock());
}

TEST(Forces, deltaSphCoefficientIsDeltaHC0)
{
    // Antuono et al.'s D_i = delta h c0 sum_j ... (densityDiffusion.H): half Fourtakas'.
    const auto d = diffusionFromTheSolver<AntuonoDensityDiffusion>("antuono");
    EXPECT_NEAR(d.coefficient, delta * h * c0, 1e-12 * delta * h * c0);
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
