// Eq. 22 (particleEnergy) on a synthetic linear (Airy) wave field.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "applicationTestTools.H"
#include "particleEnergy.H"
#include "waveAnalysis.H"
#include "stokes.H"

using namespace swf;
using namespace swf::test;

namespace {
constexpr double lambda = 0.25, depth = 0.25, H = 0.025, g = 9.81, rho = 1000;
const double k = 2 * M_PI / lambda;
}

// E over x_g +- lambda/2 against rho g H^2/8. The field is exact linear theory (plus the
// mean rise that keeps the particle volume), so the only error is the lattice: each
// particle stands for a cell of dx^2 at its centre, i.e. the midpoint rule of
// int_0^d cosh(2 k z0) dz0, which is low by (2 k dx)^2/24 = 1.6 % at lambda/dx = 20 and
// 0.41 % at 40 (the same for the kinetic and the potential half). The tolerances are
// those numbers plus a margin, and the sign is checked.
TEST(ParticleEnergy, airyWaveMatchesLinearEnergyAtTheLatticeResolution)
{
    const double E = linearEnergyDensity(H, rho, g);
    for (const auto& [N, expected] : {std::pair<int, double>{20, 0.0164}, {40, 0.0041}})
    {
        const double dx = lambda / N, midpointError = std::pow(2 * k * dx, 2) / 24;
        EXPECT_NEAR(midpointError, expected, 2e-4);
        for (double t : {0.0, 0.05, 0.13, 0.31})
        {
            const ParticleSet P = airyParticles(0.5 * H, k, depth, t, dx, 4 * lambda);
            const ParticleEnergy e = particleEnergy(P, 2 * lambda, lambda, g);
            const double rel = e.total() / E - 1;
            EXPECT_LT(rel, 0) << "N " << N << " t " << t;
            EXPECT_NEAR(rel, -midpointError, 0.25 * midpointError + 1e-3) << "N " << N << " t " << t;
            // Equipartition: kinetic = potential = E/2 for a progressive linear wave.
            EXPECT_NEAR(e.kinetic / (0.5 * E) - 1, -midpointError, 0.25 * midpointError + 1e-3);
            EXPECT_NEAR(e.potential / (0.5 * E) - 1, -midpointError, 0.25 * midpointError + 1e-3);
            EXPECT_EQ(e.count, std::size_t(N) * std::size_t(N));     // lambda wide, d = lambda deep
        }
    }
}

// The reference z0 matters: the same field without the volume-keeping mean rise has no
// potential energy (first-order displacements cancel over a wavelength), so an eq. 22 that
// took z from a fixed level instead of z - z0, or dropped a sign, would fail here or above.
TEST(ParticleEnergy, potentialEnergyIsMeasuredFromTheInitialHeight)
{
    const double dx = lambda / 40;
    const ParticleSet P = airyParticles(0.5 * H, k, depth, 0.07, dx, 4 * lambda, false);
    const ParticleEnergy e = particleEnergy(P, 2 * lambda, lambda, g);
    EXPECT_NEAR(e.potential, 0.0, 1e-3 * linearEnergyDensity(H, rho, g));
    EXPECT_GT(e.kinetic, 0.45 * linearEnergyDensity(H, rho, g));
}

TEST(ParticleEnergy, onlyFluidInsideTheWindowCounts)
{
    ParticleSet P;
    P.dx = 0.01;
    auto add = [&](double x, double z, ParticleType t, double u) {
        const std::size_t i = P.add(x, z, t);
        P.mass[i] = 2.0;
        P.rho[i] = 1000;
        P.u[i] = u;
        P.z0[i] = z - 0.1;
    };
    add(1.0, 0.5, ParticleType::fluid, 1.0);     // inside: 1/2 2 1 + 2 g 0.1
    add(1.49, 0.5, ParticleType::fluid, 1.0);    // inside (|x - xg| = 0.49 <= 0.5)
    add(1.6, 0.5, ParticleType::fluid, 1.0);     // outside
    add(1.0, 0.5, ParticleType::wall, 1.0);      // not fluid
    const ParticleEnergy e = particleEnergy(P, 1.0, 1.0, g);
    EXPECT_EQ(e.count, 2u);
    EXPECT_NEAR(e.kinetic, 2.0, 1e-12);
    EXPECT_NEAR(e.potential, 2 * 2.0 * g * 0.1, 1e-12);
}

// Issue target (no row like -366 %): a column that has settled by 1.5 mm (uniform
// compression, z -> z (1 - 1.5 mm / d)) carries the Airy wave; the gauge over the window
// sees the wave about the settled level, d - 1.5 mm. Eq. 22 with the initial heights z0
// is off by rho g d 0.75 mm = 1.8 J/m^2 (more than twice the wave's 0.77 J/m^2);
// windowEnergy (kinetic from the particles, potential rho g <eta^2>/2 from the gauge)
// gives rho g H^2/8 within the lattice error (the midpoint rule's -0.41 % at lambda/40 on
// the kinetic half, see above), whatever the settling.
TEST(ParticleEnergy, settledColumnWithAWaveGivesTheWaveEnergy)
{
    const double dx = lambda / 40, E = linearEnergyDensity(H, rho, g), T = 2 * M_PI / std::sqrt(g * k * std::tanh(k * depth));
    for (const double settle : {0.0, 0.0015, 0.004})
    {
        std::vector<ParticleEnergy> frames;
        for (int n = 0; n < 8; ++n)   // 4 time folders per period over 2 periods, as the tutorial writes
        {
            ParticleSet P = airyParticles(0.5 * H, k, depth, n * T / 4, dx, 4 * lambda);
            for (std::size_t i = 0; i < P.size(); ++i) P.z[i] -= settle * P.z0[i] / depth;
            frames.push_back(particleEnergy(P, 2 * lambda, lambda, g));
        }
        // The gauge at x = 2 lambda, 50 samples per period over the same 2 periods.
        std::vector<double> eta;
        for (int i = 0; i < 100; ++i)
            eta.push_back(-settle + 0.5 * H * std::cos(k * 2 * lambda - 2 * M_PI * i / 50.0));
        const WindowEnergy w = windowEnergy(frames, eta, rho, g);
        EXPECT_EQ(w.frames, 8u);
        EXPECT_NEAR(w.potentialGauge / (0.5 * E), 1, 1e-9) << settle;
        EXPECT_NEAR(w.total() / E, 1, 0.005) << settle;
        EXPECT_LT(w.total() / E - 1, 0) << settle;   // the lattice's midpoint error, on the kinetic half
        // Eq. 22 as written: right only for the unsettled column.
        const double asWritten = w.totalInitialHeight() / E - 1;
        if (settle == 0) { EXPECT_NEAR(asWritten, -0.0041, 0.002); }
        else { EXPECT_LT(asWritten, -1.0) << settle; }
    }
}
