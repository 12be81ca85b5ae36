// Goda & Suzuki two-gauge reflection analysis (reflection.H).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "dispersion.H"
#include "reflection.H"

using namespace swf;

namespace {
constexpr double PI = std::numbers::pi;

// eta(x, t) = aI cos(wt - kx) + aR cos(wt + kx + phiR), sampled at x over `periods`.
std::vector<double> gauge(double x, double aI, double aR, double phiR, double k, double f, double dt, double periods)
{
    std::vector<double> eta(static_cast<std::size_t>(periods / (f * dt)));
    for (std::size_t i = 0; i < eta.size(); ++i) {
        const double wt = 2 * PI * f * double(i) * dt;
        eta[i] = aI * std::cos(wt - k * x) + aR * std::cos(wt + k * x + phiR);
    }
    return eta;
}
}

TEST(Reflection, SyntheticIncidentAndReflected)
{
    const double T = 1.2, d = 0.8, f = 1 / T;
    const double k = waveNumberFromPeriod(T, d);
    const double lambda = 2 * PI / k;
    const double x1 = 2.0, spacing = 0.25 * lambda, dt = T / 50, phiR = 0.7;
    const auto e1 = gauge(x1, 1.0, 0.3, phiR, k, f, dt, 20.3);
    const auto e2 = gauge(x1 + spacing, 1.0, 0.3, phiR, k, f, dt, 20.3);
    const ReflectionAnalysis r = separateIncidentReflected(e1, e2, dt, k, spacing, f);
    EXPECT_NEAR(r.reflectionCoefficient, 0.3, 0.01 * 0.3);
    EXPECT_NEAR(r.incidentAmplitude, 1.0, 0.01);
    EXPECT_NEAR(r.reflectedAmplitude, 0.3, 0.01 * 0.3);
    EXPECT_NEAR(r.spacingOverWavelength, 0.25, 1e-12);
    EXPECT_FALSE(r.nearSingular);
    EXPECT_FALSE(r.outsideGodaRange);
    EXPECT_TRUE(r.warning.empty());
    // Phases at gauge 1: incident -k x1, reflected k x1 + phiR.
    EXPECT_NEAR(std::remainder(std::arg(r.incident) + k * x1, 2 * PI), 0.0, 1e-3);
    EXPECT_NEAR(std::remainder(std::arg(r.reflected) - (k * x1 + phiR), 2 * PI), 0.0, 1e-3);
}

TEST(Reflection, PureIncident)
{
    const double T = 0.8003, d = 1.0, f = 1 / T;
    const double k = waveNumberFromPeriod(T, d);
    const double spacing = 0.3 * 2 * PI / k, dt = T / 40;
    const auto e1 = gauge(1.0, 0.05, 0.0, 0.0, k, f, dt, 15.5);
    const auto e2 = gauge(1.0 + spacing, 0.05, 0.0, 0.0, k, f, dt, 15.5);
    const ReflectionAnalysis r = separateIncidentReflected(e1, e2, dt, k, spacing, f);
    EXPECT_LT(r.reflectionCoefficient, 0.01);
    EXPECT_NEAR(r.incidentAmplitude, 0.05, 0.0005);
}

// Pure algebra from complex amplitudes: exact.
TEST(Reflection, FromComplexAmplitudesExact)
{
    const std::complex<double> I = std::polar(0.8, 0.2), R = std::polar(0.2, -1.3);
    const double k = 3.0, dl = 0.4;
    const std::complex<double> z1 = I + R;
    const std::complex<double> z2 = I * std::polar(1.0, -k * dl) + R * std::polar(1.0, k * dl);
    const ReflectionAnalysis r = separateIncidentReflected(z1, z2, k, dl);
    EXPECT_NEAR(std::abs(r.incident - I), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(r.reflected - R), 0.0, 1e-14);
    EXPECT_NEAR(r.reflectionCoefficient, 0.25, 1e-14);
}

// Spacing close to lambda/2: flagged, with a warning.
TEST(Reflection, NearSingularSpacingIsFlagged)
{
    const double k = 2 * PI;   // lambda = 1
    const ReflectionAnalysis r = separateIncidentReflected({1.0, 0.0}, {0.0, 1.0}, k, 0.52);
    EXPECT_TRUE(r.nearSingular);
    EXPECT_TRUE(r.outsideGodaRange);
    EXPECT_NE(r.warning.find("λ/2"), std::string::npos) << r.warning;
    const ReflectionAnalysis s = separateIncidentReflected({1.0, 0.0}, {0.0, 1.0}, k, 0.03);
    EXPECT_TRUE(s.nearSingular);
    const ReflectionAnalysis ok = separateIncidentReflected({1.0, 0.0}, {0.0, 1.0}, k, 0.2);
    EXPECT_FALSE(ok.nearSingular);
    EXPECT_TRUE(ok.warning.empty());
    // 0.7 lambda: away from a multiple of lambda/2, but outside Goda's range.
    const ReflectionAnalysis far = separateIncidentReflected({1.0, 0.0}, {0.0, 1.0}, k, 0.7);
    EXPECT_FALSE(far.nearSingular);
    EXPECT_TRUE(far.outsideGodaRange);
    EXPECT_THROW(separateIncidentReflected({1.0, 0.0}, {0.0, 1.0}, k, 0.0), std::invalid_argument);
}
