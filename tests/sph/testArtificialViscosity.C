// Monaghan & Kos (1999) artificial viscosity (viscosity.H, physics.md eq. 12 option):
//   Pi_ij = - alpha cbar_ij mu_ij / rhobar_ij  for v_ij . r_ij < 0, else 0,
//   mu_ij = h v_ij . r_ij / (r_ij^2 + 0.01 h^2)
// the term alone, then in the force pass on an isolated pair of particles.

#include <gtest/gtest.h>

#include <cmath>

#include "kernel.H"
#include "pairPasses.H"
#include "sphTestTools.H"
#include "viscosity.H"

using namespace swf;
using namespace swf::test;

namespace {

constexpr double dx = 0.01;

ArtificialViscosity viscosityFor(double h, double alpha = 0.1)
{
    ArtificialViscosity v;
    v.alpha = alpha;
    v.h = h;
    v.eta2 = 0.01 * h * h;
    return v;
}

} // namespace

TEST(ArtificialViscosity, zeroForRecedingPairs)
{
    const ArtificialViscosity v = viscosityFor(1.33 * dx);
    // Receding (v_ij . r_ij > 0) and moving side by side (= 0): no viscous pressure.
    EXPECT_EQ(v.Pi(PairState{0.5 * dx, dx * dx, 1000, 1002, 40, 41}), 0.0);
    EXPECT_EQ(v.Pi(PairState{1e-9, dx * dx, 1000, 1002, 40, 41}), 0.0);
    EXPECT_EQ(v.Pi(PairState{0.0, dx * dx, 1000, 1002, 40, 41}), 0.0);
}

TEST(ArtificialViscosity, monaghanKosForApproachingPairs)
{
    const double h = 1.33 * dx, alpha = 0.1;
    const ArtificialViscosity v = viscosityFor(h, alpha);
    const double r = 1.1 * dx, rhoI = 1000, rhoJ = 1003, cI = 40, cJ = 40.4;
    for (const double speed : {1e-3, 0.1, 2.0})
    {
        const double vr = -speed * r;    // head-on at `speed`
        const double mu = h * vr / (r * r + 0.01 * h * h);
        const double expected = -alpha * 0.5 * (cI + cJ) * mu / (0.5 * (rhoI + rhoJ));
        const double Pi = v.Pi(PairState{vr, r * r, rhoI, rhoJ, cI, cJ});
        EXPECT_GT(Pi, 0.0) << "an approaching pair must repel";
        EXPECT_NEAR(Pi, expected, 1e-13 * expected) << speed;
    }
    // Linear in alpha and in the approach speed.
    const PairState s{-0.05 * r, r * r, rhoI, rhoJ, cI, cJ};
    EXPECT_NEAR(viscosityFor(h, 2 * alpha).Pi(s), 2 * v.Pi(s), 1e-14);
    EXPECT_NEAR(v.Pi(PairState{-0.1 * r, r * r, rhoI, rhoJ, cI, cJ}), 2 * v.Pi(s), 1e-14);
}

namespace {

// Two particles alone, a distance 1.2 dx apart along a slant, with unequal masses,
// densities and pressures, approaching or receding along their line.
struct IsolatedPair
{
    ParticleSet P;
    Neighbourhood nb;
    QuinticKernel kernel{1.33 * dx};

    explicit IsolatedPair(double approachSpeed, ParticleType second = ParticleType::fluid)
    {
        P.dx = dx;
        const double ex = 0.96 * dx, ez = 0.72 * dx;    // r = 1.2 dx
        P.add(0.5, 0.5, ParticleType::fluid);
        P.add(0.5 + ex, 0.5 + ez, second);
        const double r = std::hypot(ex, ez);
        P.rho = {1000.0, 1004.0};
        P.mass = {1000 * dx * dx, 1.3 * 1000 * dx * dx};
        P.p = {150.0, 420.0};
        // Particle 0 moves towards 1 and 1 towards 0 (approachSpeed > 0), with a common drift.
        P.u = {0.2 + 0.5 * approachSpeed * ex / r, 0.2 - 0.5 * approachSpeed * ex / r};
        P.w = {-0.1 + 0.5 * approachSpeed * ez / r, -0.1 - 0.5 * approachSpeed * ez / r};
        nb.build(P, kernel.support());
        nb.f.resize(P.size(), false, true);
        nb.f.c = {40.0, 40.6};
    }

    template<class Viscosity>
    void forces(const Viscosity& viscosity)
    {
        pairPasses::kernelSums<QuinticKernel, NoDensityFilter>(kernel, nb.nl, P, nb.f);
        pairPasses::forces(kernel, NoKernelGradientCorrection{}, viscosity, NoDensityDiffusion{}, nb.nl, P, nb.f, 0.0,
                           0.0, true);
    }
};

} // namespace

TEST(ArtificialViscosity, deceleratesAnApproachingPairAndConservesMomentum)
{
    IsolatedPair pair(0.5);
    pair.forces(viscosityFor(pair.kernel.h));
    const std::vector<double> ax = pair.nb.f.ax, az = pair.nb.f.az;
    IsolatedPair pressureOnly(0.5);
    pressureOnly.forces(NoViscosity{});

    // The viscous part of the acceleration, written out for the one pair:
    //   a_0 = - m_1 Pi_01 F(r) r_01,  a_1 = - m_0 Pi_10 F(r) r_10
    const ParticleSet& P = pair.P;
    const double ex = P.x[0] - P.x[1], ez = P.z[0] - P.z[1], r2 = ex * ex + ez * ez;
    const double vr = (P.u[0] - P.u[1]) * ex + (P.w[0] - P.w[1]) * ez;
    ASSERT_LT(vr, 0.0);
    const double h = pair.kernel.h, mu = h * vr / (r2 + 0.01 * h * h);
    const double Pi = -0.1 * 0.5 * (40.0 + 40.6) * mu / (0.5 * (P.rho[0] + P.rho[1]));
    const double F = pair.kernel.gradFactor(std::sqrt(r2));
    const double viscX0 = ax[0] - pressureOnly.nb.f.ax[0], viscZ0 = az[0] - pressureOnly.nb.f.az[0];
    const double viscX1 = ax[1] - pressureOnly.nb.f.ax[1], viscZ1 = az[1] - pressureOnly.nb.f.az[1];
    const double scale = std::abs(P.mass[1] * Pi * F) * std::sqrt(r2);
    ASSERT_GT(scale, 1e-3);
    EXPECT_NEAR(viscX0, -P.mass[1] * Pi * F * ex, 1e-10 * scale);
    EXPECT_NEAR(viscZ0, -P.mass[1] * Pi * F * ez, 1e-10 * scale);
    EXPECT_NEAR(viscX1, P.mass[0] * Pi * F * ex, 1e-10 * scale);
    EXPECT_NEAR(viscZ1, P.mass[0] * Pi * F * ez, 1e-10 * scale);

    // Each decelerates: its viscous acceleration opposes its velocity relative to the other.
    const double u01 = P.u[0] - P.u[1], w01 = P.w[0] - P.w[1];
    EXPECT_LT(viscX0 * u01 + viscZ0 * w01, 0.0);
    EXPECT_GT(viscX1 * u01 + viscZ1 * w01, 0.0);
    // The relative speed drops: d(v_01 . r_01)/dt from the viscous term is positive.
    EXPECT_GT((viscX0 - viscX1) * ex + (viscZ0 - viscZ1) * ez, 0.0);

    // Antisymmetric pair force (no gradient correction): m_0 a_0 + m_1 a_1 = 0 for the
    // total (pressure + viscous) force of the isolated pair, gravity off.
    const double momentumScale = P.mass[0] * std::hypot(ax[0], az[0]);
    ASSERT_GT(momentumScale, 0.0);
    EXPECT_NEAR(P.mass[0] * ax[0] + P.mass[1] * ax[1], 0.0, 1e-12 * momentumScale);
    EXPECT_NEAR(P.mass[0] * az[0] + P.mass[1] * az[1], 0.0, 1e-12 * momentumScale);
}

TEST(ArtificialViscosity, leavesARecedingPairToThePressure)
{
    IsolatedPair pair(-0.5);
    pair.forces(viscosityFor(pair.kernel.h));
    IsolatedPair pressureOnly(-0.5);
    pressureOnly.forces(NoViscosity{});
    for (std::size_t i = 0; i < 2; ++i)
    {
        EXPECT_NE(pair.nb.f.ax[i], 0.0);
        EXPECT_DOUBLE_EQ(pair.nb.f.ax[i], pressureOnly.nb.f.ax[i]) << i;
        EXPECT_DOUBLE_EQ(pair.nb.f.az[i], pressureOnly.nb.f.az[i]) << i;
    }
}

// laminarWallArtificial: the laminar term between every pair, the artificial term added
// only where the neighbour is a fixed wall particle (not fluid, not a moving body), with c0
// for the mean sound speed; laminar and artificial over one denominator.
TEST(LaminarWallArtificialViscosity, addsTheArtificialTermOnFluidWallPairsOnly)
{
    const double h = 1.33 * dx, alpha = 0.1, nu = 1e-3;    // a large nu, so that it shows
    const LaminarViscosity laminar{nu, 0.01 * h * h};
    // The pair's local sound speeds are 40 and 40.6 (IsolatedPair): c0 = their mean.
    const double c0 = 40.3;
    const LaminarWallArtificialViscosity wallFriction{nu, 0.01 * h * h, 2.0 * alpha * c0 * h};
    const LaminarArtificialViscosity everywhere{laminar, viscosityFor(h, alpha)};
    for (const ParticleType second : {ParticleType::fluid, ParticleType::wall, ParticleType::body})
    {
        const bool wall = second == ParticleType::wall;
        IsolatedPair withFriction(0.5, second), laminarOnly(0.5, second), both(0.5, second);
        withFriction.forces(wallFriction);
        laminarOnly.forces(laminar);
        both.forces(everywhere);
        // Particle 0 is fluid: beside a fluid particle or a body's the laminar term alone,
        // beside a wall particle the laminar and the artificial term.
        const auto& expected = wall ? both.nb.f : laminarOnly.nb.f;
        const auto& other = wall ? laminarOnly.nb.f : both.nb.f;
        const double scale = std::hypot(expected.ax[0], expected.az[0]);
        EXPECT_NEAR(withFriction.nb.f.ax[0], expected.ax[0], 1e-12 * scale) << int(second);
        EXPECT_NEAR(withFriction.nb.f.az[0], expected.az[0], 1e-12 * scale) << int(second);
        // ... and the two differ, so that the comparison means something.
        EXPECT_GT(std::abs(withFriction.nb.f.ax[0] - other.ax[0]), 1e-6 * scale) << int(second);
        // The friction decelerates the fluid particle relative to the wall.
        if (wall)
        {
            const ParticleSet& P = withFriction.P;
            const double u01 = P.u[0] - P.u[1], w01 = P.w[0] - P.w[1];
            const double dax = withFriction.nb.f.ax[0] - laminarOnly.nb.f.ax[0];
            const double daz = withFriction.nb.f.az[0] - laminarOnly.nb.f.az[0];
            EXPECT_LT(dax * u01 + daz * w01, 0.0);
        }
    }
    // Receding from the wall: the laminar term alone.
    IsolatedPair receding(-0.5, ParticleType::wall), recedingLaminar(-0.5, ParticleType::wall);
    receding.forces(wallFriction);
    recedingLaminar.forces(laminar);
    EXPECT_NEAR(receding.nb.f.ax[0], recedingLaminar.nb.f.ax[0], 1e-12 * std::abs(recedingLaminar.nb.f.ax[0]));
}
