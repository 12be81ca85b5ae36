// probeWaves on synthetic particle sets: a flat surface, a sloping one, and the checks of
// its input; and that it gives exactly swf::SurfaceElevation (the solver's waveGauges).

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "applicationTestTools.H"
#include "dictionary.H"
#include "sphSchemes.H"
#include "surfaceElevation.H"

using namespace swf;
using namespace swf::test;

namespace {

constexpr double dx = 0.01, rho0 = 1000;

// Fluid filling 0 <= x < length below z = surface(x): every lattice point
// ((i + 1/2) dx, (j + 1/2) dx) under the surface, mass rho dx^2, plus 4 rows of bottom wall.
// columnAligned: each column's lattice hangs from the surface instead (top particle dx/2
// below it), so its cells end exactly at the surface: a slope without the lattice's staircase.
template<class F>
ParticleSet fillBelow(double length, F surface, bool columnAligned = false)
{
    ParticleSet P;
    P.dx = dx;
    const long nx = std::lround(length / dx);
    for (long i = 0; i < nx; ++i)
    {
        const double x = (double(i) + 0.5) * dx;
        for (long j = 0; (double(j) + 0.5) * dx < surface(x); ++j)
        {
            const double z = columnAligned ? surface(x) - (double(j) + 0.5) * dx : (double(j) + 0.5) * dx;
            const std::size_t k = P.add(x, z, ParticleType::fluid);
            P.rho[k] = rho0;
            P.mass[k] = rho0 * dx * dx;
        }
        for (long j = 1; j <= 4; ++j)
        {
            const std::size_t k = P.add(x, -(double(j) - 0.5) * dx, ParticleType::wall);
            P.rho[k] = rho0;
            P.mass[k] = rho0 * dx * dx;
        }
    }
    return P;
}

// Rows of "time eta0 eta1 ..." of a table on stdout.
std::vector<std::vector<double>> tableRows(const std::string& text)
{
    std::vector<std::vector<double>> rows;
    std::istringstream is(text);
    for (std::string line; std::getline(is, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::vector<double> v;
        for (double x; ls >> x;) v.push_back(x);
        rows.push_back(v);
    }
    return rows;
}

fs::path particleCase(const std::string& name, const ParticleSet& P, double waterDepth)
{
    const fs::path dir = freshCase(name);
    writeTankFiles(dir, waterDepth, 0.1 * waterDepth, waterDepth);
    writeParticleTime(dir, "0.5", 0.5, P);
    return dir;
}

std::string gaugeList(const std::vector<double>& x)
{
    std::ostringstream os;
    os.precision(12);
    for (double v : x) os << v << ' ';
    return os.str();
}

} // namespace

// The lattice's surface is the top of its top cells: the flat fluid of rows below level L
// (top particles at L - dx/2) has the SPH fraction 1/2 at L.
TEST(ProbeWaves, flatSurfaceAtTheKnownLevel)
{
    // Rows j = 0 .. 29 (centres (j + 1/2) dx below 0.3025): the cells end at 30 dx = 0.30.
    const double swl = 0.29, known = 0.30 - swl;
    const ParticleSet P = fillBelow(1.0, [&](double) { return 0.3025; });
    const fs::path dir = particleCase("probeFlat", P, swl);
    const std::vector<double> x = {0.2, 0.43, 0.5, 0.8};
    const RunResult r = runApp("probeWaves", "-case '" + dir.string() + "' -x '" + gaugeList(x) + "' -stdout", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("stillWaterLevel 0.29 m (constant/waveProperties wavemaker.waterDepth)"), std::string::npos) << r.err;
    const auto rows = tableRows(r.out);
    ASSERT_EQ(rows.size(), 1u);
    ASSERT_EQ(rows[0].size(), 1 + x.size());
    EXPECT_DOUBLE_EQ(rows[0][0], 0.5);
    for (std::size_t g = 0; g < x.size(); ++g) EXPECT_NEAR(rows[0][1 + g], known, dx / 10) << "gauge " << g;
}

// A surface z = 0.2 + 0.2 x, each column's particles spaced dx downwards from it (a plain
// lattice would be a staircase of treads 5 dx long, which the kernel, 4 dx wide, follows).
TEST(ProbeWaves, slopingSurfaceFollowsTheLine)
{
    const double swl = 0.25;
    auto line = [](double x) { return 0.2 + 0.2 * x; };
    const ParticleSet P = fillBelow(1.0, line, true);
    const fs::path dir = particleCase("probeSlope", P, swl);
    std::vector<double> x;
    for (double xg = 0.1; xg <= 0.9 + 1e-9; xg += 0.0137) x.push_back(xg);
    const RunResult r = runApp("probeWaves", "-case '" + dir.string() + "' -x '" + gaugeList(x) + "' -o -", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = tableRows(r.out);
    ASSERT_EQ(rows.size(), 1u);
    // Away from the ends (x in 0.1 .. 0.9 of a 1 m tank): the 1/2 level of a linear surface is the line.
    for (std::size_t g = 0; g < x.size(); ++g)
        EXPECT_NEAR(rows[0][1 + g] + swl, line(x[g]), dx / 10) << "x = " << x[g];
}

// The same numbers as swf::SurfaceElevation with the case's kernel and h = ratio dx, i.e. as
// the solver's waveGauges; written with 8 digits.
TEST(ProbeWaves, equalsSurfaceElevationOfTheSolver)
{
    const double swl = 0.25, k = 2 * M_PI / 0.5;
    const ParticleSet P = fillBelow(1.0, [&](double x) { return swl + 0.02 * std::cos(k * x); }, true);
    const fs::path dir = particleCase("probeSame", P, swl);
    // Gauges from system/controlDict's first waveGauges (with its own stillWaterLevel).
    writeText(dir / "system" / "controlDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
              "functions\n{\n    other { type somethingElse; }\n    gauges\n    {\n        type waveGauges;\n"
              "        x (0.3);\n        line { start 0.4; end 0.6; nPoints 3; }\n        stillWaterLevel 0.24;\n"
              "        sampleInterval 0.01;\n    }\n}\n");
    const RunResult r = runApp("probeWaves", "-case '" + dir.string() + "'", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path out = dir / "postProcessing" / "probeWaves" / "0.5" / "surfaceElevation.dat";
    ASSERT_TRUE(fs::exists(out)) << r.out;
    const std::string text = readText(out);
    EXPECT_EQ(text.find("# Surface elevation eta = z* - 0.24 [m]"), 0u) << text;
    EXPECT_NE(text.find("# Gauge 3 (0.6 0 0)\n# Time  eta0  eta1  eta2  eta3\n"), std::string::npos) << text;

    const SphSchemes schemes = SphSchemes::read(Dictionary::read(dir / "system" / "sphSchemes"));
    const SurfaceElevation reference(makeKernel(schemes, schemes.smoothingLengthRatio * dx), dx, 0.24);
    const std::vector<double> expected = reference.elevations(P, {0.3, 0.4, 0.5, 0.6});
    const auto rows = tableRows(text);
    ASSERT_EQ(rows.size(), 1u);
    for (std::size_t g = 0; g < expected.size(); ++g)
        EXPECT_NEAR(rows[0][1 + g], expected[g], 1e-9) << "gauge " << g;
    // And the surface is the cosine's (a check of the case, to dx/5 at this coarse spacing).
    for (std::size_t g = 0; g < expected.size(); ++g)
        EXPECT_NEAR(expected[g] + 0.24, swl + 0.02 * std::cos(k * (0.3 + 0.1 * double(g))), dx / 5);
}

TEST(ProbeWaves, aGaugeWithoutWaterIsAnError)
{
    const ParticleSet P = fillBelow(0.5, [](double) { return 0.2; });
    const fs::path dir = particleCase("probeDry", P, 0.2);
    const RunResult r = runApp("probeWaves", "-case '" + dir.string() + "' -x '0.2 0.9'", dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("gauge 1 at x = 0.9 m does not stand over the water; valid: 0 <= x <= 0.5 m"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "postProcessing" / "probeWaves"));
}

TEST(ProbeWaves, gaugeSourcesAndTimeSelection)
{
    const ParticleSet P = fillBelow(0.5, [](double) { return 0.2; });
    const fs::path dir = particleCase("probeDict", P, 0.2);
    writeParticleTime(dir, "1", 1.0, P);
    // An initial state as blockParticles writes it: no mass, no density.
    ParticleSet initial = P;
    for (std::size_t i = 0; i < initial.size(); ++i) initial.mass[i] = initial.rho[i] = 0;
    writeParticleTime(dir, "0", 0.0, initial);
    writeText(dir / "system" / "probeWavesDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object probeWavesDict; }\n"
              "line { start 0.1; end 0.3; nPoints 2; }\n");
    RunResult r = runApp("probeWaves", "-case '" + dir.string() + "' -stdout", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("Skipping time 0: the particles have no mass and density yet"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("probeWavesDict"), std::string::npos);
    auto rows = tableRows(r.out);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_DOUBLE_EQ(rows[1][0], 1.0);
    EXPECT_EQ(rows[0].size(), 3u);

    r = runApp("probeWaves", "-case '" + dir.string() + "' -latestTime -stdout", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    rows = tableRows(r.out);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_DOUBLE_EQ(rows[0][0], 1.0);

    // -dict with an unknown keyword names it.
    writeText(dir / "system" / "myGauges", "x (0.2);\nstilWaterLevel 0.1;\n");
    r = runApp("probeWaves", "-case '" + dir.string() + "' -dict system/myGauges -stdout", dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("stilWaterLevel"), std::string::npos) << r.err;

    r = runApp("probeWaves", "-case '" + dir.string() + "' -x '0.2 abc'", dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("-x: 'abc' is not a number"), std::string::npos) << r.err;
}
