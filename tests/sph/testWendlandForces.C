// The force pass (pairPasses::forces) with the Wendland C2 kernel (the default preset's,
// h = 2 dx): continuity of a linear velocity field and momentum of a hydrostatic pressure
// field in the bulk of a block, against the continuum values, with the Bonet-Lok
// correction (exact for linear fields) and without it (the kernel's discretisation
// error). Masses are m_j = rho0 V_j with V_j = 1 / sum_k W_jk summed here, pair by pair.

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

constexpr double dx = 0.01, rho0 = 1000, g = 9.81;
constexpr int n = 30;
// v = A r + v0: div v = a11 + a22 = 0.2 1/s, plus shear and rotation.
constexpr double a11 = 0.3, a12 = 0.5, a21 = -0.2, a22 = -0.1, u0 = 0.05, w0 = -0.02;

struct Block
{
    ParticleSet P;
    Neighbourhood nb;
    WendlandC2Kernel kernel{2 * dx};

    explicit Block(double jitter)
    {
        P = latticeBlock(n, n, dx, jitter);
        nb.build(P, kernel.support());
        // V_j = 1 / sum_k W_jk (self included), over every particle: no neighbour list.
        for (std::size_t j = 0; j < P.size(); ++j)
        {
            double s = 0;
            for (std::size_t k = 0; k < P.size(); ++k) s += kernel.W(std::hypot(P.x[j] - P.x[k], P.z[j] - P.z[k]));
            P.mass[j] = rho0 / s;
            P.rho[j] = rho0;
        }
        pairPasses::kernelSums<WendlandC2Kernel, NoDensityFilter>(kernel, nb.nl, P, nb.f);
    }
    // Two supports from every edge: i's neighbours have full supports themselves.
    bool bulk(std::size_t i) const
    {
        const double m = 2 * kernel.support(), L = n * dx;
        return P.x[i] > m && P.x[i] < L - m && P.z[i] > m && P.z[i] < L - m;
    }
    template<class Correction>
    void forces(const Correction& correction, double gz)
    {
        pairPasses::forces(kernel, correction, NoViscosity{}, NoDensityDiffusion{}, nb.nl, P, nb.f, 0.0, gz, true);
    }
};

BonetLokCorrection everywhere()
{
    BonetLokCorrection c;
    c.minNeighbours = 0;
    return c;
}

// Largest |drho/dt + rho0 div v| / (rho0 div v) over the bulk, for v = A r + v0.
template<class Correction>
double continuityError(double jitter, const Correction& correction)
{
    Block b(jitter);
    for (std::size_t i = 0; i < b.P.size(); ++i)
    {
        b.P.u[i] = a11 * b.P.x[i] + a12 * b.P.z[i] + u0;
        b.P.w[i] = a21 * b.P.x[i] + a22 * b.P.z[i] + w0;
    }
    b.forces(correction, 0.0);
    const double exact = -rho0 * (a11 + a22);
    double err = 0;
    std::size_t bulk = 0;
    for (std::size_t i = 0; i < b.P.size(); ++i)
        if (b.bulk(i))
        {
            ++bulk;
            err = std::max(err, std::abs(b.nb.f.drhodt[i] - exact) / std::abs(exact));
        }
    EXPECT_GT(bulk, 150u);
    return err;
}

// Largest |a - 0| / g for p = rho0 g (H - z) on the lattice (disordered by jitter dx),
// over the bulk or, with bulkOnly false, over every particle of the block, its edges and
// corners included.
template<class Correction>
double hydrostaticImbalance(const Correction& correction, double jitter = 0.0, bool bulkOnly = true)
{
    Block b(jitter);
    const double H = n * dx;
    for (std::size_t i = 0; i < b.P.size(); ++i) b.P.p[i] = rho0 * g * (H - b.P.z[i]);
    b.forces(correction, -g);
    double err = 0;
    for (std::size_t i = 0; i < b.P.size(); ++i)
        if (!bulkOnly || b.bulk(i)) err = std::max(err, std::hypot(b.nb.f.ax[i], b.nb.f.az[i]) / g);
    return err;
}

BonetLokSplitCorrection splitEverywhere()
{
    BonetLokSplitCorrection c;
    c.minNeighbours = 0;
    return c;
}

} // namespace

TEST(WendlandForces, correctedContinuityOfALinearFieldIsExact)
{
    // -sum_j V_j (L_i grad W_ij) (x) r_ij = I, so sum_j rho0 V_j (A r_ij) . L_i grad W_ij
    // = -rho0 tr A, on any particle arrangement: round-off, on the lattice and disordered.
    EXPECT_LT(continuityError(0.0, everywhere()), 1e-10);
    EXPECT_LT(continuityError(0.2, everywhere()), 1e-10);
}

TEST(WendlandForces, uncorrectedContinuityIsWithinTheDiscretisationError)
{
    // Without L: drho/dt = -rho0 A : M, M = -sum_j V_j grad W_ij (x) r_ij, whose continuum
    // value is I. On the lattice M = c I, |c - 1| the lattice quadrature error of the
    // kernel's second moment at h = 2 dx (measured 2.0e-3); on a lattice disordered by
    // +-0.2 dx, M departs from I by the order of the disorder (measured 0.15).
    const double lattice = continuityError(0.0, NoKernelGradientCorrection{});
    const double disordered = continuityError(0.2, NoKernelGradientCorrection{});
    EXPECT_LT(lattice, 5e-3);
    EXPECT_LT(disordered, 0.3);
    EXPECT_GT(disordered, 10 * lattice);    // the disorder is what the correction removes
    // The same M scales the pressure gradient: the uncorrected hydrostatic imbalance on
    // the lattice is (c - 1) g, the same number.
    EXPECT_NEAR(hydrostaticImbalance(NoKernelGradientCorrection{}), lattice, 1e-8);
}

TEST(WendlandForces, hydrostaticPressureGradientBalancesGravity)
{
    // -sum_j m_j (p_i + p_j)/rho0^2 L_i grad W_ij = -grad p / rho0 = g exactly with L (and
    // sum_j V_j grad W_ij = 0 in the bulk of the lattice); without it, (c - 1) g, 0.2 % of g.
    EXPECT_LT(hydrostaticImbalance(everywhere()), 1e-10);
    EXPECT_LT(hydrostaticImbalance(NoKernelGradientCorrection{}), 5e-3);
}

// E_i = -2 p_i/rho0 sum_j V_j F_ij r_ij for p = rho0 g (H - z), summed here pair by pair
// over every particle (no neighbour list), and the largest |a_i - g - E_i| / g of the
// force pass with the split pressure term.
double splitPressureResidual(double jitter)
{
    Block b(jitter);
    const double H = n * dx;
    for (std::size_t i = 0; i < b.P.size(); ++i) b.P.p[i] = rho0 * g * (H - b.P.z[i]);
    b.forces(splitEverywhere(), -g);
    double err = 0;
    for (std::size_t i = 0; i < b.P.size(); ++i)
    {
        double ex = 0, ez = 0;
        for (std::size_t j = 0; j < b.P.size(); ++j)
        {
            const double rx = b.P.x[i] - b.P.x[j], rz = b.P.z[i] - b.P.z[j];
            const double r = std::hypot(rx, rz);
            if (j == i || r >= b.kernel.support()) continue;
            const double Vj = b.P.mass[j] / rho0;
            ex -= Vj * b.kernel.gradFactor(r) * rx;
            ez -= Vj * b.kernel.gradFactor(r) * rz;
        }
        ex *= 2 * b.P.p[i] / rho0;
        ez *= 2 * b.P.p[i] / rho0;
        err = std::max(err, std::hypot(b.nb.f.ax[i] - ex, b.nb.f.az[i] - ez) / g);
    }
    return err;
}

TEST(WendlandForces, splitPressureTermLeavesOnlyTheUncorrectedPartOfAHydrostaticField)
{
    // dv/dt = -L_i sum_j m_j (p_j - p_i)/(rho_i rho_j) g_ij + E_i + g: the corrected difference
    // part is -grad p / rho0 for a linear p on any arrangement and any support, so for the
    // hydrostatic field what is left is E_i alone, at every particle of the block, its edges
    // and corners (half and quarter supports) included, on the lattice and disordered.
    EXPECT_LT(splitPressureResidual(0.0), 1e-9);
    EXPECT_LT(splitPressureResidual(0.2), 1e-9);
    // E_i is zero in the bulk of the lattice, so there the balance is exact, as with the
    // plain correction; at the edges the plain correction's L_i E_i is far from zero.
    EXPECT_LT(hydrostaticImbalance(splitEverywhere()), 1e-10);
    EXPECT_GT(hydrostaticImbalance(everywhere(), 0.0, false), 1.0);
    // Without L (the correction off) the split term is the symmetric one.
    BonetLokSplitCorrection off;
    off.minNeighbours = 1e9;
    EXPECT_NEAR(hydrostaticImbalance(off, 0.2, false), hydrostaticImbalance(NoKernelGradientCorrection{}, 0.2, false),
                1e-9);
}

// L_zz of the particle of column n/2, row n-3 (two rows below the block's top edge, a
// truncated support) while it moves up by dz in `steps` steps, with the blend of `c`.
std::vector<double> lzzAlongAPath(const BonetLokCorrection& c, double dz, int steps)
{
    Block b(0.0);
    const std::size_t i = std::size_t(n - 3) * n + n / 2;   // latticeBlock: row by row
    const double z0 = b.P.z[i];
    std::vector<double> Lzz;
    for (int k = 0; k <= steps; ++k)
    {
        b.P.z[i] = z0 + dz * k / steps;
        b.nb.build(b.P, b.kernel.support());
        pairPasses::kernelSums<WendlandC2Kernel, NoDensityFilter>(b.kernel, b.nb.nl, b.P, b.nb.f);
        Lzz.push_back(pairPasses::correctionMatrices(b.kernel, c, b.nb.nl, b.P, b.nb.f)[i].zz);
    }
    return Lzz;
}

double largestStep(const std::vector<double>& v)
{
    double s = 0;
    for (std::size_t k = 1; k < v.size(); ++k) s = std::max(s, std::abs(v[k] - v[k - 1]));
    return s;
}

TEST(WendlandForces, momentsSupportMeasureBlendsTheCorrectionContinuously)
{
    // supportMeasure moments: beta from tr(M_i)/2, which is 1 for a full support and
    // continuous in the positions; neighbourCount: beta from N_i, which jumps by
    // 1/blendNeighbours each time a neighbour crosses the support radius.
    BonetLokCorrection moments;
    moments.momentsMeasure = true;
    moments.minNeighbours = 0.75;     // full from tr(M)/2 = 0.95: the lattice's bulk has 0.998
    moments.blendNeighbours = 0.2;
    Block b(0.0);
    const auto Lm = pairPasses::correctionMatrices(b.kernel, moments, b.nb.nl, b.P, b.nb.f);
    const auto Lfull = pairPasses::correctionMatrices(b.kernel, everywhere(), b.nb.nl, b.P, b.nb.f);
    for (std::size_t i = 0; i < b.P.size(); ++i)
    {
        if (b.bulk(i)) { EXPECT_NEAR(Lm[i].zz, Lfull[i].zz, 1e-12); }   // full support: the whole L
        if (b.P.z[i] > (n - 1.5) * dx) { EXPECT_EQ(Lm[i].zz, 1.0); }      // the edge row: none
    }
    const std::uint32_t nMax = *std::max_element(b.nb.f.N.begin(), b.nb.f.N.end());
    BonetLokCorrection count;
    count.minNeighbours = 0.65 * nMax;
    count.blendNeighbours = 0.2 * nMax;
    // Over one dx in 400 steps: the moments blend moves by steps of the order of the step,
    // the count blend jumps.
    const auto smooth = lzzAlongAPath(moments, dx, 400), jumps = lzzAlongAPath(count, dx, 400);
    EXPECT_GT(std::abs(smooth.back() - smooth.front()), 0.01);      // it does change along the path
    EXPECT_LT(largestStep(smooth), 0.05 * std::abs(smooth.back() - smooth.front()));
    EXPECT_GT(largestStep(jumps), 5 * largestStep(smooth));
}
