// waveBreaking's criterion (waveBreaking.H): the largest u/c of the fluid particles above
// the crest level inside [xMin, xMax]; the others must not count.

#include <gtest/gtest.h>

#include <cmath>

#include "waveBreaking.H"

using swf::ParticleSet;
using swf::ParticleType;
using swf::WaveBreaking;

namespace {
ParticleSet tank()
{
    ParticleSet P;
    P.dx = 0.01;
    auto add = [&](double x, double z, double u, ParticleType t) { P.u[P.add(x, z, t)] = u; };
    add(0.50, 0.20, 5.0, ParticleType::fluid);   // below the level: not near a crest
    add(2.00, 0.26, 3.0, ParticleType::fluid);   // above, beyond xMax: the run-up on the beach
    add(0.30, 0.27, 9.0, ParticleType::wall);    // not fluid
    add(0.40, 0.26, 0.5, ParticleType::fluid);
    add(0.70, 0.28, 1.2, ParticleType::fluid);   // the fastest that counts
    add(0.90, 0.26, -2.0, ParticleType::fluid);  // fast, but backwards
    return P;
}
} // namespace

TEST(waveBreaking, fastestFluidParticleAboveTheLevelInsideTheRange)
{
    const ParticleSet P = tank();
    const auto c = WaveBreaking::fastestCrestParticle(P, 0.8, 0.0, 1.25, 0.25);
    EXPECT_DOUBLE_EQ(c.uByC, 1.2 / 0.8);
    EXPECT_DOUBLE_EQ(c.x, 0.70);
}

TEST(waveBreaking, theRangeAndTheLevelAreTheDictionarys)
{
    const ParticleSet P = tank();
    // xMax beyond the beach particle: the run-up counts.
    EXPECT_DOUBLE_EQ(WaveBreaking::fastestCrestParticle(P, 1.0, 0.0, 3.0, 0.25).uByC, 3.0);
    // Level below every particle: the fast particle under the crest counts.
    EXPECT_DOUBLE_EQ(WaveBreaking::fastestCrestParticle(P, 1.0, 0.0, 1.25, 0.0).uByC, 5.0);
    // xMin past the fastest: the next one left inside.
    const auto c = WaveBreaking::fastestCrestParticle(P, 1.0, 0.8, 1.25, 0.25);
    EXPECT_DOUBLE_EQ(c.uByC, -2.0);
    EXPECT_DOUBLE_EQ(c.x, 0.90);
}

TEST(waveBreaking, noParticleAboveTheLevelIsNaN)
{
    const ParticleSet P = tank();
    const auto c = WaveBreaking::fastestCrestParticle(P, 1.0, 0.0, 10.0, 1.0);
    EXPECT_TRUE(std::isnan(c.uByC));
    EXPECT_TRUE(std::isnan(c.x));
}
