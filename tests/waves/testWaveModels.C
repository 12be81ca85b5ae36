// The wave models of constant/waveProperties (waveModels.H): spectra, the irregular
// sea's components, NewWave focusing, regular linear and second-order waves, the
// paddle time series, the breaking-limit refusal and the target-spectrum file.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "dictionary.H"
#include "paddleTimeSeries.H"
#include "regularWave.H"
#include "spectralWaves.H"
#include "stokes.H"
#include "testTools.H"
#include "waveModels.H"

using namespace swf;

namespace {

const double g = 9.81;

// JONSWAP written out from Hasselmann et al. (1973) with the Phillips constant
// alpha as the free scale: S = alpha g^2 (2 pi)^-4 f^-5 exp(-5/4 (fp/f)^4) gamma^r.
// alpha is fixed here by the test's own trapezoid m0 = Hs^2/16 on a fine grid, so the
// reference shares no code with waveSpectrum.C.
struct ReferenceJonswap
{
    double Hs, Tp, gamma, sA = 0.07, sB = 0.09, alpha = 1;
    double shape(double f) const
    {
        const double fp = 1 / Tp, s = f <= fp ? sA : sB;
        const double r = std::exp(-std::pow(f - fp, 2) / (2 * s * s * fp * fp));
        return std::pow(g, 2) * std::pow(2 * M_PI, -4) * std::pow(f, -5) * std::exp(-1.25 * std::pow(fp / f, 4)) *
               std::pow(gamma, r);
    }
    ReferenceJonswap(double Hs_, double Tp_, double gamma_) : Hs(Hs_), Tp(Tp_), gamma(gamma_)
    {
        const double fp = 1 / Tp, f0 = 0.1 * fp, f1 = 60 * fp;
        const int n = 600000;
        double m0 = 0;
        for (int i = 0; i <= n; ++i)
        {
            const double f = f0 + (f1 - f0) * i / n;
            m0 += (i == 0 || i == n ? 0.5 : 1.0) * shape(f);
        }
        m0 *= (f1 - f0) / n;
        m0 += std::pow(g, 2) * std::pow(2 * M_PI, -4) / (4 * std::pow(f1, 4));    // f^-5 tail beyond f1
        alpha = Hs * Hs / 16 / m0;
    }
    double operator()(double f) const { return alpha * shape(f); }
};

Dictionary parse(const std::string& text) { return Dictionary::parse(text, "constant/waveProperties"); }

std::string irregularDict(int seed = 1, const std::string& extra = "")
{
    return "waterDepth 0.5;\nwaveModel\n{\n    type irregular;\n    spectrum JONSWAP;\n    Hs 0.05;\n    Tp 1.2;\n"
           "    gamma 3.3;\n    duration 64;\n    components 80;\n    seed " +
           std::to_string(seed) + ";\n" + extra + "}\n";
}

std::unique_ptr<WaveModel> modelOf(const std::string& text)
{
    const Dictionary d = parse(text);
    return makeWaveModel(d, d.get<double>("waterDepth"), g);
}

std::string errorOf(const std::string& text)
{
    try
    {
        modelOf(text);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

// ---- spectra ---------------------------------------------------------------------------

// gamma = 1 is Pierson-Moskowitz to the last bit (C = 1, gamma^r = 1), and both carry
// m0 = Hs^2/16 (checked against the independently normalised reference, 1e-7: the
// reference's trapezoid error on its fine grid is below 1e-9).
TEST(WaveSpectrum, jonswapWithGammaOneIsPiersonMoskowitz)
{
    const WaveSpectrum pm(WaveSpectrum::Shape::PiersonMoskowitz, 0.1, 1.5);
    const WaveSpectrum j1(WaveSpectrum::Shape::JONSWAP, 0.1, 1.5, 1.0);
    const ReferenceJonswap ref(0.1, 1.5, 1.0);
    EXPECT_EQ(j1.normalisation(), 1.0);
    for (double x = 0.3; x < 6; x += 0.0137)
    {
        const double f = x / 1.5;
        EXPECT_EQ(j1(f), pm(f)) << f;
        EXPECT_NEAR(pm(f), ref(f), 1e-7 * ref(1 / 1.5)) << f;
    }
}

// JONSWAP against the reference for several gamma: the peak shape, the widths and the
// normalisation C(gamma) that keeps Hs = 4 sqrt(m0) (1e-7 of the peak value).
TEST(WaveSpectrum, jonswapMatchesHasselmannWithItsHs)
{
    for (double gamma : {2.0, 3.3, 7.0})
    {
        const WaveSpectrum s(WaveSpectrum::Shape::JONSWAP, 0.05, 1.2, gamma);
        const ReferenceJonswap ref(0.05, 1.2, gamma);
        const double peak = ref(1 / 1.2);
        for (double x = 0.4; x < 5; x += 0.0091) EXPECT_NEAR(s(x / 1.2), ref(x / 1.2), 1e-7 * peak) << gamma << " " << x;
        // The peak is at fp, and it is gamma C(gamma) times Pierson-Moskowitz's there.
        const WaveSpectrum pm(WaveSpectrum::Shape::PiersonMoskowitz, 0.05, 1.2);
        EXPECT_NEAR(s(1 / 1.2) / pm(1 / 1.2), gamma * s.normalisation(), 1e-12);
        EXPECT_GT(s(1 / 1.2), s(1.01 / 1.2));
        EXPECT_GT(s(1 / 1.2), s(0.99 / 1.2));
        EXPECT_LT(s.normalisation(), 1.0);
    }
}

TEST(WaveSpectrum, componentGridIsOnTheDurationsFrequencies)
{
    const ComponentGrid c = componentFrequencies(0.4, 2.0, 40, 50);
    ASSERT_EQ(c.f.size(), 40u);
    EXPECT_DOUBLE_EQ(c.df, 2.0 / 50);    // 1.6 Hz * 50 s = 80 bins, 2 per component
    for (std::size_t n = 0; n < c.f.size(); ++n)
    {
        const double m = c.f[n] * 50;
        EXPECT_NEAR(m, std::round(m), 1e-9) << n;
        if (n) { EXPECT_NEAR(c.f[n] - c.f[n - 1], c.df, 1e-12); }
    }
    EXPECT_NEAR(c.f.front(), 0.4 + c.df / 2, 1e-12);
    EXPECT_THROW(componentFrequencies(0.4, 2.0, 200, 50), std::invalid_argument);    // 80 bins only
}

// ---- irregular ---------------------------------------------------------------------------

// Deterministic amplitudes carry S(f_n) df each: a_n^2 / (2 df) is the reference
// JONSWAP at f_n (1e-7 of the peak), and the sea repeats after the duration.
TEST(IrregularWave, componentsCarryTheTargetSpectrum)
{
    const auto model = modelOf(irregularDict());
    const auto& w = dynamic_cast<const IrregularWave&>(*model);
    const ReferenceJonswap ref(0.05, 1.2, 3.3);
    ASSERT_EQ(w.components().size(), 80u);
    const double df = w.frequencyStep(), peak = ref(1 / 1.2);
    for (const auto& c : w.components())
    {
        const double f = c.omega / (2 * M_PI);
        EXPECT_NEAR(c.amplitude * c.amplitude / (2 * df), ref(f), 1e-7 * peak) << f;
        EXPECT_NEAR(c.omega * c.omega, g * c.k * std::tanh(c.k * 0.5), 1e-10 * c.omega * c.omega);
        EXPECT_GE(c.phase, 0.0);
        EXPECT_LT(c.phase, 2 * M_PI);
    }
    for (double t : {0.3, 7.1, 33.3})
        EXPECT_NEAR(w.eta(1.7, t + w.duration()), w.eta(1.7, t), 1e-12) << t;
    EXPECT_NEAR(w.period(), 1.2, 0);
}

TEST(IrregularWave, sameSeedSameSeaOtherSeedOtherSea)
{
    const auto a = modelOf(irregularDict(7)), b = modelOf(irregularDict(7)), c = modelOf(irregularDict(8));
    double diff2 = 0, rms2 = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const double t = 0.032 * i;
        EXPECT_EQ(a->eta(0.0, t), b->eta(0.0, t));
        diff2 += std::pow(a->eta(0.0, t) - c->eta(0.0, t), 2);
        rms2 += std::pow(a->eta(0.0, t), 2);
    }
    // Two independent seas: E|a - c|^2 = 2 E|a|^2; far from 0.
    EXPECT_GT(diff2, 0.5 * rms2);
    for (std::size_t n = 0; n < a->components().size(); ++n)
        EXPECT_EQ(a->components()[n].phase, b->components()[n].phase);
}

// Random amplitudes: Rayleigh, E a_n^2 = 2 S df. The mean of a^2 / (2 S df) over 80
// components and 20 seeds (1600 exponential draws) is 1 within 4 standard errors (0.1).
TEST(IrregularWave, randomAmplitudesAreRayleigh)
{
    double sum = 0;
    int n = 0;
    bool differs = false;
    for (int seed = 1; seed <= 20; ++seed)
    {
        const auto m = modelOf(irregularDict(seed, "    amplitudes random;\n"));
        const auto& w = dynamic_cast<const IrregularWave&>(*m);
        for (const auto& c : w.components())
        {
            const double S = w.spectrum()(c.omega / (2 * M_PI));
            const double r = c.amplitude * c.amplitude / (2 * S * w.frequencyStep());
            differs = differs || std::abs(r - 1) > 0.1;
            sum += r;
            ++n;
        }
    }
    EXPECT_NEAR(sum / n, 1.0, 0.1);
    EXPECT_TRUE(differs);
}

// ---- focused -----------------------------------------------------------------------------

TEST(FocusedWave, crestIsTheSumOfTheAmplitudesAndTheGroupIsSymmetric)
{
    const auto m = modelOf("waterDepth 0.5;\nwaveModel { type focused; spectrum JONSWAP; Tp 1.2; gamma 3.3; "
                           "crestAmplitude 0.04; focusPosition 3.1; focusTime 14.5; duration 80; components 96; }\n");
    const auto& w = dynamic_cast<const FocusedWave&>(*m);
    double sum = 0;
    for (const auto& c : w.components()) sum += c.amplitude;
    EXPECT_NEAR(sum, 0.04, 1e-15);
    EXPECT_NEAR(w.eta(3.1, 14.5), 0.04, 1e-13);
    // Symmetric in time at the focus, and nowhere higher than there.
    for (double tau = 0.01; tau < 10; tau += 0.173)
    {
        EXPECT_NEAR(w.eta(3.1, 14.5 + tau), w.eta(3.1, 14.5 - tau), 1e-13) << tau;
        EXPECT_LT(w.eta(3.1, 14.5 + tau), 0.04) << tau;
    }
    // Away from the focus the phases do not all meet: the crest there stays below A.
    double far = 0;
    for (double t = 0; t < 30; t += 0.01) far = std::max(far, w.eta(0.0, t));
    EXPECT_LT(far, 0.99 * 0.04);
    // The amplitudes follow the spectrum's shape: a_n / a_m = S(f_n) / S(f_m).
    const auto& c = w.components();
    const WaveSpectrum s(WaveSpectrum::Shape::JONSWAP, 1, 1.2, 3.3);
    EXPECT_NEAR(c[10].amplitude / c[40].amplitude, s(c[10].omega / (2 * M_PI)) / s(c[40].omega / (2 * M_PI)), 1e-12);
}

// ---- regular -----------------------------------------------------------------------------

// Linear velocity: continuity du/dx + dw/dz = 0 in the water, and the kinematic
// condition d eta/dt = w at the still-water level (central differences, 1e-6 relative).
TEST(RegularWave, linearVelocityIsPotentialFlowOfItsElevation)
{
    for (const double d : {0.05, 0.3, 2.0})
    {
        const RegularWave w(0.01, 1.0, 0, d, g);
        const double a = 0.005, omega = 2 * M_PI, k = w.components()[0].k, h = 1e-5;
        for (double x : {0.1, 0.77})
            for (double t : {0.13, 0.61})
            {
                for (double z : {0.1 * d, 0.5 * d, d})
                {
                    const auto px = w.velocity(x + h, z, t), mx = w.velocity(x - h, z, t);
                    const auto pz = w.velocity(x, z + h, t), mz = w.velocity(x, z - h, t);
                    const double div = (px.u - mx.u) / (2 * h) + (pz.w - mz.w) / (2 * h);
                    EXPECT_NEAR(div, 0.0, 1e-6 * a * omega * k / std::tanh(k * d)) << d << " " << z;
                }
                const double detadt = (w.eta(x, t + h) - w.eta(x, t - h)) / (2 * h);
                EXPECT_NEAR(w.velocity(x, d, t).w, detadt, 1e-6 * a * omega) << d;
            }
        // u at the surface: a omega coth(kd) cos(theta).
        EXPECT_NEAR(w.velocity(0, d, 0).u, a * omega / std::tanh(k * d), 1e-12);
    }
}

TEST(RegularWave, secondOrderStokes)
{
    const Dictionary d = parse("waveHeight 0.05;\nwaveLength 1;\ntheory secondOrderStokes;\n");
    const auto m = RegularWave::fromDictionary(d, 0.3, g);
    const double k = 2 * M_PI, a = 0.025, omega = m->components()[0].omega;
    for (double t : {0.0, 0.21, 0.5})
        EXPECT_NEAR(m->eta(0.3, t), stokesSecondOrderElevation(a, k, 0.3, k * 0.3 - omega * t), 1e-15);
    // The second-order flow is a potential flow too (continuity), and it changes u.
    const RegularWave linear(0.05, 0, 1, 0.3, g);
    const double h = 1e-5, z = 0.2;
    const auto px = m->velocity(0.1 + h, z, 0.3), mx = m->velocity(0.1 - h, z, 0.3);
    const auto pz = m->velocity(0.1, z + h, 0.3), mz = m->velocity(0.1, z - h, 0.3);
    EXPECT_NEAR((px.u - mx.u) / (2 * h) + (pz.w - mz.w) / (2 * h), 0.0, 1e-7);
    // u2 at the crest of the still-water level, 3/4 a^2 w k cosh(2kd)/sinh^4(kd).
    const double u2 = 0.75 * a * a * omega * k * std::cosh(2 * k * 0.3) / std::pow(std::sinh(k * 0.3), 4);
    EXPECT_NEAR(m->velocity(0, 0.3, 0).u - linear.velocity(0, 0.3, 0).u, u2, 1e-12);
    EXPECT_GT(u2, 1e-3 * linear.velocity(0, 0.3, 0).u);
}

// issue 13: waveHeight 1 at lambda = 0.25 m (H/lambda = 4) made a 50 degree flap.
TEST(RegularWave, breakingWaveIsRefusedUnlessAllowed)
{
    const std::string wave = "waterDepth 0.25;\nwaveHeight 1;\nwaveLength 0.25;\n";
    const std::string m = errorOf(wave);
    EXPECT_NE(m.find("constant/waveProperties:2"), std::string::npos) << m;
    EXPECT_NE(m.find("waveHeight"), std::string::npos) << m;
    EXPECT_NE(m.find("Miche"), std::string::npos) << m;
    EXPECT_NE(m.find("0.142 tanh(kd) = 0.142"), std::string::npos) << m;
    EXPECT_NE(m.find("0.0355"), std::string::npos) << m;    // H_max = 0.142 lambda
    EXPECT_NE(m.find("allowBreaking yes"), std::string::npos) << m;
    EXPECT_NO_THROW(modelOf(wave + "allowBreaking yes;\n"));
    // Just below and just above the limit (0.142 tanh(2 pi) lambda = 0.035496 m).
    EXPECT_NO_THROW(modelOf("waterDepth 0.25;\nwaveHeight 0.0354;\nwaveLength 0.25;\n"));
    EXPECT_NE(errorOf("waterDepth 0.25;\nwaveHeight 0.0356;\nwaveLength 0.25;\n"), "");
    // Shallow water: the limit is 0.142 tanh(kd) lambda, well below 0.142 lambda.
    EXPECT_NE(errorOf("waterDepth 0.05;\nwaveHeight 0.045;\nwavePeriod 2;\n"), "");
    // A spectrum's Hs and a focused crest are checked at the peak period.
    const std::string s = errorOf("waterDepth 0.5;\nwaveModel { type irregular; spectrum PiersonMoskowitz; Hs 0.3; "
                                  "Tp 0.8; duration 40; }\n");
    EXPECT_NE(s.find("'Hs'"), std::string::npos) << s;
    const std::string f = errorOf("waterDepth 0.5;\nwaveModel { type focused; spectrum PiersonMoskowitz; Tp 0.8; "
                                  "crestAmplitude 0.1; focusPosition 2; focusTime 10; duration 40; }\n");
    EXPECT_NE(f.find("'crestAmplitude'"), std::string::npos) << f;
}

TEST(WaveModels, unknownTypeListsTheValidOnes)
{
    const std::string m = errorOf("waterDepth 0.5;\nwaveModel\n{\n    type irregullar;\n}\n");
    EXPECT_NE(m.find("constant/waveProperties:4"), std::string::npos) << m;
    EXPECT_NE(m.find("paddleTimeSeries"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'irregular'"), std::string::npos) << m;
    const std::string k = errorOf(irregularDict(1, "    gama 2;\n"));
    EXPECT_NE(k.find("did you mean 'gamma'"), std::string::npos) << k;
    // The wave in two places is refused, naming both.
    const std::string two = errorOf("waterDepth 0.5;\nwaveHeight 0.02;\nwaveModel { type regular; waveHeight 0.02; wavePeriod 1; }\n");
    EXPECT_NE(two.find("constant/waveProperties:2"), std::string::npos) << two;
    EXPECT_NE(two.find("line 3"), std::string::npos) << two;
}

// ---- paddle time series ---------------------------------------------------------------

TEST(PaddleTimeSeries, splineFollowsTheSignalAndItsDerivatives)
{
    // Linear data: the natural spline is the line itself.
    const CubicSpline line({0, 1, 2.5, 3}, {1, 3, 6, 7});
    for (double t : {0.2, 1.7, 2.9})
    {
        EXPECT_NEAR(line.at(t).value, 1 + 2 * t, 1e-14);
        EXPECT_NEAR(line.at(t).rate, 2, 1e-13);
        EXPECT_NEAR(line.at(t).acceleration, 0, 1e-12);
    }
    // A sampled sine (40 samples a period): value within 1e-5, rate 1e-3, acceleration
    // 2e-2 of their scales away from the natural ends.
    std::vector<double> t, y;
    for (int i = 0; i <= 400; ++i)
    {
        t.push_back(0.025 * i);
        y.push_back(std::sin(2 * M_PI * t.back()));
    }
    const CubicSpline s(t, y);
    const double w = 2 * M_PI;
    for (double x = 1.013; x < 9; x += 0.377)
    {
        const auto v = s.at(x);
        EXPECT_NEAR(v.value, std::sin(w * x), 1e-5);
        EXPECT_NEAR(v.rate, w * std::cos(w * x), 1e-3 * w);
        EXPECT_NEAR(v.acceleration, -w * w * std::sin(w * x), 2e-2 * w * w);
    }
    // Held at rest outside the samples.
    EXPECT_EQ(s.at(-1).value, y.front());
    EXPECT_EQ(s.at(11).rate, 0.0);
}

TEST(PaddleTimeSeries, readsTheFileAndRefusesABadOne)
{
    test::TempDir dir("case");
    std::ostringstream os;
    os << "# t stroke\n";
    for (int i = 0; i <= 300; ++i) os << 0.02 * i << " " << 0.01 * std::sin(2 * M_PI * 0.02 * i / 1.5) << "\n";
    test::writeFile(dir.path() / "constant" / "paddle.dat", os.str());
    const std::string wp = (dir.path() / "constant" / "waveProperties").string();
    const auto dictOf = [&](const std::string& extra) {
        return Dictionary::parse("waveModel { type paddleTimeSeries; file \"constant/paddle.dat\"; quantity stroke; " +
                                     extra + "}\n",
                                 wp);
    };
    const Dictionary d = dictOf("");
    const auto m = makeWaveModel(d, 0.5, g);
    ASSERT_NE(m->paddleMotion(), nullptr);
    EXPECT_TRUE(m->components().empty());
    EXPECT_NEAR(m->period(), 1.5, 1e-3);    // zero up-crossings of the samples
    EXPECT_NEAR(m->paddleMotion()->at(0.75 * 1.5).value, -0.01, 1e-6);
    EXPECT_NEAR(m->paddleMotion()->at(0.25 * 1.5).rate, 0.0, 1e-4);
    EXPECT_NEAR(makeWaveModel(dictOf("period 1.4; "), 0.5, g)->period(), 1.4, 0);

    // Times that go back: the file and its line.
    test::writeFile(dir.path() / "constant" / "paddle.dat", "0 0\n0.1 0.001\n# comment\n0.05 0.002\n");
    try
    {
        makeWaveModel(dictOf("period 1; "), 0.5, g);
        FAIL() << "a time series going back in time was accepted";
    }
    catch (const FatalError& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("paddle.dat:4"), std::string::npos) << msg;
        EXPECT_NE(msg.find("increase"), std::string::npos) << msg;
    }
    test::writeFile(dir.path() / "constant" / "paddle.dat", "0 0\n0.1 0.001 7\n");
    EXPECT_THROW(makeWaveModel(dictOf("period 1; "), 0.5, g), FatalError);
    std::filesystem::remove(dir.path() / "constant" / "paddle.dat");
    EXPECT_THROW(makeWaveModel(dictOf("period 1; "), 0.5, g), FatalError);
}

// ---- target spectrum file ------------------------------------------------------------

TEST(WaveModels, targetSpectrumFileHasTheComponents)
{
    test::TempDir dir;
    const auto m = modelOf(irregularDict());
    const auto file = dir.path() / "targetSpectrum.dat";
    writeTargetSpectrum(*m, file.string());
    std::ifstream in(file);
    std::string line;
    std::size_t rows = 0;
    const auto& w = dynamic_cast<const IrregularWave&>(*m);
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        double f, S, a, phi;
        ASSERT_TRUE(ls >> f >> S >> a >> phi) << line;
        ASSERT_LT(rows, m->components().size());
        EXPECT_NEAR(f, m->components()[rows].omega / (2 * M_PI), 1e-9 * f);
        EXPECT_NEAR(S, w.spectrum()(f), 1e-8 * S);
        EXPECT_NEAR(a, m->components()[rows].amplitude, 1e-9 * a);
        ++rows;
    }
    EXPECT_EQ(rows, m->components().size());
    // A regular wave has no spectrum: nothing is written.
    const auto none = dir.path() / "none.dat";
    writeTargetSpectrum(RegularWave(0.01, 1, 0, 0.5, g), none.string());
    EXPECT_FALSE(std::filesystem::exists(none));
}
