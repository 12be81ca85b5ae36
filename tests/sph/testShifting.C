// Particle shifting (shifting.H, physics.md eq. 17):
//   dr_i = beta r0_i^2 v_max dt sum_j r_ij / r_ij^3,  r0_i = mean neighbour distance.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "freeSurface.H"
#include "kernel.H"
#include "pairPasses.H"
#include "shifting.H"
#include "sphTestTools.H"

using namespace swf;
using namespace swf::test;

namespace {

const double dx = 0.0025, h = 1.33 * dx;
const int nx = 20, nz = 20;
const double beta = 0.04, vMax = 0.5, dt = 5e-5;   // vMax dt = 0.01 dx: a realistic step

struct Shifted
{
    QuinticKernel k{h};
    ParticleSet P;
    Neighbourhood nb;
    ParticleSet before;
    double minNeighbours = 0;

    // Shift P (a lattice block, perhaps with one particle moved) once.
    explicit Shifted(ParticleSet particles, bool shiftFreeSurface = false) : P(std::move(particles))
    {
        nb.build(P, k.support());
        const auto nMax = pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(k, nb.nl, P, nb.f);
        detectFreeSurface(P, nb.f, nMax, 0.65);
        minNeighbours = 0.65 * nMax;      // as the solver passes it (sphSolver.C)
        before = P;
        shiftParticles(nb.nl, P, nb.f, k.support(), beta, vMax, dt, shiftFreeSurface, minNeighbours);
    }
    double sx(std::size_t i) const { return P.x[i] - before.x[i]; }
    double sz(std::size_t i) const { return P.z[i] - before.z[i]; }
    std::size_t slotOf(std::int64_t id) const
    {
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.id[i] == id) return i;
        return P.size();
    }
};

bool fullSupport(const ParticleSet& P, std::size_t i, double support)
{
    const double m = support + 0.3 * dx;
    return P.x[i] > m && P.x[i] < nx * dx - m && P.z[i] > m && P.z[i] < nz * dx - m;
}

} // namespace

TEST(Shifting, nothingMovesOnAPerfectLattice)
{
    Shifted S(latticeBlock(nx, nz, dx));
    int interior = 0;
    for (std::size_t i = 0; i < S.P.size(); ++i)
    {
        if (!fullSupport(S.P, i, S.k.support())) continue;
        ++interior;
        // sum_j r_ij / r_ij^3 cancels pair by pair; what is left is the rounding of the
        // lattice positions (1e-16 x) times beta r0^2 vMax dt / dx^2 ~ 1e-3: far below
        // 1e-15 dx. A bias (e.g. a self term, or an unpaired neighbour) would be ~1e-3 dx.
        EXPECT_LT(std::hypot(S.sx(i), S.sz(i)), 1e-15 * dx);
    }
    EXPECT_GT(interior, 50);
}

TEST(Shifting, displacedParticleIsPushedBack)
{
    // Move one interior particle off its site in several directions; the shift must point
    // back (negative dot product with the displacement) and follow eq. 17.
    const double offsets[][2] = {{0.1, 0.05}, {-0.2, 0.0}, {0.0, 0.15}, {-0.07, -0.12}};
    for (const auto& o : offsets)
    {
        ParticleSet P = latticeBlock(nx, nz, dx);
        const std::size_t moved = std::size_t(10 * nx + 10);     // site (10, 10), well inside
        P.x[moved] += o[0] * dx;
        P.z[moved] += o[1] * dx;
        const std::int64_t id = P.id[moved];
        Shifted S(std::move(P));
        const std::size_t i = S.slotOf(id);
        ASSERT_LT(i, S.P.size());
        const double dot = S.sx(i) * o[0] * dx + S.sz(i) * o[1] * dx;
        EXPECT_LT(dot, 0.0) << "offset (" << o[0] << ", " << o[1] << ") dx";
        // Back towards the site, not beyond it: the shift is shorter than the displacement.
        EXPECT_LT(std::hypot(S.sx(i), S.sz(i)), std::hypot(o[0], o[1]) * dx);

        // Eq. 17 by brute force over the neighbours within the support.
        double sumX = 0, sumZ = 0, sumR = 0;
        int n = 0;
        for (std::size_t j = 0; j < S.before.size(); ++j)
        {
            const double ex = S.before.x[i] - S.before.x[j], ez = S.before.z[i] - S.before.z[j];
            const double r = std::hypot(ex, ez);
            if (j == i || r >= S.k.support()) continue;
            sumX += ex / (r * r * r);
            sumZ += ez / (r * r * r);
            sumR += r;
            ++n;
        }
        const double r0 = sumR / n, scale = beta * r0 * r0 * vMax * dt;
        // Same terms summed in another order; the sum is ~1e-1 / dx^2 against terms of
        // 1 / dx^2: 1e-12 of the shift's size covers it.
        const double size = std::hypot(scale * sumX, scale * sumZ);
        EXPECT_NEAR(S.sx(i), scale * sumX, 1e-12 * size + 1e-22);
        EXPECT_NEAR(S.sz(i), scale * sumZ, 1e-12 * size + 1e-22);
    }
}

TEST(Shifting, freeSurfaceAndWallsAreSpared)
{
    // A disordered block: every particle would shift; the flagged free surface (all four
    // edges here, no walls) must not, unless shiftFreeSurface; walls never.
    ParticleSet P = latticeBlock(nx, nz, dx, 0.1);
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.z[i] < 2 * dx) P.type[i] = std::uint8_t(ParticleType::wall);
    Shifted S(P);
    int flagged = 0, moved = 0;
    for (std::size_t i = 0; i < S.P.size(); ++i)
    {
        const bool still = S.sx(i) == 0 && S.sz(i) == 0;
        if (!S.P.isFluid(i)) { EXPECT_TRUE(still); }
        else if (S.nb.f.freeSurface[i]) { ++flagged; EXPECT_TRUE(still); }
        else if (double(S.nb.f.N[i]) >= S.minNeighbours) moved += !still;
    }
    EXPECT_GT(flagged, 0);
    EXPECT_GT(moved, 100);

    Shifted all(P, true);
    int flaggedMoved = 0;
    for (std::size_t i = 0; i < all.P.size(); ++i)
    {
        const bool still = all.sx(i) == 0 && all.sz(i) == 0;
        if (!all.P.isFluid(i)) { EXPECT_TRUE(still); }
        else if (all.nb.f.freeSurface[i]) flaggedMoved += !still;
    }
    EXPECT_EQ(flaggedMoved, flagged);
}

// delta+ shifting's Taylor correction (shifting.H): in a linear flow field a shifted particle
// takes the field's u, w and rho at its new place, in the interior and in the rows under
// the free surface (where M_i is far from I but invertible); without the correction it
// keeps its old values. Wendland C2, h = 2 dx (the default's kernel).
TEST(Shifting, deltaPlusTaylorCorrectionGivesAShiftedParticleTheLinearFieldAtItsNewPlace)
{
    const WendlandC2Kernel k(2.0 * dx);
    const auto field = [](double x, double z) {
        return std::array<double, 3>{0.3 + 40.0 * x - 25.0 * z, -0.1 + 15.0 * x + 30.0 * z,
                                     1000.0 * (1.0 + 2.0 * x - 3.0 * z)};
    };
    for (const bool taylor : {true, false})
    {
        ParticleSet P = latticeBlock(nx, nz, dx, 0.15);     // disordered: every particle shifts
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            const auto v = field(P.x[i], P.z[i]);
            P.u[i] = v[0];
            P.w[i] = v[1];
            P.rho[i] = v[2];
        }
        Neighbourhood nb;
        nb.build(P, k.support());
        const auto nMax = pairPasses::kernelSums<WendlandC2Kernel, NoDensityFilter>(k, nb.nl, P, nb.f);
        const ParticleSet before = P;
        const double scale = 0.4 * 0.05 * 4 * k.support() * k.support();     // C CFL Ma (2h)^2 at Ma 0.05
        shiftParticlesDeltaPlus(k, nb.nl, P, nb.f, dx, scale, 0.9 * double(nMax), taylor);
        int checked = 0, underSurface = 0;
        double largestShift = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            const double sx = P.x[i] - before.x[i], sz = P.z[i] - before.z[i];
            largestShift = std::max(largestShift, std::hypot(sx, sz));
            // Sites whose support stays inside the block in x and under it at the bottom;
            // the top rows (the free surface side) included, down to two rows from the top.
            const double m = k.support() + 0.3 * dx;
            if (!(P.x[i] > m && P.x[i] < nx * dx - m && P.z[i] > m && P.z[i] < (nz - 2) * dx)) continue;
            if (std::hypot(sx, sz) < 1e-4 * dx) continue;
            const auto now = field(P.x[i], P.z[i]), was = field(before.x[i], before.z[i]);
            ++checked;
            if (P.z[i] > nz * dx - k.support()) ++underSurface;
            for (int c = 0; c < 3; ++c)
            {
                const double got = c == 0 ? P.u[i] : c == 1 ? P.w[i] : P.rho[i];
                const double moved = std::abs(now[c] - was[c]);
                if (taylor)
                    EXPECT_NEAR(got, now[c], 1e-9 * moved + 1e-12 * std::abs(now[c]))
                        << "component " << c << " of particle " << i;
                else
                    EXPECT_NEAR(got, was[c], 1e-12 * std::abs(was[c])) << "component " << c << " of particle " << i;
            }
        }
        EXPECT_GT(largestShift, 1e-3 * dx);
        EXPECT_GT(checked, 100);
        EXPECT_GT(underSurface, 10);
    }
}
