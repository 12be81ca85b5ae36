// Breaking limits, Ursell number and regime classification (waveLimits.H).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "dispersion.H"
#include "waveLimits.H"

using namespace swf;
using std::numbers::pi;

namespace {
bool anyContains(const std::vector<std::string>& list, const std::string& part)
{
    for (const auto& s : list) if (s.find(part) != std::string::npos) return true;
    return false;
}
}

TEST(WaveLimits, Miche)
{
    EXPECT_NEAR(micheSteepnessLimit(20.0), 0.142, 1e-15);
    EXPECT_NEAR(micheSteepnessLimit(2 * pi), 0.142 * std::tanh(2 * pi), 1e-16);
    EXPECT_NEAR(micheSteepnessLimit(0.01), 0.142 * 0.01, 1e-7);     // shallow: 0.142 kd
    EXPECT_NEAR(micheHeightLimit(2 * pi, 1.0), 0.142 * std::tanh(2 * pi) * 1.0, 1e-15);
}

TEST(WaveLimits, UrsellNumber)
{
    EXPECT_DOUBLE_EQ(ursellNumber(0.1, 20.0, 1.0), 40.0);
    EXPECT_DOUBLE_EQ(ursellNumber(0.1, 1.0, 1.0), 0.1);
}

// The paper's target wave: H = lambda/10, d = lambda. 70 % of Miche, a2/a = 16 %:
// second-order Stokes, not linear.
TEST(WaveLimits, PaperTargetWave)
{
    const WaveRegime r = classifyWave(0.1, 1.0, 1.0);
    EXPECT_TRUE(r.deepWater);
    EXPECT_FALSE(r.shallowWater);
    EXPECT_NEAR(r.micheFraction, 0.1 / (0.142 * std::tanh(2 * pi)), 1e-12);
    EXPECT_NEAR(r.secondHarmonicRatio, pi * 0.1 / 2, 1e-4);   // k a / 2
    EXPECT_FALSE(r.breaking);
    EXPECT_FALSE(r.nearBreaking);
    EXPECT_FALSE(r.linearValid);
    EXPECT_TRUE(r.stokes2Valid);
    EXPECT_EQ(r.theory, "Stokes 2nd order");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("outside linear theory"), std::string::npos) << r.warnings[0];
    EXPECT_NE(r.warnings[0].find("70 % of the Miche limit"), std::string::npos) << r.warnings[0];
}

// The paper's stroke convention doubles H: H/lambda = 0.2 > 0.142, the wave breaks.
TEST(WaveLimits, PaperConventionBreaks)
{
    const WaveRegime r = classifyWave(0.2, 1.0, 1.0);
    EXPECT_TRUE(r.breaking);
    EXPECT_FALSE(r.stokes2Valid);
    EXPECT_EQ(r.theory, "breaking");
    EXPECT_TRUE(anyContains(r.warnings, "the wave breaks"));
}

TEST(WaveLimits, NearBreakingMessage)
{
    const WaveRegime r = classifyWave(0.13, 1.0, 1.0);
    EXPECT_TRUE(r.nearBreaking);
    EXPECT_FALSE(r.breaking);
    EXPECT_FALSE(r.linearValid);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_EQ(r.warnings[0], "steepness H/λ = 0.13 is 92 % of the Miche limit: outside linear theory");
}

TEST(WaveLimits, SmallWaveIsLinear)
{
    const WaveRegime r = classifyWave(0.01, 1.0, 1.0);
    EXPECT_TRUE(r.linearValid);
    EXPECT_TRUE(r.stokes2Valid);
    EXPECT_EQ(r.theory, "linear (Airy)");
    EXPECT_TRUE(r.warnings.empty());
    // Just above the 5 % second-harmonic threshold (deep water: H/lambda = 0.2/(2 pi) ~ 0.032) it is not.
    EXPECT_FALSE(classifyWave(0.034, 1.0, 1.0).linearValid);
    EXPECT_TRUE(classifyWave(0.030, 1.0, 1.0).linearValid);
}

// Long wave in shallow water: U = 0.1 * 20^2 / 1 = 40 > 26 -> cnoidal.
TEST(WaveLimits, LongShallowWaveIsCnoidal)
{
    const WaveRegime r = classifyWave(0.1, 20.0, 1.0);
    EXPECT_DOUBLE_EQ(r.ursell, 40.0);
    EXPECT_FALSE(r.stokes2Valid);
    EXPECT_FALSE(r.linearValid);
    EXPECT_EQ(r.theory, "cnoidal");
    EXPECT_TRUE(anyContains(r.warnings, "Ursell number"));
    // U just below 26 but in shallow water: a2/a = 3U/(32 pi^2) ~ 0.24 < 1/4, still Stokes-2.
    const WaveRegime s = classifyWave(0.06, 20.0, 1.0);   // U = 24
    EXPECT_TRUE(s.stokes2Valid);
}

TEST(WaveLimits, DepthBreaking)
{
    const WaveRegime r = classifyWave(0.8, 50.0, 1.0);
    EXPECT_TRUE(r.breaking);
    EXPECT_TRUE(anyContains(r.warnings, "depth-breaking limit 0.78"));
    EXPECT_TRUE(r.shallowWater);
}
