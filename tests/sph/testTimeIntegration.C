// The time integrators of system/sphSchemes (timeIntegrator.H) on a harmonic oscillator
// a = -omega^2 x, integrated as the solver does: rates at t^n, predict, rates at the
// half-step state, correct, positions.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <omp.h>

#include "particleSet.H"
#include "sphFields.H"
#include "timeIntegrator.H"

using namespace swf;

namespace {

// Amplitude of the oscillator x(0) = 1, v(0) = 0 after `periods` periods at `stepsPerPeriod`.
double amplitudeAfter(const TimeIntegrator& integrator, int periods, int stepsPerPeriod)
{
    omp_set_num_threads(1);     // one particle: no use for threads
    ParticleSet P;
    P.add(1.0, 0.0, ParticleType::fluid);
    P.rho[0] = 1000;
    SphFields f;
    f.resize(1);
    const double omega = 2 * M_PI, dt = 1.0 / stepsPerPeriod;
    IntegrationState s = IntegrationState::of(P, f, true);
    const auto rates = [&] {
        f.ax[0] = -omega * omega * P.x[0];
        f.az[0] = 0;
        f.drhodt[0] = 0;
    };
    for (int n = 0; n < periods * stepsPerPeriod; ++n)
    {
        rates();
        integrator.predict(s, dt);
        rates();
        integrator.correct(s, dt);
        integrator.updatePositions(s, dt);
    }
    // Energy amplitude sqrt(x^2 + (v/omega)^2): the phase does not enter.
    return std::hypot(P.x[0], P.u[0] / omega);
}

} // namespace

TEST(TimeIntegration, symplecticKeepsTheOscillatorAmplitude)
{
    // Issue target: within 0.1 % after 100 periods. Position Verlet keeps a modified
    // energy: the amplitude error stays O((omega dt)^2) and does not grow.
    const double a = amplitudeAfter(Symplectic{}, 100, 200);
    EXPECT_NEAR(a, 1.0, 1e-3);
    EXPECT_NEAR(amplitudeAfter(Symplectic{}, 10, 2564), 1.0, 1e-5);
}

TEST(TimeIntegration, predictorCorrectorLosesAmplitude)
{
    // The paper's drift reads v^(n+1/2): r^(n+1) = r^n + dt v^n + dt^2/2 a^(n+1/2) + dt^3/4 a^n ...
    // is not the Verlet position, and the amplitude decays a little every period
    // (1.9 % over 10 periods at 2,564 steps per period was measured in the tank's terms;
    // here at 200 steps per period it is far larger). The test pins the difference the
    // choice makes, so that the two schemes cannot silently become one.
    const double pc = amplitudeAfter(PredictorCorrector{}, 10, 200);
    const double sy = amplitudeAfter(Symplectic{}, 10, 200);
    EXPECT_LT(pc, 0.99);
    EXPECT_GT(sy, 0.999);
}

TEST(TimeIntegration, boundaryParticlesKeepTheirPositionAndMayIntegrateDensity)
{
    for (const bool boundaryDensity : {true, false})
    {
        ParticleSet P;
        P.add(0.5, 0.25, ParticleType::wall);
        P.rho[0] = 1000;
        P.u[0] = 1;     // a body's velocity: set by its motion, not integrated
        SphFields f;
        f.resize(1);
        f.ax[0] = 3;
        f.drhodt[0] = 10;
        IntegrationState s = IntegrationState::of(P, f, boundaryDensity);
        const Symplectic integrator;
        integrator.predict(s, 0.1);
        integrator.correct(s, 0.1);
        integrator.updatePositions(s, 0.1);
        EXPECT_DOUBLE_EQ(P.x[0], 0.5);
        EXPECT_DOUBLE_EQ(P.u[0], 1.0);
        EXPECT_DOUBLE_EQ(P.rho[0], boundaryDensity ? 1001.0 : 1000.0);
    }
}
