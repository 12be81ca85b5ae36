// The damping zone stage (src/sph/dampingZone.H; Altomare et al. 2017): the factor
// f = 1 - dt beta s^4 over the zone, fluid only, and its dictionary and registry entry.

#include <gtest/gtest.h>

#include <cmath>

#include "stages/dampingZone.H"

using namespace swf;

namespace {

DampingZoneParameters zone(double start, double end, double beta)
{
    DampingZoneParameters z;
    z.start = start;
    z.end = end;
    z.beta = beta;
    return z;
}

} // namespace

TEST(DampingZone, factorRisesAsTheFourthPowerFromStartToEnd)
{
    const auto z = zone(2.0, 3.0, 10.0);
    const double dt = 1e-3;
    EXPECT_EQ(z.factor(1.0, dt), 1.0);
    EXPECT_EQ(z.factor(2.0, dt), 1.0);    // no jump where the zone begins
    EXPECT_NEAR(z.factor(2.5, dt), 1 - dt * 10 / 16, 1e-15);
    EXPECT_NEAR(z.factor(2.75, dt), 1 - dt * 10 * std::pow(0.75, 4), 1e-15);
    EXPECT_NEAR(z.factor(3.0, dt), 1 - dt * 10, 1e-15);
    EXPECT_NEAR(z.factor(4.0, dt), 1 - dt * 10, 1e-15);    // the full rate beyond the end
    double previous = 1;
    for (double x = 2.0; x <= 3.0; x += 0.01)
    {
        EXPECT_LE(z.factor(x, dt), previous) << x;
        previous = z.factor(x, dt);
    }
    // Never a reversal of the velocity, however large dt beta.
    EXPECT_EQ(z.factor(3.0, 1.0), 0.0);
    // A zone at the left end: end < start damps towards -x.
    const auto left = zone(1.0, 0.0, 10.0);
    EXPECT_EQ(left.factor(1.5, dt), 1.0);
    EXPECT_NEAR(left.factor(0.5, dt), 1 - dt * 10 / 16, 1e-15);
}

// Over many steps the velocity at s decays as exp(-beta s^4 t), the relaxation the zone
// is meant to be: at the end of the zone, e^-10 after 1 s with beta = 10 (dt = 1e-5: the
// product (1 - dt beta)^n is within n (dt beta)^2 / 2 = 5e-4 relative of the exponential).
TEST(DampingZone, velocityRelaxesAtTheRateOfItsPosition)
{
    ParticleSet P;
    P.dx = 0.01;
    for (double x : {1.5, 2.5, 2.75, 3.0, 3.5}) P.add(x, 0.1, ParticleType::fluid);
    P.add(3.0, 0.0, ParticleType::wall);
    P.add(3.0, 0.2, ParticleType::body, 0);
    P.bodyNames = {"paddle"};
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        P.u[i] = 0.3;
        P.w[i] = -0.2;
    }
    const auto z = zone(2.0, 3.0, 10.0);
    const double dt = 1e-5;
    for (int n = 0; n < 100000; ++n) z.apply(P, dt);
    const double s[] = {0, 0.5, 0.75, 1, 1};
    for (int i = 0; i < 5; ++i)
    {
        const double expected = std::exp(-10 * std::pow(s[i], 4) * 1.0);
        EXPECT_NEAR(P.u[i] / 0.3, expected, 1e-3 * expected) << P.x[i];
        EXPECT_NEAR(P.w[i] / -0.2, expected, 1e-3 * expected) << P.x[i];
    }
    EXPECT_EQ(P.u[0], 0.3);    // before the zone: untouched, to the bit
    // Walls and bodies keep their prescribed velocity.
    EXPECT_EQ(P.u[5], 0.3);
    EXPECT_EQ(P.u[6], 0.3);
}

TEST(DampingZone, dictionaryAndRegistry)
{
    EXPECT_TRUE(stageRegistry().has("dampingZone"));
    const Dictionary d = Dictionary::parse("type dampingZone;\nstart 2.5;\nend 3.5;\n", "constant/sphModels");
    const auto z = DampingZoneParameters::read(d);
    EXPECT_EQ(z.start, 2.5);
    EXPECT_EQ(z.end, 3.5);
    EXPECT_EQ(z.beta, 40.0);
    const DampingZone stage("absorber", z);
    EXPECT_EQ(stage.hook(), StageHook::afterCorrector);
    EXPECT_NE(stage.describe().find("2.5"), std::string::npos);

    const auto errorOf = [](const std::string& text) -> std::string {
        try
        {
            DampingZoneParameters::read(Dictionary::parse(text, "constant/sphModels"));
        }
        catch (const FatalError& e)
        {
            return e.what();
        }
        return "";
    };
    const std::string same = errorOf("type dampingZone;\nstart 2.5;\nend 2.5;\n");
    EXPECT_NE(same.find("constant/sphModels:3"), std::string::npos) << same;
    EXPECT_NE(same.find("'end'"), std::string::npos) << same;
    EXPECT_NE(errorOf("type dampingZone;\nstart 2.5;\nend 3;\nbeta -1;\n").find("constant/sphModels:4"), std::string::npos);
    EXPECT_NE(errorOf("type dampingZone;\nstart 2.5;\nend 3;\nbetta 5;\n").find("did you mean 'beta'"), std::string::npos);
}
