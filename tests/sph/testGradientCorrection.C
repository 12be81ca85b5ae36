// Kernel gradient correction (Bonet & Lok, physics.md eqs. 13-14) as the solver computes
// it: pairPasses::kernelSums (V_j = 1/sum_k W_jk) then pairPasses::correctionMatrices, on a
// disordered lattice block with the cell-list neighbour search.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gradientCorrection.H"
#include "kernel.H"
#include "pairPasses.H"
#include "sphTestTools.H"

using namespace swf;
using namespace swf::test;

namespace {

const double dx = 0.0025;             // the lambda = 0.25 case's spacing
const double h = 1.33 * dx;
const int nx = 24, nz = 24;
const double jitter = 0.1;            // +-0.1 dx: a disordered, but not degenerate, lattice

// A = a + b x + c z
const double a = 3.0, b = 2.0, c = -5.0;
double field(double x, double z) { return a + b * x + c * z; }

// Far enough from every edge of the block that the whole support is inside it.
bool fullSupport(const ParticleSet& P, std::size_t i, double support)
{
    const double m = support + jitter * dx;
    return P.x[i] > m && P.x[i] < nx * dx - m && P.z[i] > m && P.z[i] < nz * dx - m;
}

struct Gradient { double x = 0, z = 0; };

// sum_j V_j (A_j - A_i) grad_i W_ij, multiplied by L_i when given.
Gradient gradientOf(const QuinticKernel& k, const Neighbourhood& nb, const ParticleSet& P, std::size_t i,
                    const CorrectionMatrix* L = nullptr)
{
    Gradient g;
    const double Ai = field(P.x[i], P.z[i]);
    std::uint32_t js[NeighbourList::maxNeighbours];
    const int count = nb.nl.gather(i, js);
    for (int m = 0; m < count; ++m)
    {
        const std::uint32_t j = js[m];
        const double ex = P.x[i] - P.x[j], ez = P.z[i] - P.z[j];
        const double F = k.gradFactor(std::sqrt(ex * ex + ez * ez));
        const double dA = field(P.x[j], P.z[j]) - Ai;
        g.x += nb.f.V[j] * dA * F * ex;
        g.z += nb.f.V[j] * dA * F * ez;
    }
    if (L) applyCorrection(L->xx, L->xz, L->zz, g.x, g.z);
    return g;
}

double relativeError(const Gradient& g) { return std::hypot(g.x - b, g.z - c) / std::hypot(b, c); }

// det of the bracket of eq. 14, recomputed here: -sum_j V_j r_ij (x) grad_i W_ij.
double bracketDeterminant(const QuinticKernel& k, const Neighbourhood& nb, const ParticleSet& P, std::size_t i)
{
    double Mxx = 0, Mxz = 0, Mzz = 0;
    std::uint32_t js[NeighbourList::maxNeighbours];
    const int count = nb.nl.gather(i, js);
    for (int m = 0; m < count; ++m)
    {
        const std::uint32_t j = js[m];
        const double ex = P.x[i] - P.x[j], ez = P.z[i] - P.z[j];
        const double s = -nb.f.V[j] * k.gradFactor(std::sqrt(ex * ex + ez * ez));
        Mxx += s * ex * ex; Mxz += s * ex * ez; Mzz += s * ez * ez;
    }
    return Mxx * Mzz - Mxz * Mxz;
}

bool isIdentity(const CorrectionMatrix& L) { return L.xx == 1 && L.xz == 0 && L.zz == 1; }

struct Block
{
    QuinticKernel kernel{h};
    ParticleSet P = latticeBlock(nx, nz, dx, jitter);
    Neighbourhood nb;
    std::uint32_t nMax = 0;

    // wallRows: bottom rows turned into wall particles; jet: a line of that many fluid
    // particles sticking out of the block's right side at mid-height (a thin jet, whose
    // tip has collinear neighbours only: a singular bracket).
    explicit Block(int wallRows = 0, int jet = 0)
    {
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.z[i] < wallRows * dx) P.type[i] = std::uint8_t(ParticleType::wall);
        for (int m = 0; m < jet; ++m) P.add((nx + 0.5 + m) * dx, 0.5 * nz * dx, ParticleType::fluid);
        nb.build(P, kernel.support());
        nMax = pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(kernel, nb.nl, P, nb.f);
    }
    std::vector<CorrectionMatrix> L;
    void correct(BonetLokCorrection corr) { L = pairPasses::correctionMatrices(kernel, corr, nb.nl, P, nb.f); }
    // As the solver sets it (sphSolver.C): the guard's count from the largest N.
    BonetLokCorrection solverCorrection() const
    {
        BonetLokCorrection corr;
        corr.minNeighbours = corr.fullSupportFraction * double(nMax);
        return corr;
    }
};

} // namespace

TEST(GradientCorrection, linearFieldGradientIsExact)
{
    Block B;
    B.correct(B.solverCorrection());
    int interior = 0, corrected = 0, uncorrectedOff = 0;
    double worstCorrected = 0, worstUncorrected = 0;
    for (std::size_t i = 0; i < B.P.size(); ++i)
    {
        if (isIdentity(B.L[i])) { EXPECT_FALSE(fullSupport(B.P, i, B.kernel.support())); continue; }
        ++corrected;
        // L_i M_i = I to round-off: the corrected gradient of a linear field is exact for
        // every particle whose correction is on (truncated supports included). The sums
        // round at ~1e-16 of terms ~1, times cond(M) ~ 1-10 near the edges; 1e-10 leaves
        // a wide margin and is 1e7 below the uncorrected error.
        const double eCorr = relativeError(gradientOf(B.kernel, B.nb, B.P, i, &B.L[i]));
        EXPECT_LT(eCorr, 1e-10) << "particle at (" << B.P.x[i] / dx << ", " << B.P.z[i] / dx << ") dx";
        worstCorrected = std::max(worstCorrected, eCorr);
        if (!fullSupport(B.P, i, B.kernel.support())) continue;
        ++interior;
        const double eRaw = relativeError(gradientOf(B.kernel, B.nb, B.P, i));
        worstUncorrected = std::max(worstUncorrected, eRaw);
        uncorrectedOff += eRaw > 1e-3;
    }
    EXPECT_GT(interior, 150);
    EXPECT_GT(corrected, interior);     // edge particles with enough neighbours are corrected too
    // Teeth: without L the gradient is off by more than 1e-3 (on the perfect lattice by
    // 9e-4, physics.md eq. 14's 1.0009; the disorder adds to it), at most interior
    // particles; so an L that did nothing would fail the 1e-10 above by 7 orders.
    EXPECT_GT(worstUncorrected, 1e-3);
    EXPECT_GT(uncorrectedOff, interior / 2);
    RecordProperty("worstCorrected", std::to_string(worstCorrected));
    RecordProperty("worstUncorrected", std::to_string(worstUncorrected));
}

TEST(GradientCorrection, fewNeighboursGetIdentity)
{
    Block B;
    BonetLokCorrection corr = B.solverCorrection();
    // The full support holds 45 lattice particles (physics.md eq. 9); the disorder pulls
    // a few of the 4 dx neighbours inside.
    ASSERT_GE(B.nMax, 45u);
    // Only the neighbour guard: a determinant limit of 0 lets every non-degenerate
    // bracket through, so any identity below comes from N < fraction * max N.
    corr.minDeterminant = 0;
    B.correct(corr);
    int guarded = 0, guardedWithGoodBracket = 0;
    for (std::size_t i = 0; i < B.P.size(); ++i)
    {
        const bool few = double(B.nb.f.N[i]) < corr.minNeighbours;
        EXPECT_EQ(isIdentity(B.L[i]), few) << "N = " << B.nb.f.N[i] << ", limit " << corr.minNeighbours;
        if (few)
        {
            ++guarded;
            guardedWithGoodBracket += bracketDeterminant(B.kernel, B.nb, B.P, i) > 0.1;
        }
    }
    EXPECT_GT(guarded, 0);
    // Some guarded particles have a well-conditioned bracket: the N guard, not the
    // determinant, is what sets their L to I (a guard that compared against N of the
    // wrong particle, or not at all, fails above).
    EXPECT_GT(guardedWithGoodBracket, 0);
}

TEST(GradientCorrection, illConditionedBracketGetsIdentity)
{
    // On the block alone the smallest determinant is ~0.17 (a corner); the jet's tip has
    // det = 0, where an unguarded inverse would be infinite.
    Block B(0, 10);
    BonetLokCorrection corr;
    corr.minNeighbours = 0;          // only the determinant guard
    corr.minDeterminant = 0.1;
    B.correct(corr);
    int guarded = 0, corrected = 0;
    for (std::size_t i = 0; i < B.P.size(); ++i)
    {
        const double det = bracketDeterminant(B.kernel, B.nb, B.P, i);
        if (std::abs(det - corr.minDeterminant) < 1e-9) continue;   // too close to call
        EXPECT_EQ(isIdentity(B.L[i]), det <= corr.minDeterminant) << "det " << det;
        (det <= corr.minDeterminant ? guarded : corrected)++;
    }
    EXPECT_GT(guarded, 3);           // the jet's particles beyond the block's reach
    EXPECT_GT(corrected, 0);
    for (std::size_t i = 0; i < B.P.size(); ++i)
        EXPECT_TRUE(std::isfinite(B.L[i].xx) && std::isfinite(B.L[i].xz) && std::isfinite(B.L[i].zz));

    // An impossible limit turns every correction off.
    corr.minDeterminant = 1e300;
    B.correct(corr);
    for (std::size_t i = 0; i < B.P.size(); ++i) EXPECT_TRUE(isIdentity(B.L[i]));
}

TEST(GradientCorrection, boundaryParticlesGetIdentity)
{
    // 4 rows of wall particles at the bottom: they get L = I, and the fluid above them,
    // which counts them as neighbours, is still exact.
    Block B(4);
    B.correct(B.solverCorrection());
    int walls = 0;
    for (std::size_t i = 0; i < B.P.size(); ++i)
    {
        if (B.P.type[i] != std::uint8_t(ParticleType::fluid))
        {
            ++walls;
            EXPECT_TRUE(isIdentity(B.L[i]));
        }
        else if (fullSupport(B.P, i, B.kernel.support()))
        {
            EXPECT_FALSE(isIdentity(B.L[i]));
            EXPECT_LT(relativeError(gradientOf(B.kernel, B.nb, B.P, i, &B.L[i])), 1e-10);   // as above
        }
    }
    EXPECT_EQ(walls, 4 * nx);
}
