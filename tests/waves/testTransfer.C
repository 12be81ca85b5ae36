// Wavemaker transfer functions and the flap angle (wavemakerTransfer.H, physics.md eq. 20).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dispersion.H"
#include "wavemakerTransfer.H"

using namespace swf;
using std::numbers::pi;

namespace {
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }
double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// physics.md eq. 20 as printed; only safe for moderate kd.
double flapTextbook(double kd, double q)
{
    const double m = kd * (1 - q);
    return 4 * std::sinh(kd) * (m * std::sinh(kd) - std::cosh(kd) + std::cosh(q * kd))
         / (m * (std::sinh(2 * kd) + 2 * kd));
}
double pistonTextbook(double kd) { return 2 * (std::cosh(2 * kd) - 1) / (std::sinh(2 * kd) + 2 * kd); }
}

TEST(Transfer, BottomHingedFlapAtKdTwoPi)
{
    EXPECT_NEAR(flapTransferFunction(2 * pi), 1.68272, 1e-5);
}

// physics.md eq. 20: l/d = 0.1 -> 1.648, 0.25 -> 1.579, 0.5 -> 1.391 at kd = 2 pi.
TEST(Transfer, HingedFlapAtKdTwoPi)
{
    EXPECT_NEAR(flapTransferFunction(2 * pi, 0.10), 1.648, 5e-4);
    EXPECT_NEAR(flapTransferFunction(2 * pi, 0.25), 1.579, 5e-4);
    EXPECT_NEAR(flapTransferFunction(2 * pi, 0.50), 1.391, 5e-4);
    // A higher hinge moves less water per stroke: H/S decreases with l.
    EXPECT_GT(flapTransferFunction(2 * pi, 0.1), flapTransferFunction(2 * pi, 0.25));
}

// The overflow-free form equals the printed formula wherever the latter is accurate.
TEST(Transfer, StableFormMatchesPrintedFormula)
{
    for (double q : {0.0, 0.1, 0.25, 0.5, 0.9}) {
        for (double kd : {0.05, 0.2, 0.7, 1.5, 2 * pi, 12.0, 25.0}) {
            EXPECT_LT(rel(flapTransferFunction(kd, q), flapTextbook(kd, q)), 1e-11) << kd << " " << q;
        }
    }
    for (double kd : {0.05, 0.5, 1.0, 2 * pi, 20.0})
        EXPECT_LT(rel(pistonTransferFunction(kd), pistonTextbook(kd)), 1e-12) << kd;
}

TEST(Transfer, DeepWaterLimits)
{
    // Piston -> 2, flap -> 2 (1 - 1/kd); the printed sinh/cosh forms would overflow at kd = 1000.
    EXPECT_NEAR(pistonTransferFunction(20.0), 2.0, 1e-14);
    EXPECT_EQ(pistonTransferFunction(1e3), 2.0);
    for (double kd : {30.0, 100.0, 1e3, 1e5}) {
        EXPECT_LT(rel(flapTransferFunction(kd), 2 * (1 - 1 / kd)), 1e-12) << kd;
        // A raised hinge approaches its limit like e^{-k(d-l)}.
        EXPECT_LT(rel(flapTransferFunction(kd, 0.5), flapTransferDeepWater(kd, 0.5)),
                  std::exp(-0.5 * kd) + 1e-14) << kd;
    }
    EXPECT_NEAR(flapTransferDeepWater(30.0), 2 * (1 - 1 / 30.0), 1e-15);
    // At kd = 2 pi the limit is within 0.1 % (e^{-2 pi} terms).
    EXPECT_LT(rel(flapTransferDeepWater(2 * pi), flapTransferFunction(2 * pi)), 1e-3);
}

// Shallow water: piston H/S -> kd, flap H/S -> kd (1 - l/d) / 2 (no cancellation at kd = 1e-6).
TEST(Transfer, ShallowWaterLimits)
{
    for (double kd : {1e-3, 1e-6}) {
        EXPECT_LT(rel(pistonTransferFunction(kd), kd), 1e-6) << kd;
        EXPECT_LT(rel(flapTransferFunction(kd), kd / 2), 1e-6) << kd;
        EXPECT_LT(rel(flapTransferFunction(kd, 0.5), kd * 0.5 / 2), 1e-6) << kd;
    }
}

// physics.md eq. 20: H = lambda/10, d = lambda -> S = 0.05943 lambda; theta0 = 1.70 deg
// (linear theory, s = S/2) or 3.40 deg (paper, s = S), the same for every lambda.
TEST(Transfer, FlapAngleOfThePaperCases)
{
    const double strokes[] = {0.01486, 0.02971, 0.04457, 0.05943};
    int i = 0;
    for (double lambda : {0.25, 0.5, 0.75, 1.0}) {
        const double k = 2 * pi / lambda, d = lambda, H = lambda / 10;
        const FlapAmplitude lin = flapAmplitude(H, k, d, 0.0, StrokeConvention::linearTheory);
        const FlapAmplitude pap = flapAmplitude(H, k, d, 0.0, StrokeConvention::paper);
        EXPECT_NEAR(lin.transfer, 1.68272, 1e-5);
        EXPECT_NEAR(lin.stroke, strokes[i], 1e-5) << lambda;
        EXPECT_NEAR(lin.surfaceExcursion, strokes[i] / 2, 1e-5) << lambda;
        EXPECT_DOUBLE_EQ(pap.surfaceExcursion, lin.stroke);
        EXPECT_NEAR(degrees(lin.theta0), 1.70, 0.005) << lambda;
        EXPECT_NEAR(degrees(pap.theta0), 3.40, 0.005) << lambda;
        ++i;
    }
}

// Hinge above the bottom: the lever arm is d - l, and H/S is that of the hinged formula.
TEST(Transfer, FlapAngleWithRaisedHinge)
{
    const double d = 1.0, k = 2 * pi, l = 0.25, H = 0.05;
    const FlapAmplitude f = flapAmplitude(H, k, d, l, StrokeConvention::linearTheory);
    EXPECT_DOUBLE_EQ(f.transfer, flapTransferFunction(2 * pi, 0.25));
    EXPECT_NEAR(std::tan(f.theta0), f.surfaceExcursion / (d - l), 1e-15);
    EXPECT_NEAR(f.surfaceExcursion, 0.5 * H / 1.5794118, 1e-7);
}

TEST(Transfer, RejectsInvalidInput)
{
    EXPECT_THROW(flapTransferFunction(0.0), std::invalid_argument);
    EXPECT_THROW(flapTransferFunction(1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(flapTransferFunction(1.0, -0.1), std::invalid_argument);
    EXPECT_THROW(pistonTransferFunction(-1.0), std::invalid_argument);
    EXPECT_THROW(flapAmplitude(0.1, 1.0, 1.0, 1.0, StrokeConvention::paper), std::invalid_argument);
}
