// The case of the pipeline test (pipeline.sh): a linear wave as particles, written every
// T/20 over 3 periods, with the tank's constant/ and system/ files and a waveGauges
// entry in system/controlDict. Run as the ctest fixture applications_writePipelineCase
// (folder from SWF_PIPELINE_CASE); as a plain test it writes tests/applications/pipelineCaseUnit.

#include <gtest/gtest.h>

#include <cstdlib>

#include "applicationTestTools.H"
#include "dispersion.H"

using namespace swf;
using namespace swf::test;

TEST(PipelineCase, writesALinearWaveCase)
{
    const char* env = std::getenv("SWF_PIPELINE_CASE");
    const fs::path dir = env ? fs::path(env) : fs::path(SWF_BINARY_DIR) / "tests" / "applications" / "pipelineCaseUnit";
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    const double lambda = 0.25, depth = 0.125, H = 0.01, dx = lambda / 20;
    writeTankFiles(dir, depth, H, lambda, "{ type none; }");
    writeText(dir / "system" / "controlDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
              "functions\n{\n    gauges\n    {\n        type waveGauges;\n        x (0.5 0.5625);\n"
              "        line { start 0.25; end 0.75; nPoints 3; }\n        sampleInterval 0.01;\n    }\n}\n");
    const double k = 2 * M_PI / lambda, T = periodFromWavelength(lambda, depth);
    for (int n = 0; n <= 60; ++n)
    {
        const double t = n * T / 20;
        writeParticleTime(dir, timeName(t), t, airyParticles(0.5 * H, k, depth, t, dx, 4 * lambda));
    }
    EXPECT_EQ(listTimes(dir).size(), 61u);
}
