// Flap wavemaker kinematics (flapWavemaker.H, physics.md eqs. 20-21): theta0 from the
// transfer function and the stroke convention, and a rigid rotation about the hinge
// whose velocity and acceleration are the time derivatives of its positions.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "flapWavemaker.H"

using namespace swf;

namespace {

const double lambda = 0.25, dx = lambda / 100, g = 9.81;

// The paper's flap: 4 layers of body particles behind x = 0, up to 1.3 lambda, and a
// few fluid particles that move() must leave alone.
ParticleSet flapParticles()
{
    ParticleSet P;
    P.dx = dx;
    P.bodyNames = {"flap"};
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 130; ++j) P.add(-(k + 0.5) * dx, (j + 0.5) * dx, ParticleType::body, 0);
    for (int j = 0; j < 5; ++j) P.add(0.5 * dx, (j + 0.5) * dx, ParticleType::fluid);
    return P;
}

std::string waveProperties(const std::string& convention, const std::string& ramp,
                           const std::string& hinge = "(0 0 0)")
{
    std::ostringstream os;
    os << "type flap;\nbody flap;\nhinge " << hinge << ";\nwaterDepth " << lambda << ";\nwaveHeight " << lambda / 10
       << ";\nwaveLength " << lambda << ";\nstrokeConvention " << convention << ";\nramp " << ramp << "\n";
    return os.str();
}

struct Flap
{
    ParticleSet P = flapParticles();
    Dictionary dict;
    FlapWavemaker flap;
    Flap(const std::string& convention = "linearTheory", const std::string& ramp = "{ type tanh; duration 2; }",
         const std::string& hinge = "(0 0 0)")
        : dict(Dictionary::parse(waveProperties(convention, ramp, hinge), "constant/waveProperties")),
          flap(P, dict, g)
    {
    }
};

double deg(double rad) { return rad * 180 / M_PI; }

} // namespace

TEST(FlapWavemaker, theta0OfBothConventions)
{
    // physics.md eq. 20: H = lambda/10, d = lambda (kd = 2 pi), H/S = 1.68272:
    // linear theory s = S/2 gives 1.70 deg, the paper's s = S gives 3.40 deg.
    const Flap linear("linearTheory"), paper("paper");
    // 0.005 deg: physics.md states two decimals.
    EXPECT_NEAR(deg(linear.flap.theta0()), 1.70, 0.005);
    EXPECT_NEAR(deg(paper.flap.theta0()), 3.40, 0.005);
    // More sharply, from physics.md's 6-digit H/S (3e-6 relative; 1e-5 allows for it).
    const double S = (lambda / 10) / 1.68272;
    EXPECT_NEAR(linear.flap.theta0(), std::atan(S / 2 / lambda), 1e-5 * linear.flap.theta0());
    EXPECT_NEAR(paper.flap.theta0(), std::atan(S / lambda), 1e-5 * paper.flap.theta0());
    // The period from the dispersion relation (physics.md §2: 0.4002 s, 4 digits).
    EXPECT_NEAR(linear.flap.period(), 0.4002, 5e-5);
}

TEST(FlapWavemaker, velocityAndAccelerationAreTimeDerivatives)
{
    const std::string ramps[] = {"{ type tanh; duration 2; }", "{ type cosine; duration 1.5; }", "{ type none; }"};
    const std::string hinges[] = {"(0 0 0)", "(0.05 0 0.02)"};
    for (const auto& ramp : ramps)
        for (const auto& hinge : hinges)
        {
            const Flap F("paper", ramp, hinge);
            const double T = F.flap.period(), omega = 2 * M_PI / T, th0 = F.flap.theta0();
            const double d = 1e-5 * T;
            for (double tOverT : {0.013, 0.27, 0.61, 1.13, 1.77, 2.4, 4.05})
            {
                const double t = tOverT * T;
                for (std::size_t i = 0; i < F.P.size(); i += 37)
                {
                    const double x0 = F.P.x0[i], z0 = F.P.z0[i];
                    const auto k = F.flap.kinematics(x0, z0, t);
                    const auto kp = F.flap.kinematics(x0, z0, t + d), km = F.flap.kinematics(x0, z0, t - d);
                    // Scales: the rotation's speed and acceleration at this radius (the ramp's
                    // own rates, 3/(2T) and pi/(1.5T), are below omega).
                    const double r = std::hypot(x0, z0) + 0.1;
                    const double vScale = th0 * omega * r, aScale = th0 * omega * omega * r;
                    // Central differences with d = 1e-5 T: truncation (omega d)^2 / 6 ~ 7e-10 and
                    // round-off eps r / d ~ 1e-11 relative to the scales; 1e-6 (the brief's)
                    // is far above both and far below any missing term (the ramp's derivative
                    // term alone is ~1e-1 of the scale during the ramp).
                    EXPECT_NEAR(k.u, (kp.x - km.x) / (2 * d), 1e-6 * vScale) << ramp << hinge << " t/T " << tOverT;
                    EXPECT_NEAR(k.w, (kp.z - km.z) / (2 * d), 1e-6 * vScale) << ramp << hinge << " t/T " << tOverT;
                    EXPECT_NEAR(k.ax, (kp.u - km.u) / (2 * d), 1e-6 * aScale) << ramp << hinge << " t/T " << tOverT;
                    EXPECT_NEAR(k.az, (kp.w - km.w) / (2 * d), 1e-6 * aScale) << ramp << hinge << " t/T " << tOverT;
                }
            }
        }
}

TEST(FlapWavemaker, startsAtTheInitialPositions)
{
    for (const std::string hinge : {"(0 0 0)", "(0.05 0 0.02)"})
    {
        const Flap F("paper", "{ type tanh; duration 2; }", hinge);
        for (std::size_t i = 0; i < F.P.size(); ++i)
        {
            const auto k = F.flap.kinematics(F.P.x0[i], F.P.z0[i], 0.0);
            // theta(0) = 0: only the rounding of (x0 - hinge) + hinge, 1e-16 m.
            EXPECT_NEAR(k.x, F.P.x0[i], 1e-15);
            EXPECT_NEAR(k.z, F.P.z0[i], 1e-15);
            // The ramp starts from rest: dtheta/dt(0) = theta0 (R'(0) sin 0 + R(0) omega cos 0)
            // = 0 since R(0) = 0 (without a ramp the flap would start at theta0 omega).
            EXPECT_NEAR(k.u, 0.0, 1e-15);
            EXPECT_NEAR(k.w, 0.0, 1e-15);
        }
    }
}

TEST(FlapWavemaker, rigidRotationAboutTheHinge)
{
    const double hx = 0.05, hz = 0.02;
    const Flap F("paper", "{ type cosine; duration 1; }", "(0.05 0 0.02)");
    const double T = F.flap.period();
    double largestAngle = 0;
    for (int n = 0; n <= 400; ++n)
    {
        const double t = 4.0 * T * n / 400;
        const double th = F.flap.angle(t);
        if (t > 2 * T) largestAngle = std::max(largestAngle, std::abs(th));
        for (std::size_t i = 0; i < F.P.size(); i += 13)
        {
            const double rx = F.P.x0[i] - hx, rz = F.P.z0[i] - hz;
            const auto k = F.flap.kinematics(F.P.x0[i], F.P.z0[i], t);
            // The distance to the hinge is kept: a few roundings, 1e-12 relative.
            const double r2 = rx * rx + rz * rz;
            EXPECT_NEAR((k.x - hx) * (k.x - hx) + (k.z - hz) * (k.z - hz), r2, 1e-12 * r2);
            // Turned by angle(t), top towards +x for theta > 0 (physics.md eq. 21:
            // x = x0 + z0 tan theta): relative position = R(-theta) (rx, rz). 1e-12 relative.
            const double c = std::cos(th), s = std::sin(th), r = std::sqrt(r2);
            EXPECT_NEAR(k.x - hx, rx * c + rz * s, 1e-12 * r);
            EXPECT_NEAR(k.z - hz, -rx * s + rz * c, 1e-12 * r);
            // The velocity is perpendicular to the radius (rotation, no stretching).
            EXPECT_NEAR(k.u * (k.x - hx) + k.w * (k.z - hz), 0.0, 1e-12 * r * r * F.flap.theta0() * 20);
        }
    }
    // After the ramp the angle reaches theta0 (sampled 100 times a period: within
    // 1 - cos(pi/100) = 5e-4 of the peak).
    EXPECT_NEAR(largestAngle, F.flap.theta0(), 1e-3 * F.flap.theta0());
}

TEST(FlapWavemaker, moveSetsTheBodyOnly)
{
    Flap F("paper");
    const double t = 1.3 * F.flap.period();
    ParticleSet P = F.P;
    F.flap.move(P, t);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.type[i] == std::uint8_t(ParticleType::body))
        {
            const auto k = F.flap.kinematics(P.x0[i], P.z0[i], t);
            EXPECT_EQ(P.x[i], k.x);
            EXPECT_EQ(P.z[i], k.z);
            EXPECT_EQ(P.u[i], k.u);
            EXPECT_EQ(P.w[i], k.w);
        }
        else
        {
            EXPECT_EQ(P.x[i], F.P.x[i]);
            EXPECT_EQ(P.u[i], 0.0);
        }
    }
}

TEST(FlapWavemaker, unknownBodyIsRefused)
{
    const ParticleSet P = flapParticles();
    const Dictionary d = Dictionary::parse("type flap;\nbody paddle;\nwaterDepth 0.25;\nwaveHeight 0.025;\nwaveLength 0.25;\n",
                                           "constant/waveProperties");
    try
    {
        FlapWavemaker f(P, d, g);
        FAIL() << "a body that is not in the particles was accepted";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("constant/waveProperties:2"), std::string::npos) << m;
        EXPECT_NE(m.find("paddle"), std::string::npos) << m;
        EXPECT_NE(m.find("flap"), std::string::npos) << m;    // names the bodies there are
    }
}

TEST(FlapWavemaker, misspeltKeywordIsRefused)
{
    const ParticleSet P = flapParticles();
    const Dictionary d = Dictionary::parse(waveProperties("paper", "{ type none; }") + "waveHieght 0.03;\n",
                                           "constant/waveProperties");
    try
    {
        FlapWavemaker f(P, d, g);
        FAIL() << "a misspelt keyword was accepted";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("constant/waveProperties:9"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'waveHeight'"), std::string::npos) << m;
    }
}

namespace {

// The flap's motion as it was computed before the wave models (theta0 R(t) sin(w t)
// with the ramp of the dictionary), written out here as the reference: the regular
// flap must reproduce it to the last bit.
struct OriginalFlap
{
    double theta0, omega, rampDuration;
    int ramp;    // 0 tanh, 1 cosine, 2 none
    double hx, hz;
    OriginalFlap(double H, double lambda, double period, double depth, double hingeX, double hingeZ,
                 StrokeConvention convention, int rampType, double rampPeriods)
        : ramp(rampType), hx(hingeX), hz(hingeZ)
    {
        if (period > 0) lambda = wavelengthFromPeriod(period, depth, g);
        else period = periodFromWavelength(lambda, depth, g);
        omega = 2 * M_PI / period;
        theta0 = flapAmplitude(H, 2 * M_PI / lambda, depth, hingeZ, convention).theta0;
        rampDuration = rampPeriods * period;
    }
    void rampValue(double t, double& R, double& dR, double& d2R) const
    {
        R = 1; dR = 0; d2R = 0;
        if (ramp == 0)
        {
            const double a = 3.0 / rampDuration, th = std::tanh(a * t), s2 = 1 - th * th;
            R = th; dR = a * s2; d2R = -2 * a * a * th * s2;
        }
        else if (ramp == 1 && t < rampDuration)
        {
            const double a = M_PI / rampDuration;
            R = 0.5 * (1 - std::cos(a * t)); dR = 0.5 * a * std::sin(a * t); d2R = 0.5 * a * a * std::cos(a * t);
        }
    }
    BodyMotion::Kinematics kinematics(double x0, double z0, double t) const
    {
        double R, dR, d2R;
        rampValue(t, R, dR, d2R);
        const double s = std::sin(omega * t), c = std::cos(omega * t);
        const double theta = theta0 * R * s;
        const double thetaDot = theta0 * (dR * s + R * omega * c);
        const double thetaDDot = theta0 * (d2R * s + 2 * dR * omega * c - R * omega * omega * s);
        const double rx = x0 - hx, rz = z0 - hz;
        const double ct = std::cos(theta), st = std::sin(theta);
        const double px = rx * ct + rz * st, pz = -rx * st + rz * ct;
        return {hx + px, hz + pz, thetaDot * pz, -thetaDot * px,
                thetaDDot * pz - thetaDot * thetaDot * px, -thetaDDot * px - thetaDot * thetaDot * pz};
    }
};

} // namespace

// The original dictionary (waveHeight, waveLength or wavePeriod in the wavemaker) and the
// same wave as `waveModel { type regular; ... }` both give the original motion, bit for bit.
TEST(FlapWavemaker, regularMotionIsBitIdenticalToTheOriginal)
{
    struct Case { std::string wave, ramp, hinge; double H, lambda, T, hx, hz; StrokeConvention conv; int ramp_; double periods; };
    const Case cases[] = {
        {"waveLength 0.25;", "{ type tanh; duration 2; }", "(0 0 0)", 0.025, 0.25, 0, 0, 0, StrokeConvention::linearTheory, 0, 2},
        {"wavePeriod 0.61;", "{ type cosine; duration 1.5; }", "(0.05 0 0.02)", 0.02, 0, 0.61, 0.05, 0.02, StrokeConvention::paper, 1, 1.5},
        {"waveLength 0.25;", "{ type none; }", "(0 0 0)", 0.03, 0.25, 0, 0, 0, StrokeConvention::paper, 2, 2},
    };
    for (const Case& c : cases)
    {
        const ParticleSet P = flapParticles();
        std::ostringstream H;
        H << c.H;
        const std::string common = "type flap;\nbody flap;\nhinge " + c.hinge + ";\nwaterDepth 0.25;\nstrokeConvention " +
                                   (c.conv == StrokeConvention::paper ? "paper" : "linearTheory") + ";\nramp " + c.ramp + "\n";
        const Dictionary original = Dictionary::parse(common + "waveHeight " + H.str() + ";\n" + c.wave + "\n",
                                                      "constant/waveProperties");
        const Dictionary model = Dictionary::parse(common + "waveModel { type regular; waveHeight " + H.str() + "; " + c.wave + " }\n",
                                                   "constant/waveProperties");
        const FlapWavemaker a(P, original, g), b(P, model, g);
        const OriginalFlap ref(c.H, c.lambda, c.T, 0.25, c.hx, c.hz, c.conv, c.ramp_, c.periods);
        EXPECT_EQ(a.theta0(), ref.theta0);
        EXPECT_EQ(a.waveCelerity(), b.waveCelerity());
        for (int n = 0; n < 500; ++n)
        {
            const double t = 0.0123 * n;
            for (std::size_t i = 0; i < P.size(); i += 29)
            {
                const auto r = ref.kinematics(P.x0[i], P.z0[i], t);
                for (const FlapWavemaker* f : {&a, &b})
                {
                    const auto k = f->kinematics(P.x0[i], P.z0[i], t);
                    ASSERT_EQ(k.x, r.x) << c.wave << " t " << t;
                    ASSERT_EQ(k.z, r.z) << c.wave << " t " << t;
                    ASSERT_EQ(k.u, r.u) << c.wave << " t " << t;
                    ASSERT_EQ(k.w, r.w) << c.wave << " t " << t;
                    ASSERT_EQ(k.ax, r.ax) << c.wave << " t " << t;
                    ASSERT_EQ(k.az, r.az) << c.wave << " t " << t;
                }
            }
        }
    }
}

// issue 13: waveHeight 1 at lambda = 0.25 m gave a 50 degree flap; it is refused at its
// line unless allowBreaking says so.
TEST(FlapWavemaker, breakingWaveIsRefused)
{
    const ParticleSet P = flapParticles();
    const std::string text = "type flap;\nbody flap;\nwaterDepth 0.25;\nwaveHeight 1;\nwaveLength 0.25;\n";
    try
    {
        FlapWavemaker f(P, Dictionary::parse(text, "constant/waveProperties"), g);
        FAIL() << "a wave four times steeper than Miche's limit was accepted";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("constant/waveProperties:4"), std::string::npos) << m;
        EXPECT_NE(m.find("'waveHeight'"), std::string::npos) << m;
        EXPECT_NE(m.find("Miche"), std::string::npos) << m;
    }
    const FlapWavemaker f(P, Dictionary::parse(text + "allowBreaking yes;\n", "constant/waveProperties"), g);
    EXPECT_GT(deg(f.theta0()), 40);
}
