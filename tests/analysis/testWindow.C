// Analysis window and whole-period trimming (window.H).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dispersion.H"
#include "window.H"

using namespace swf;
using std::numbers::pi;

// By hand: x_g = 2 m, c_g = 0.8 m/s, T = 1 s, ramp 2 s, beach at 10 m, margin 2 periods:
//   t0 = 2 + 2/0.8 + 2 = 6.5 s, t1 = (2*10 - 2)/0.8 = 22.5 s, 16 periods.
TEST(Window, HandComputedExample)
{
    const AnalysisWindow w = analysisWindow(2.0, 0.8, 1.0, 2.0, 10.0, 2.0);
    EXPECT_DOUBLE_EQ(w.t0, 6.5);
    EXPECT_DOUBLE_EQ(w.t1, 22.5);
    EXPECT_DOUBLE_EQ(w.periods, 16.0);
    EXPECT_TRUE(w.valid);
    EXPECT_NE(w.reason.find("22.5"), std::string::npos) << w.reason;
    EXPECT_NE(w.reason.find("reflection"), std::string::npos) << w.reason;
}

TEST(Window, ClippedByEndOfRecord)
{
    const AnalysisWindow w = analysisWindow(2.0, 0.8, 1.0, 2.0, 10.0, 2.0, 15.0);
    EXPECT_DOUBLE_EQ(w.t1, 15.0);
    EXPECT_DOUBLE_EQ(w.periods, 8.5);
    EXPECT_NE(w.reason.find("end of the record"), std::string::npos) << w.reason;
}

TEST(Window, TooShortTankIsInvalid)
{
    // Beach at 3 m: reflection back at (6 - 2)/0.8 = 5 s, before t0 = 6.5 s.
    const AnalysisWindow w = analysisWindow(2.0, 0.8, 1.0, 2.0, 3.0, 2.0);
    EXPECT_DOUBLE_EQ(w.t1, 5.0);
    EXPECT_FALSE(w.valid);
    EXPECT_NE(w.reason.find("too short"), std::string::npos) << w.reason;
}

// The paper's tank for lambda = 1 m (d = lambda, gauge at 2 lambda, beach toe at 5 lambda):
// c_g = 0.62486 m/s, T = 0.80028 s, so the first reflection is back at 8/c_g = 12.80 s.
TEST(Window, PaperTank)
{
    const double lambda = 1.0, d = lambda, k = 2 * pi / lambda;
    const double T = 2 * pi / angularFrequency(k, d);
    const double cg = groupCelerity(k, d);
    EXPECT_NEAR(cg, 0.5 * 1.2495, 2e-4);
    const AnalysisWindow w = analysisWindow(2 * lambda, cg, T, T, 5 * lambda, 2.0);
    EXPECT_NEAR(w.t0, 3 * T + 2 / cg, 1e-12);
    EXPECT_NEAR(w.t1, 8 / cg, 1e-12);
    EXPECT_NEAR(w.t1, 12.80, 0.01);
    EXPECT_TRUE(w.valid);
    EXPECT_NEAR(w.periods, (12.80 - 5.60) / 0.8003, 0.05);
}

TEST(Window, TrimToWholePeriods)
{
    const double dt = 0.01;
    std::vector<double> t(2001);   // 0 .. 20 s
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = dt * double(i);
    // Window [6.5, 22.5] but the record ends at 20 (+dt): 13 whole periods of 1 s.
    IndexRange r = trimToWholePeriods(t, 6.5, 22.5, 1.0);
    EXPECT_EQ(r.begin, 650u);
    EXPECT_EQ(r.periods, 13);
    EXPECT_EQ(r.size(), 1300u);
    // Non-commensurate period: round(n T / dt) samples.
    r = trimToWholePeriods(t, 3.0, 12.0, 0.8003);
    EXPECT_EQ(r.begin, 300u);
    EXPECT_EQ(r.periods, 11);
    EXPECT_EQ(r.size(), static_cast<std::size_t>(std::lround(11 * 0.8003 / dt)));
    // Window shorter than one period.
    r = trimToWholePeriods(t, 5.0, 5.5, 1.0);
    EXPECT_EQ(r.periods, 0);
    EXPECT_EQ(r.size(), 0u);
}
