// bodyGap's measurement (bodyGap.H) on hand-made particle sets whose gap is known: a
// two-layer body face on x = 0 and a block of water against it.

#include <gtest/gtest.h>

#include <cmath>

#include "bodyGap.H"

using swf::BodyGapSampler;
using swf::ParticleSet;
using swf::ParticleType;

namespace {

constexpr double dx = 0.01, level = 0.2, width = 3 * dx;

// Body particle centres at x = -dx/2, -3dx/2 (face on x = 0) for 0 < z < 0.3; water
// 0 < x < 10 dx, 0 < z < level, on the lattice.
ParticleSet tank()
{
    ParticleSet P;
    P.dx = dx;
    P.bodyNames = {"flap"};
    for (int l = 0; l < 2; ++l)
        for (int r = 0; r < 30; ++r) P.add(-(l + 0.5) * dx, (r + 0.5) * dx, ParticleType::body, 0);
    for (int c = 0; c < 10; ++c)
        for (int r = 0; r < 20; ++r) P.add((c + 0.5) * dx, (r + 0.5) * dx, ParticleType::fluid);
    return P;
}

BodyGapSampler sampler(const ParticleSet& P) { return BodyGapSampler(P, 0, level, width, 6, 10 * dx); }

} // namespace

TEST(bodyGap, waterAtRestAgainstTheFaceHasNoGap)
{
    const ParticleSet P = tank();
    const auto s = sampler(P).sample(P);
    ASSERT_EQ(s.gap.size(), 6u);
    for (int k = 0; k < 6; ++k)
    {
        EXPECT_NEAR(s.gap[k], 0.0, 1e-12) << "band " << k;
        EXPECT_NEAR(s.excursion[k], 0.0, 1e-15) << "band " << k;
    }
}

TEST(bodyGap, theTopThreeRowsLeavingTheFaceOpenTheTopBandOnly)
{
    ParticleSet P = tank();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i) && P.z[i] > level - width) P.x[i] += 0.4 * dx;
    const auto s = sampler(P).sample(P);
    EXPECT_NEAR(s.gap[0], 0.4 * dx, 1e-12);
    for (int k = 1; k < 6; ++k) EXPECT_NEAR(s.gap[k], 0.0, 1e-12) << "band " << k;
}

TEST(bodyGap, theNearestParticleOfTheBandCounts)
{
    // Band 1's rows pulled away by 1 dx except one particle, 0.25 dx away.
    ParticleSet P = tank();
    bool first = true;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i) && P.z[i] < level - width && P.z[i] > level - 2 * width)
        {
            P.x[i] += first && P.x[i] < dx ? 0.25 * dx : 1.0 * dx;
            if (P.x[i] < 2 * dx) first = false;
        }
    const auto s = sampler(P).sample(P);
    EXPECT_NEAR(s.gap[1], 0.25 * dx, 1e-12);
    EXPECT_NEAR(s.gap[0], 0.0, 1e-12);
    EXPECT_NEAR(s.gap[2], 0.0, 1e-12);
}

TEST(bodyGap, theDistanceIsToTheFaceNotToTheNearestBodyParticle)
{
    // The body turned by 3 degrees about (0, 0), one fluid particle 1.3 dx from the face
    // line, half-way between two face particles: gap 0.3 dx (the nearest body particle is
    // farther, sqrt(1.3^2 + 0.5^2) dx).
    ParticleSet P;
    P.dx = dx;
    P.bodyNames = {"flap"};
    const double th = 3 * M_PI / 180, c = std::cos(th), s = std::sin(th);
    for (int l = 0; l < 2; ++l)
        for (int r = 0; r < 30; ++r)
        {
            const double x0 = -(l + 0.5) * dx, z0 = (r + 0.5) * dx;
            const std::size_t i = P.add(c * x0 + s * z0, -s * x0 + c * z0, ParticleType::body, 0);
            P.x0[i] = x0;
            P.z0[i] = z0;
        }
    // In the body's frame the particle is at (1.3 dx - dx/2, 10 dx): 1.3 dx from the face centres' line.
    const double xf = 0.8 * dx, zf = 10 * dx;
    P.add(c * xf + s * zf, -s * xf + c * zf, ParticleType::fluid);
    const auto g = BodyGapSampler(P, 0, level, width, 6, 10 * dx).sample(P);
    const int band = int(std::floor((level - (-s * xf + c * zf)) / width));
    ASSERT_EQ(band, 3);
    EXPECT_NEAR(g.gap[3], 0.3 * dx, 1e-12);
    // Bands with no fluid are NaN.
    for (int k : {0, 1, 2, 4, 5}) EXPECT_TRUE(std::isnan(g.gap[k])) << "band " << k;
    // The face turned about its foot: its excursion x - x0 grows with height.
    // Band 0 holds the face resting in [level - w, level), not the dry flap above.
    for (int k = 0; k < 6; ++k)
    {
        double sum = 0;
        int n = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
            if (P.bodyId[i] == 0 && P.z0[i] < level - k * width && P.z0[i] >= level - (k + 1) * width)
            {
                sum += (c - 1) * P.x0[i] + s * P.z0[i];
                ++n;
            }
        ASSERT_EQ(n, 6);
        EXPECT_NEAR(g.excursion[k], sum / n, 1e-15) << "band " << k;
    }
    EXPECT_GT(g.excursion[0], g.excursion[5]);
}

TEST(bodyGap, aFaceMovedIntoTheWaterGivesItsExcursionAndANegativeGap)
{
    ParticleSet P = tank();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.type[i] == std::uint8_t(ParticleType::body)) P.x[i] += 0.25 * dx;
    const auto s = sampler(P).sample(P);
    for (int k = 0; k < 6; ++k)
    {
        EXPECT_NEAR(s.excursion[k], 0.25 * dx, 1e-12) << "band " << k;
        EXPECT_NEAR(s.gap[k], -0.25 * dx, 1e-12) << "band " << k;
    }
}

TEST(bodyGap, runUpAboveTheLevelIsInTheTopBandAndFarWaterIsNotSeen)
{
    ParticleSet P = tank();
    // A particle of run-up on the face, 0.1 dx off it and 2 dx above the level.
    P.add(0.6 * dx, level + 2 * dx, ParticleType::fluid);
    // The top band's water 20 dx away, beyond searchDistance (10 dx).
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i) && P.z[i] > level - width && P.z[i] < level) P.x[i] += 20 * dx;
    auto s = sampler(P).sample(P);
    EXPECT_NEAR(s.gap[0], 0.1 * dx, 1e-12);
    P.x.back() += 30 * dx;
    s = sampler(P).sample(P);
    EXPECT_TRUE(std::isnan(s.gap[0]));
    EXPECT_NEAR(s.gap[1], 0.0, 1e-12);
}

TEST(bodyGap, particlesReorderedGiveTheSameSample)
{
    ParticleSet P = tank();
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P.isFluid(i) && P.z[i] > level - width) P.x[i] += 0.4 * dx;
    const BodyGapSampler S = sampler(P);
    const auto a = S.sample(P);
    std::vector<std::uint32_t> order(P.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = std::uint32_t(order.size() - 1 - k);
    P.reorder(order);
    const auto b = S.sample(P);
    EXPECT_EQ(a.gap, b.gap);
    EXPECT_EQ(a.excursion, b.excursion);
}
