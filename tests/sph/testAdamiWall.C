// Adami, Hu & Adams (2012) wall extrapolation (adamiWall.H, extrapolateWallPressure) on a
// block of fluid over four rows of wall particles: the wall particles' pressure is the
// fluid's hydrostatic pressure carried down to their depth, with (g - a_w) when the wall
// accelerates, their density comes from the equation of state, and the velocity they
// show the viscous term is the no-slip mirror 2 v_w - <v_f>.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "adamiWall.H"
#include "kernel.H"
#include "sphTestTools.H"

using namespace swf;
using namespace swf::test;

namespace {

constexpr double dx = 0.01, depth = 0.2, rho0 = 1000, g = 9.81;
constexpr int nx = 30, nz = 20, wallRows = 4;

// Whether a wall particle at zw has fluid within the support s (the lowest fluid row is
// at dx/2; the fourth wall row, exactly s from it, is left out either way).
bool reachesFluid(double zw, double s) { return 0.5 * dx - zw < s - 0.25 * dx; }

// Fluid at z in (0, depth), wall rows at z = -(k + 1/2) dx below it, over the same x.
ParticleSet fluidOverWall()
{
    ParticleSet P = latticeBlock(nx, nz, dx);
    for (int k = 0; k < wallRows; ++k)
        for (int i = 0; i < nx; ++i) P.add((i + 0.5) * dx, -(k + 0.5) * dx, ParticleType::wall);
    for (std::size_t i = 0; i < P.size(); ++i) P.rho[i] = rho0;
    return P;
}

struct Extrapolated
{
    ParticleSet P = fluidOverWall();
    Neighbourhood nb;
    WendlandC2Kernel kernel{2 * dx};
    TaitEquationOfState eos{rho0, 20.0};

    // Fluid pressure p(x, z) and density EOS^-1(p) (or rho0), then the extrapolation for
    // a wall acceleration (ax, az).
    template<class Pressure>
    void run(const Pressure& p, bool eosDensity, double ax = 0, double az = 0)
    {
        nb.build(P, kernel.support());
        nb.f.resize(P.size(), true);
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.isFluid(i))
            {
                P.p[i] = p(P.x[i], P.z[i]);
                P.rho[i] = eosDensity ? eos.density(P.p[i]) : rho0;
            }
        extrapolateWallPressure(kernel, nb.nl, P, nb.f, eos, 0.0, -g, [&](std::size_t, double& bx, double& bz) {
            bx = ax;
            bz = az;
        });
    }
};

} // namespace

TEST(AdamiWall, wallPressureIsTheHydrostaticPressureAtItsDepth)
{
    Extrapolated e;
    // The fluid's own hydrostatic state: p = rho0 g (depth - z), rho from the EOS.
    e.run([](double, double z) { return rho0 * g * (depth - z); }, true);
    // p_w = <p_f + rho_f g (z_f - z_w)>_W. With p_f hydrostatic this is rho0 g (depth - z_w)
    // plus <(rho_f - rho0) g (z_f - z_w)>_W: the fluid's compression over the support,
    // at most (rho_f - rho0)max g support = 1.9 Pa here (c0 = 20 m/s), 1e-3 of p_w. Without
    // the g term p_w would be the pressure 1.5-4 dx higher: 150-400 Pa off.
    double drhoMax = 0;
    for (std::size_t i = 0; i < e.P.size(); ++i)
        if (e.P.isFluid(i)) drhoMax = std::max(drhoMax, e.P.rho[i] - rho0);
    const double tol = drhoMax * g * e.kernel.support();
    ASSERT_GT(drhoMax, 0.0);
    std::size_t walls = 0;
    for (std::size_t i = 0; i < e.P.size(); ++i)
    {
        if (e.P.isFluid(i)) continue;
        const double zw = e.P.z[i];
        if (!reachesFluid(zw, e.kernel.support())) continue;
        ++walls;
        EXPECT_NEAR(e.P.p[i], rho0 * g * (depth - zw), tol) << "wall particle at z = " << zw;
        // rho_w from the equation of state.
        EXPECT_NEAR(e.eos.pressure(e.P.rho[i]), e.P.p[i], 1e-9 * e.P.p[i]);
        EXPECT_GT(e.P.rho[i], rho0);
    }
    EXPECT_EQ(walls, std::size_t(3 * nx));   // the rows at 0.5, 1.5 and 2.5 dx below
}

TEST(AdamiWall, incompressibleHydrostaticFluidIsExtrapolatedExactly)
{
    // rho_f = rho0: p_f + rho0 g (z_f - z_w) = rho0 g (depth - z_w) for every neighbour, so
    // any weighted average gives it to round-off, corners included.
    Extrapolated e;
    e.run([](double, double z) { return rho0 * g * (depth - z); }, false);
    for (std::size_t i = 0; i < e.P.size(); ++i)
    {
        if (e.P.isFluid(i) || !reachesFluid(e.P.z[i], e.kernel.support())) continue;
        EXPECT_NEAR(e.P.p[i], rho0 * g * (depth - e.P.z[i]), 1e-10 * rho0 * g * depth) << i;
    }
}

TEST(AdamiWall, wallAccelerationEntersAsGMinusA)
{
    // A wall accelerating with a_w = (1.5, 2) m/s^2 and the fluid accelerating with it:
    // in the wall's frame the fluid is at rest under g - a_w, so
    //   p = rho0 [(g + a_z)(depth - z) - a_x (x - x0)].
    // The extrapolation must give that field at the wall particles. With (g + a_w) the
    // vertical part is off by 2 rho0 a_z (z_f - z_w), 40-140 Pa, and the horizontal by
    // 2 rho0 a_x |x_f - x_w|, up to 120 Pa: far outside 1e-10 of p.
    const double ax = 1.5, az = 2.0, x0 = 0.5 * nx * dx;
    const auto p = [&](double x, double z) { return rho0 * ((g + az) * (depth - z) - ax * (x - x0)); };
    Extrapolated e;
    e.run(p, false, ax, az);
    std::size_t walls = 0;
    for (std::size_t i = 0; i < e.P.size(); ++i)
        if (!e.P.isFluid(i) && reachesFluid(e.P.z[i], e.kernel.support()))
        {
            ++walls;
            EXPECT_NEAR(e.P.p[i], p(e.P.x[i], e.P.z[i]), 1e-10 * rho0 * g * depth) << i;
        }
    EXPECT_GT(walls, 0u);
}

TEST(AdamiWall, ghostVelocityIsTheNoSlipMirror)
{
    Extrapolated e;
    const double uw = 0.3, ww = -0.05, uf = 0.1, wf = 0.02;
    for (std::size_t i = 0; i < e.P.size(); ++i)
    {
        e.P.u[i] = e.P.isFluid(i) ? uf : uw;
        e.P.w[i] = e.P.isFluid(i) ? wf : ww;
    }
    e.run([](double, double z) { return rho0 * g * (depth - z); }, false);
    // Uniform fluid velocity: 2 v_w - v_f exactly; the fluid keeps its own.
    for (std::size_t i = 0; i < e.P.size(); ++i)
    {
        if (e.P.isFluid(i)) continue;
        if (!reachesFluid(e.P.z[i], e.kernel.support())) continue;
        EXPECT_NEAR(e.nb.f.uVisc[i], 2 * uw - uf, 1e-12) << i;
        EXPECT_NEAR(e.nb.f.wVisc[i], 2 * ww - wf, 1e-12) << i;
    }
}

TEST(AdamiWall, ghostVelocityOfAShearFlowIsItsMirrorImage)
{
    // u_f = k z over a fixed wall (z = 0): the ghost velocity is -<u_f>_W, negative, and
    // between -k max z_f and -k min z_f over the particle's support; it mirrors the
    // fluid, so the velocity interpolated across the wall vanishes there (no slip).
    Extrapolated e;
    const double k = 2.0;
    for (std::size_t i = 0; i < e.P.size(); ++i) e.P.u[i] = e.P.isFluid(i) ? k * e.P.z[i] : 0.0;
    e.run([](double, double z) { return rho0 * g * (depth - z); }, false);
    const double s = e.kernel.support();
    for (std::size_t i = 0; i < e.P.size(); ++i)
    {
        if (e.P.isFluid(i) || !reachesFluid(e.P.z[i], s)) continue;
        const double zw = e.P.z[i];
        EXPECT_LE(e.nb.f.uVisc[i], -k * 0.5 * dx * (1 - 1e-12)) << i;   // the lowest fluid row is at dx/2
        EXPECT_GT(e.nb.f.uVisc[i], -k * (zw + s)) << i;            // the highest within the support
        EXPECT_NEAR(e.nb.f.wVisc[i], 0.0, 1e-15);
    }
}
