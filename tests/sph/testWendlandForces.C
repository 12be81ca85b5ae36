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

// Largest |a - 0| / g over the bulk for p = rho0 g (H - z) on the lattice.
template<class Correction>
double hydrostaticImbalance(const Correction& correction)
{
    Block b(0.0);
    const double H = n * dx;
    for (std::size_t i = 0; i < b.P.size(); ++i) b.P.p[i] = rho0 * g * (H - b.P.z[i]);
    b.forces(correction, -g);
    double err = 0;
    for (std::size_t i = 0; i < b.P.size(); ++i)
        if (b.bulk(i)) err = std::max(err, std::hypot(b.nb.f.ax[i], b.nb.f.az[i]) / g);
    return err;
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
