// system/sphSchemes (sphSchemes.H): presets, and the messages for unknown names,
// unknown keywords and a combination that cannot work.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <variant>

#include "sphSchemes.H"
#include "sphSolver.H"
#include "sphTestTools.H"

using namespace swf;

namespace {

SphSchemes read(const std::string& text) { return SphSchemes::read(Dictionary::parse(text, "system/sphSchemes")); }

// The FatalError message of reading `text` ("" if it reads).
std::string errorOf(const std::string& text)
{
    try
    {
        read(text);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

} // namespace

TEST(SphSchemes, presets)
{
    const SphSchemes paper = read("preset paper;\n");
    EXPECT_EQ(paper.preset, "paper");
    EXPECT_EQ(paper.massRule, MassRule::numberDensity);          // m_i = rho_i / sum_j W_ij
    // The paper's other choices (physics.md): Bonet-Lok, Shepard, shifting, 0.65, 0.075 dx[m].
    EXPECT_TRUE(std::holds_alternative<BonetLokCorrection>(paper.gradientCorrection));
    EXPECT_TRUE(std::holds_alternative<ShepardDensityFilter>(paper.densityFilter));
    EXPECT_TRUE(paper.shifting.enabled);
    EXPECT_TRUE(paper.freeSurface.detect);
    EXPECT_DOUBLE_EQ(paper.freeSurface.threshold, 0.65);
    EXPECT_TRUE(paper.freeSurfaceCorrection.enabled);
    EXPECT_DOUBLE_EQ(paper.freeSurfaceCorrection.factor(0.0025), 0.075 * 0.0025);
    EXPECT_EQ(paper.kernelName, "quintic");
    EXPECT_DOUBLE_EQ(paper.smoothingLengthRatio, 1.33);

    const SphSchemes deflt = read("");
    EXPECT_EQ(deflt.preset, "default");
    EXPECT_EQ(deflt.massRule, MassRule::constant);
    EXPECT_EQ(read("preset default;\n").massRule, MassRule::constant);
    // The default's choices (README, "Speed against error"): diffusion, not the filter.
    EXPECT_TRUE(std::holds_alternative<NoDensityFilter>(deflt.densityFilter));
    EXPECT_TRUE(std::holds_alternative<AntuonoDensityDiffusion>(deflt.densityDiffusion));
    // The default's time integration and walls (the ablation of docs/validation.md), and
    // the paper's.
    EXPECT_EQ(deflt.timeIntegration->typeName(), "symplectic");
    EXPECT_EQ(deflt.wallTreatment->describe(), "dynamic, density not clamped");
    EXPECT_EQ(paper.timeIntegration->typeName(), "predictorCorrector");
    // The wall friction: the default's, alpha 0.1 unless given; the paper's laminar viscosity.
    EXPECT_EQ(deflt.viscosityName, "laminarWallArtificial");
    EXPECT_DOUBLE_EQ(deflt.artificialAlpha, 0.1);
    EXPECT_DOUBLE_EQ(read("viscosity { type laminarWallArtificial; alpha 0.03; }\n").artificialAlpha, 0.03);
    EXPECT_EQ(paper.viscosityName, "laminar");
    EXPECT_EQ(read("viscosity { type laminar; }\n").viscosityName, "laminar");
    EXPECT_EQ(paper.wallTreatment->describe(), "dynamic, density clamped at >= rho0");
    EXPECT_EQ(read("wallTreatment { type dynamic; clampDensity yes; }\n").wallTreatment->describe(),
              "dynamic, density clamped at >= rho0");
    // The moving bodies take the walls' treatment unless `bodies` names one (wallsAndBodies.H).
    EXPECT_EQ(read("wallTreatment { type dynamic; clampDensity no; bodies { type mdbc; clampDensity yes; } }\n")
                  .wallTreatment->describe(),
              "dynamic, density not clamped; bodies: mdbc, density clamped at >= rho0, noSlip, boundary velocity wall, "
              "Shepard below det 0.001000");
    EXPECT_EQ(read("preset paper;\nwallTreatment { type dynamic; clampDensity no; }\n").wallTreatment->describe(),
              "dynamic, density not clamped");
    EXPECT_FALSE(deflt.freeSurfaceCorrection.enabled);
    EXPECT_EQ(deflt.kernelName, "wendlandC2");
    EXPECT_DOUBLE_EQ(deflt.smoothingLengthRatio, 2.0);
    EXPECT_FALSE(deflt.shifting.enabled);
    // The default: the continuity equation corrected alone, its mean over a quarter wave period out.
    ASSERT_TRUE(std::holds_alternative<BonetLokHighPassContinuityCorrection>(deflt.gradientCorrection));
    EXPECT_DOUBLE_EQ(std::get<BonetLokHighPassContinuityCorrection>(deflt.gradientCorrection).meanPeriods, 0.25);
    EXPECT_DOUBLE_EQ(std::get<BonetLokHighPassContinuityCorrection>(deflt.gradientCorrection).fullSupportFraction, 0.65);
    EXPECT_TRUE(std::holds_alternative<NoKernelGradientCorrection>(
        read("kernelGradientCorrection { type none; }\n").gradientCorrection));
    EXPECT_TRUE(std::holds_alternative<BonetLokCorrection>(paper.gradientCorrection));
    EXPECT_TRUE(std::holds_alternative<NoDensityDiffusion>(paper.densityDiffusion));

    // An entry overrides its preset.
    EXPECT_EQ(read("preset paper;\nmassRule constant;\n").massRule, MassRule::constant);
    EXPECT_EQ(read("massRule numberDensity;\n").massRule, MassRule::numberDensity);
    EXPECT_TRUE(std::holds_alternative<NoKernelGradientCorrection>(
        read("preset paper;\nkernelGradientCorrection { type none; }\n").gradientCorrection));
    // The split pressure term is its own policy, with the correction's parameters.
    const auto split = read("kernelGradientCorrection { type bonetLok; pressureGradient split; blendFraction 0.2; }\n");
    ASSERT_TRUE(std::holds_alternative<BonetLokSplitCorrection>(split.gradientCorrection));
    EXPECT_DOUBLE_EQ(std::get<BonetLokSplitCorrection>(split.gradientCorrection).blendFraction, 0.2);
    EXPECT_FALSE(std::get<BonetLokSplitCorrection>(split.gradientCorrection).momentsMeasure);
    const auto moments = read("kernelGradientCorrection { type bonetLok; supportMeasure moments; }\n");
    EXPECT_TRUE(std::get<BonetLokCorrection>(moments.gradientCorrection).momentsMeasure);
    EXPECT_THROW(read("kernelGradientCorrection { type bonetLok; supportMeasure moment; }\n"), std::exception);
    EXPECT_TRUE(std::holds_alternative<BonetLokCorrection>(
        read("kernelGradientCorrection { type bonetLok; pressureGradient symmetric; }\n").gradientCorrection));
    // The continuity equation corrected alone, at every particle that passes the determinant.
    const auto continuity = read("kernelGradientCorrection { type bonetLok; apply continuity; fullSupportFraction 0; }\n");
    ASSERT_TRUE(std::holds_alternative<BonetLokContinuityCorrection>(continuity.gradientCorrection));
    EXPECT_DOUBLE_EQ(std::get<BonetLokContinuityCorrection>(continuity.gradientCorrection).fullSupportFraction, 0.0);
    EXPECT_TRUE(std::holds_alternative<BonetLokCorrection>(
        read("kernelGradientCorrection { type bonetLok; apply momentumAndContinuity; }\n").gradientCorrection));
    // pressureGradient names the momentum's correction, which apply continuity leaves alone.
    const std::string both =
        errorOf("kernelGradientCorrection\n{\n    type bonetLok;\n    apply continuity;\n    pressureGradient split;\n}\n");
    EXPECT_TRUE(has(both, "system/sphSchemes:5")) << both;
    EXPECT_TRUE(has(both, "pressureGradient")) << both;
    EXPECT_TRUE(has(errorOf("kernelGradientCorrection { type bonetLok; apply continuty; }\n"), "did you mean 'continuity'"));
    // The high-pass form: its own policy, with the correction's parameters.
    const auto highPass = read("kernelGradientCorrection { type bonetLok; apply continuity; meanTime 0.4; blendFraction 0.1; }\n");
    ASSERT_TRUE(std::holds_alternative<BonetLokHighPassContinuityCorrection>(highPass.gradientCorrection));
    EXPECT_DOUBLE_EQ(std::get<BonetLokHighPassContinuityCorrection>(highPass.gradientCorrection).meanTime, 0.4);
    EXPECT_DOUBLE_EQ(std::get<BonetLokHighPassContinuityCorrection>(highPass.gradientCorrection).blendFraction, 0.1);
    EXPECT_TRUE(std::holds_alternative<BonetLokContinuityCorrection>(
        read("kernelGradientCorrection { type bonetLok; apply continuity; meanTime 0; }\n").gradientCorrection));
    EXPECT_TRUE(has(errorOf("kernelGradientCorrection { type bonetLok; apply continuity; meanTime -1; }\n"), "meanTime"));
    const std::string lone = errorOf("kernelGradientCorrection\n{\n    type bonetLok;\n    meanTime 0.4;\n}\n");
    EXPECT_TRUE(has(lone, "system/sphSchemes:4")) << lone;
    EXPECT_TRUE(has(lone, "apply continuity")) << lone;
}

TEST(SphSchemes, soundSpeedAndTimeStep)
{
    // The default: c0 = 10 sqrt(g d) from the wavemaker's waterDepth, the time step from the
    // largest speed; the paper: 40 x the wave celerity, the time step from the celerity.
    PhysicalProperties props;
    props.gz = -9.81;
    props.stillWaterLevel = 0.25;
    props.waveCelerity = 0.625;
    const SphSchemes deflt = read("");
    EXPECT_EQ(deflt.soundSpeed.reference, "waterDepth");
    EXPECT_EQ(deflt.timeStep.velocity, "maxSpeed");
    EXPECT_NEAR(soundSpeed(deflt, props), 10 * std::sqrt(9.81 * 0.25), 1e-12);
    const SphSchemes paper = read("preset paper;\n");
    EXPECT_EQ(paper.timeStep.velocity, "waveCelerity");
    EXPECT_NEAR(soundSpeed(paper, props), 40 * 0.625, 1e-12);
    // An entry overrides its preset; the time step follows the reference unless named.
    const SphSchemes celerity = read("soundSpeed { reference waveCelerity; }\n");
    EXPECT_EQ(celerity.timeStep.velocity, "waveCelerity");
    EXPECT_NEAR(soundSpeed(celerity, props), 40 * 0.625, 1e-12);
    EXPECT_EQ(read("preset paper;\nsoundSpeed { reference waterDepth; }\n").timeStep.velocity, "maxSpeed");
    EXPECT_EQ(read("timeStep { velocity waveCelerity; }\n").timeStep.velocity, "waveCelerity");
    EXPECT_NEAR(soundSpeed(read("soundSpeed { reference waterDepth; coefficient 20; }\n"), props),
                20 * std::sqrt(9.81 * 0.25), 1e-12);
    EXPECT_NEAR(soundSpeed(read("soundSpeed { reference flowSpeed; speed 2; }\n"), props), 20, 1e-12);
    // Without a wavemaker the default's reference has no depth: the message says what to write.
    props.stillWaterLevel = 0;
    try
    {
        soundSpeed(deflt, props);
        ADD_FAILURE() << "no error without a waterDepth";
    }
    catch (const FatalError& e)
    {
        EXPECT_TRUE(has(e.what(), "reference flowSpeed")) << e.what();
    }
}

TEST(SphSchemes, unknownModelNameListsTheValidOnes)
{
    const std::string e = errorOf("preset paper;\nviscosity { type lamniar; }\n");
    // Where (file:line), what, the valid choices and the nearest one.
    EXPECT_TRUE(has(e, "system/sphSchemes:2")) << e;
    EXPECT_TRUE(has(e, "'lamniar'")) << e;
    EXPECT_TRUE(has(e, "laminar artificial laminarArtificial laminarWallArtificial none")) << e;
    EXPECT_TRUE(has(e, "did you mean 'laminar'")) << e;

    const std::string k = errorOf("kernel wendlandC3;\n");
    EXPECT_TRUE(has(k, "system/sphSchemes:1")) << k;
    EXPECT_TRUE(has(k, "quintic wendlandC2")) << k;
    EXPECT_TRUE(has(k, "did you mean 'wendlandC2'")) << k;

    const std::string p = errorOf("preset papr;\n");
    EXPECT_TRUE(has(p, "did you mean 'paper'")) << p;
}

TEST(SphSchemes, unknownKeywordInASubDictionary)
{
    const std::string e = errorOf("shifting\n{\n    type xu;\n    coeficient 0.04;\n}\n");
    EXPECT_TRUE(has(e, "system/sphSchemes:4")) << e;
    EXPECT_TRUE(has(e, "unknown keyword 'coeficient'")) << e;
    EXPECT_TRUE(has(e, "did you mean 'coefficient'")) << e;

    const std::string top = errorOf("kernal quintic;\n");
    EXPECT_TRUE(has(top, "unknown keyword 'kernal'")) << top;
    EXPECT_TRUE(has(top, "did you mean 'kernel'")) << top;
}

TEST(SphSchemes, everySubDictionaryRefusesUnknownKeywords)
{
    // Each model's sub-dictionary checks its own keywords: a misspelt option is never
    // silently ignored.
    const char* entries[] = {
        "kernelGradientCorrection { type bonetLok; minDeterminat 0.1; }",
        "viscosity { type artificial; alpha 0.01; alhpa 0.02; }",
        "densityFilter { type shepard; strength 1; }",
        "densityDiffusion { type fourtakas; delta 0.1; deltta 0.2; }",
        "freeSurface { type neighbourCount; treshold 0.6; }",
        "freeSurfaceVelocityCorrection { type ozbulut; epsilon 0.075; epsilonUnit dimensionless; }",
        "shifting { type xu; shiftFreeSurfac yes; }",
        "wallTreatment { type dynamic; layers 4; }",
        "soundSpeed { reference waveCelerity; coeficient 40; }",
        "timeStep { CFL 0.4; CLF 0.3; }",
        "checks { densityRange (0.8 1.2); densitRange (0.9 1.1); }",
        "neighbourList { cacheGradientFactors no; cacheGradientFactor yes; }",
    };
    for (const char* entry : entries)
    {
        const std::string e = errorOf(std::string("preset paper;\n") + entry + "\n");
        EXPECT_TRUE(has(e, "system/sphSchemes:2")) << entry << "\n" << e;
        EXPECT_TRUE(has(e, "unknown keyword")) << entry << "\n" << e;
    }
}

TEST(SphSchemes, freeSurfaceCorrectionNeedsDetection)
{
    // Shifting is told to shift the surface too, so that only the velocity correction
    // lacks the detection.
    const std::string e = errorOf("freeSurface { type none; }\n"
                                  "freeSurfaceVelocityCorrection { type ozbulut; }\n"
                                  "shifting { type xu; shiftFreeSurface yes; }\n");
    EXPECT_FALSE(e.empty());
    EXPECT_TRUE(has(e, "freeSurfaceVelocityCorrection")) << e;
    EXPECT_TRUE(has(e, "freeSurface {")) << e;      // says what to add
    EXPECT_TRUE(has(e, "system/sphSchemes:2")) << e;

    // Without the correction the same file reads.
    EXPECT_EQ(errorOf("freeSurface { type none; }\n"
                      "freeSurfaceVelocityCorrection { type none; }\n"
                      "shifting { type xu; shiftFreeSurface yes; }\n"),
              "");
}

TEST(SphSchemes, gradientFactorStorage)
{
    // auto (the default): the cache up to autoCacheParticles, computed above.
    const auto storedFor = [&](const std::string& text, std::size_t particles) {
        SphSchemes s = read(text);
        s.chooseFor(particles);
        return std::holds_alternative<CachedGradientFactors>(s.gradientFactors);
    };
    EXPECT_TRUE(storedFor("preset paper;\n", 66284));
    EXPECT_TRUE(storedFor("preset paper;\n", autoCacheParticles));
    EXPECT_FALSE(storedFor("preset paper;\n", autoCacheParticles + 1));
    EXPECT_FALSE(storedFor("neighbourList { cacheGradientFactors auto; }\n", 1015082));
    // An explicit choice holds at any size.
    EXPECT_TRUE(storedFor("neighbourList { cacheGradientFactors yes; }\n", 1015082));
    EXPECT_FALSE(storedFor("neighbourList { cacheGradientFactors no; }\n", 1000));
    EXPECT_TRUE(has(errorOf("neighbourList { cacheGradientFactors maybe; }\n"), "cacheGradientFactors"));
}

TEST(SphSchemes, mdbcBoundaryVelocity)
{
    // wall by default: the continuity term reads u, w (as dynamic and adami); mirrored: it
    // reads the mirrored velocities, which the wall treatment then fills.
    const SphSchemes plain = read("wallTreatment { type mdbc; }\n");
    EXPECT_FALSE(plain.wallTreatment->continuitySeesGhostVelocity());
    EXPECT_FALSE(plain.wallTreatment->ghostVelocities());
    const SphSchemes mirrored = read("wallTreatment { type mdbc; slip noSlip; boundaryVelocity mirrored; }\n");
    EXPECT_TRUE(mirrored.wallTreatment->continuitySeesGhostVelocity());
    EXPECT_FALSE(mirrored.wallTreatment->ghostVelocities());    // noSlip: the viscous term sees v_b
    EXPECT_TRUE(has(mirrored.wallTreatment->describe(), "boundary velocity mirrored"));
    for (const char* other : {"wallTreatment { type dynamic; }\n", "wallTreatment { type adami; }\n"})
        EXPECT_FALSE(read(other).wallTreatment->continuitySeesGhostVelocity()) << other;

    const std::string e = errorOf("wallTreatment\n{\n    type mdbc;\n    boundaryVelocity mirror;\n}\n");
    EXPECT_TRUE(has(e, "system/sphSchemes:4")) << e;
    EXPECT_TRUE(has(e, "wall mirrored")) << e;
    EXPECT_TRUE(has(e, "did you mean 'mirrored'")) << e;
}

// The default preset's correction is a wave tank's: over a quarter of the wavemaker's period
// where there is one, none where there is not; meanPeriods written out needs the wavemaker.
TEST(SphSchemes, theDefaultContinuityCorrectionTakesTheWavemakersPeriod)
{
    const auto solverFor = [](const std::string& text, double wavePeriod) {
        static ParticleSet P;
        P = swf::test::latticeBlock(10, 10, 0.01);
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            P.mass[i] = 0.1;
            if (P.z[i] < 0.03) P.type[i] = std::uint8_t(ParticleType::wall);
        }
        PhysicalProperties props;
        props.wavePeriod = wavePeriod;
        props.stillWaterLevel = 0.1;
        return std::make_unique<SphSolver>(P, SphSchemes::read(Dictionary::parse(text, "system/sphSchemes")), props,
                                           std::vector<std::unique_ptr<BodyMotion>>{});
    };
    const auto withWaves = solverFor("preset default;\n", 0.4);
    const auto* hp = std::get_if<BonetLokHighPassContinuityCorrection>(&withWaves->schemes().gradientCorrection);
    ASSERT_TRUE(hp);
    EXPECT_DOUBLE_EQ(hp->meanTime, 0.25 * 0.4);  // a quarter of the wavemaker's period
    EXPECT_TRUE(withWaves->particles().holdsContinuityCorrectionMean);
    const auto stages = withWaves->stageNames();
    EXPECT_NE(std::find(stages.begin(), stages.end(), "continuityCorrectionMean"), stages.end());

    const auto still = solverFor("preset default;\n", 0.0);
    EXPECT_TRUE(std::holds_alternative<NoKernelGradientCorrection>(still->schemes().gradientCorrection));
    const auto stillStages = still->stageNames();
    EXPECT_EQ(std::find(stillStages.begin(), stillStages.end(), "continuityCorrectionMean"), stillStages.end());

    const auto seconds = solverFor("kernelGradientCorrection { type bonetLok; apply continuity; meanTime 0.3; }\n", 0.0);
    ASSERT_TRUE(std::holds_alternative<BonetLokHighPassContinuityCorrection>(seconds->schemes().gradientCorrection));
    EXPECT_DOUBLE_EQ(std::get<BonetLokHighPassContinuityCorrection>(seconds->schemes().gradientCorrection).meanTime, 0.3);
    try
    {
        solverFor("kernelGradientCorrection { type bonetLok; apply continuity; meanPeriods 2; }\n", 0.0);
        ADD_FAILURE() << "meanPeriods without a wavemaker was accepted";
    }
    catch (const std::exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("meanTime"), std::string::npos) << e.what();
    }
}
