// Particles on disk: .vtp round trip bit for bit, time folders written atomically,
// the .pvd collection, and the errors for missing files and arrays.

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "atomicFile.H"
#include "error.H"
#include "particleIO.H"
#include "timeFolders.H"
#include "testTools.H"

namespace fs = std::filesystem;
using namespace swf;
using swf::test::readFile;
using swf::test::writeFile;

namespace {

// The case folder's name gives the .pvd's name.
struct TempDir : swf::test::TempDir
{
    TempDir() : swf::test::TempDir("myCase") {}
};

// Awkward but normal (no NaN, no subnormal) values: 0.1, 1/3, -0, the largest and
// smallest normal doubles, and random bit patterns of every exponent.
double awkward(std::mt19937_64& rng, std::size_t i)
{
    switch (i % 11)
    {
    case 0: return 0.1;
    case 1: return 1.0 / 3.0;
    case 2: return -0.0;
    case 3: return DBL_MAX;
    case 4: return -DBL_MIN;
    case 5: return DBL_EPSILON;
    case 6: return std::uniform_real_distribution<double>(-10, 10)(rng);
    default:
        while (true)
        {
            const std::uint64_t bits = rng();
            double v;
            std::memcpy(&v, &bits, sizeof v);
            if (std::isnormal(v)) return v;
        }
    }
}

ParticleSet randomParticles(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    ParticleSet ps;
    ps.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        ps.x[i] = awkward(rng, i);
        ps.z[i] = awkward(rng, i + 1);
        ps.u[i] = awkward(rng, i + 2);
        ps.w[i] = awkward(rng, i + 3);
        ps.rho[i] = awkward(rng, i + 4);
        ps.p[i] = awkward(rng, i + 5);
        ps.mass[i] = awkward(rng, i + 6);
        ps.x0[i] = awkward(rng, i + 8);
        ps.z0[i] = awkward(rng, i + 7);
        ps.id[i] = i % 3 == 0 ? std::numeric_limits<std::int64_t>::min() + std::int64_t(i)
                 : i % 3 == 1 ? std::numeric_limits<std::int64_t>::max() - std::int64_t(i)
                              : std::int64_t(rng());
        ps.type[i] = std::uint8_t(rng() % 3);
        ps.bodyId[i] = i % 4 == 0 ? -1 : i % 4 == 1 ? std::numeric_limits<std::int32_t>::min() : std::int32_t(rng());
    }
    ps.bodyNames = {"flap", "floating box", "ünïcode"};
    ps.dx = 0.01 / 3;
    return ps;
}

template<class T>
::testing::AssertionResult sameBits(const char* name, const std::vector<T>& a, const std::vector<T>& b)
{
    if (a.size() != b.size())
        return ::testing::AssertionFailure() << name << ": size " << b.size() << " != " << a.size();
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0)
            return ::testing::AssertionFailure() << name << "[" << i << "] differs: " << +a[i] << " vs " << +b[i];
    return ::testing::AssertionSuccess();
}

void expectIdentical(const ParticleSet& a, const ParticleSet& b)
{
    EXPECT_TRUE(sameBits("x", a.x, b.x));
    EXPECT_TRUE(sameBits("z", a.z, b.z));
    EXPECT_TRUE(sameBits("u", a.u, b.u));
    EXPECT_TRUE(sameBits("w", a.w, b.w));
    EXPECT_TRUE(sameBits("rho", a.rho, b.rho));
    EXPECT_TRUE(sameBits("p", a.p, b.p));
    EXPECT_TRUE(sameBits("mass", a.mass, b.mass));
    EXPECT_TRUE(sameBits("x0", a.x0, b.x0));
    EXPECT_TRUE(sameBits("z0", a.z0, b.z0));
    EXPECT_TRUE(sameBits("id", a.id, b.id));
    EXPECT_TRUE(sameBits("type", a.type, b.type));
    EXPECT_TRUE(sameBits("bodyId", a.bodyId, b.bodyId));
    EXPECT_EQ(a.bodyNames, b.bodyNames);
    EXPECT_EQ(std::memcmp(&a.dx, &b.dx, sizeof(double)), 0) << a.dx << " vs " << b.dx;
}

// The <DataSet .../> lines of a .pvd, in file order.
std::vector<std::string> dataSets(const fs::path& pvd)
{
    std::istringstream is(readFile(pvd));
    std::vector<std::string> lines;
    for (std::string line; std::getline(is, line);)
        if (line.find("<DataSet") != std::string::npos)
        {
            const auto b = line.find_first_not_of(' ');
            lines.push_back(line.substr(b));
        }
    return lines;
}

std::vector<std::string> leftovers(const fs::path& dir)
{
    std::vector<std::string> bad;
    for (const auto& e : fs::recursive_directory_iterator(dir))
    {
        const std::string n = e.path().filename().string();
        if (n.find(".tmp") != std::string::npos || n.find(".old") != std::string::npos) bad.push_back(n);
    }
    return bad;
}

} // namespace

TEST(ParticleIO, vtpRoundTripBitIdentical)
{
    TempDir dir;
    const ParticleSet ps = randomParticles(1237, 20240611);
    const fs::path file = dir.path() / "particles.vtp";
    const double time = 0.1 + 0.2;
    writeParticlesVtp(file, ps, time);

    double t = 0;
    const ParticleSet back = readParticlesVtp(file, &t);
    ASSERT_EQ(back.size(), ps.size());
    expectIdentical(ps, back);
    EXPECT_EQ(std::memcmp(&t, &time, sizeof t), 0) << t;
    EXPECT_TRUE(leftovers(dir.path()).empty());

    // The format ParaView is told about: appended raw binary, zlib, 64-bit headers.
    const std::string text = readFile(file);
    const std::string head = text.substr(0, text.find("<AppendedData"));
    EXPECT_NE(head.find("type=\"PolyData\""), std::string::npos);
    EXPECT_NE(head.find("header_type=\"UInt64\""), std::string::npos);
    EXPECT_NE(head.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_NE(head.find("NumberOfVerts=\"1237\""), std::string::npos);
    for (const char* a : {"Name=\"velocity\" NumberOfComponents=\"3\"", "Float64\" Name=\"rho\"",
                          "Int64\" Name=\"id\"", "UInt8\" Name=\"type\"", "Int32\" Name=\"bodyId\""})
        EXPECT_NE(head.find(a), std::string::npos) << a << "\n" << head;
}

// The high-pass continuity correction's running mean is part of a restart's state: written
// where the set holds it, read back bit for bit, absent (and not held) otherwise.
TEST(ParticleIO, continuityCorrectionMeanRoundTrip)
{
    TempDir dir;
    ParticleSet ps = randomParticles(311, 7);
    const ParticleSet plain = readParticlesVtp((writeParticlesVtp(dir.path() / "a.vtp", ps, 0), dir.path() / "a.vtp"));
    EXPECT_FALSE(plain.holdsContinuityCorrectionMean);
    EXPECT_EQ(readFile(dir.path() / "a.vtp").find("continuityCorrectionMean"), std::string::npos);
    ps.holdContinuityCorrectionMean();
    for (std::size_t i = 0; i < ps.size(); ++i) ps.continuityCorrectionMean[i] = 0.1 * std::sin(double(i)) / 3;
    writeParticlesVtp(dir.path() / "b.vtp", ps, 0);
    const ParticleSet back = readParticlesVtp(dir.path() / "b.vtp");
    ASSERT_TRUE(back.holdsContinuityCorrectionMean);
    EXPECT_TRUE(sameBits("continuityCorrectionMean", ps.continuityCorrectionMean, back.continuityCorrectionMean));
    expectIdentical(ps, back);
    // The parallel index names the array for ParaView when it is held.
    writeParticlesPvtp(dir.path() / "c.pvtp", 2, true);
    EXPECT_NE(readFile(dir.path() / "c.pvtp").find("Name=\"continuityCorrectionMean\""), std::string::npos);
    writeParticlesPvtp(dir.path() / "d.pvtp", 2);
    EXPECT_EQ(readFile(dir.path() / "d.pvtp").find("continuityCorrectionMean"), std::string::npos);
}

TEST(ParticleIO, emptySetRoundTrip)
{
    TempDir dir;
    ParticleSet ps;
    ps.dx = 0.02;
    writeParticlesVtp(dir.path() / "empty.vtp", ps, 0);
    const ParticleSet back = readParticlesVtp(dir.path() / "empty.vtp");
    EXPECT_EQ(back.size(), 0u);
    EXPECT_TRUE(back.bodyNames.empty());
    EXPECT_EQ(back.dx, 0.02);
}

TEST(ParticleIO, timeFoldersAndPvd)
{
    TempDir dir;
    const ParticleSet a = randomParticles(100, 1);
    const ParticleSet b = randomParticles(80, 2);

    writeParticleTime(dir.path(), timeName(0.05), 0.05, b);
    writeParticleTime(dir.path(), timeName(0), 0, a, [](const fs::path& tmp) {
        EXPECT_TRUE(fs::is_regular_file(tmp / "particles.vtp"));
        EXPECT_EQ(tmp.filename().string(), "0" + temporarySuffix());
        fs::create_directories(tmp / "uniform");
        writeFile(tmp / "uniform" / "time", "value 0;\n");
    });
    fs::create_directories(dir.path() / "constant");   // not a time
    fs::create_directories(dir.path() / "0.2");        // a time without particles

    EXPECT_TRUE(leftovers(dir.path()).empty());
    EXPECT_EQ(readFile(dir.path() / "0" / "uniform" / "time"), "value 0;\n");

    updatePvd(dir.path());
    const fs::path pvd = dir.path() / "myCase.pvd";
    ASSERT_TRUE(fs::is_regular_file(pvd));
    const std::string text = readFile(pvd);
    EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos) << text;
    EXPECT_EQ(dataSets(pvd), (std::vector<std::string>{
                                 "<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"0/particles.vtp\"/>",
                                 "<DataSet timestep=\"0.05\" group=\"\" part=\"0\" file=\"0.05/particles.vtp\"/>"}))
        << text;

    double t = -1;
    expectIdentical(a, readParticleTime(dir.path(), "0", &t));
    EXPECT_EQ(t, 0.0);
    expectIdentical(b, readParticleTime(dir.path(), "0.05", &t));
    EXPECT_EQ(t, 0.05);

    // Rewriting a time replaces the whole folder; the pvd still lists it once.
    writeParticleTime(dir.path(), "0", 0, b);
    expectIdentical(b, readParticleTime(dir.path(), "0"));
    EXPECT_FALSE(fs::exists(dir.path() / "0" / "uniform"));
    EXPECT_EQ(dataSets(pvd).size(), 2u);
    EXPECT_TRUE(leftovers(dir.path()).empty());
}

TEST(ParticleIO, pvdNamedAfterCaseEvenForDot)
{
    TempDir dir;
    writeParticleTime(dir.path(), "1", 1, randomParticles(3, 3));
    fs::remove(dir.path() / "myCase.pvd");

    const fs::path cwd = fs::current_path();
    fs::current_path(dir.path());
    updatePvd(".");
    fs::current_path(cwd);
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "myCase.pvd"));
    EXPECT_EQ(dataSets(dir.path() / "myCase.pvd").size(), 1u);
}

TEST(ParticleIO, failedExtraLeavesNoTimeFolder)
{
    TempDir dir;
    EXPECT_THROW(writeParticleTime(dir.path(), "0.1", 0.1, randomParticles(5, 4),
                                   [](const fs::path&) { fatal("cannot write uniform/time"); }),
                 FatalError);
    EXPECT_FALSE(fs::exists(dir.path() / "0.1"));
    EXPECT_TRUE(leftovers(dir.path()).empty());
}

TEST(ParticleIO, missingFileNamed)
{
    TempDir dir;
    const fs::path file = dir.path() / "0.3" / "particles.vtp";
    try
    {
        readParticleTime(dir.path(), "0.3");
        ADD_FAILURE() << "no exception";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot find " + file.string()), std::string::npos) << e.what();
    }
}

TEST(ParticleIO, missingArrayNamed)
{
    TempDir dir;
    const fs::path file = dir.path() / "particles.vtp";
    writeParticlesVtp(file, randomParticles(50, 5), 1.5);

    // Rename the rho array in the XML header (same length: the appended offsets stay right).
    std::string text = readFile(file);
    const auto pos = text.find("Name=\"rho\"");
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, 10, "Name=\"rhX\"");
    writeFile(file, text);
    try
    {
        readParticlesVtp(file);
        ADD_FAILURE() << "no exception";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string() + ": missing point array 'rho'"), std::string::npos)
            << e.what();
    }
}

TEST(ParticleIO, corruptFileThrows)
{
    TempDir dir;
    const fs::path file = dir.path() / "particles.vtp";
    writeFile(file, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><oops\n");
    try
    {
        readParticlesVtp(file);
        ADD_FAILURE() << "no exception";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

// Writes ${SWF_BINARY_DIR}/tests/particleIOcase for readWithVtk.py (ctest runs this test
// as the fixture particleIO_writeCase, then the Python check). The case is built
// elsewhere and swapped in whole, so a concurrent run never sees a half case.
TEST(ParticleIO, writesCaseForVtkReader)
{
    const fs::path tests = fs::path(SWF_BINARY_DIR) / "tests";
    fs::path build = tests / "particleIOcase.build.";
    build += std::to_string(::getpid());
    const fs::path caseDir = build / "particleIOcase";
    fs::remove_all(build);
    fs::create_directories(caseDir);

    const std::size_t n = 517;
    const std::vector<double> times = {0, 0.05, 0.1};
    std::string timeList;
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        ParticleSet ps = randomParticles(n, 100 + k);
        writeParticleTime(caseDir, timeName(times[k]), times[k], ps);
        timeList += " " + timeName(times[k]);
    }
    writeFile(caseDir / "expected.txt", "points " + std::to_string(n) + "\ntimes" + timeList + "\n");
    EXPECT_EQ(dataSets(caseDir / "particleIOcase.pvd").size(), times.size());

    renameFolderAtomically(caseDir, tests / "particleIOcase");
    fs::remove_all(build);
    ASSERT_TRUE(fs::is_regular_file(tests / "particleIOcase" / "particleIOcase.pvd"));
    expectIdentical(randomParticles(n, 101), readParticleTime(tests / "particleIOcase", "0.05"));
}
