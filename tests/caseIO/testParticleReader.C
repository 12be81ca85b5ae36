// The particle-file reader against damaged files: truncated at any byte, sizes in the
// header or the block headers made huge, random bytes changed. Each must end in a
// FatalError naming the file (or, where the damage hit only values, a consistent set),
// never a crash, an abort or another exception.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "error.H"
#include "particleIO.H"
#include "testTools.H"

namespace fs = std::filesystem;
using swf::FatalError;
using swf::ParticleSet;

namespace {

ParticleSet someParticles(std::size_t n)
{
    ParticleSet ps;
    ps.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        ps.x[i] = 0.01 * double(i);
        ps.z[i] = 0.003 * double(i % 7);
        ps.rho[i] = 1000 + 0.1 * double(i);
        ps.mass[i] = 0.1;
        ps.id[i] = std::int64_t(i);
        ps.type[i] = std::uint8_t(i % 3);
        ps.bodyId[i] = -1;
    }
    ps.dx = 0.01;
    return ps;
}

// "ok" when read with consistent arrays, "fatal" on a FatalError naming the file;
// anything else fails the test.
std::string readOutcome(const fs::path& file, std::size_t* count = nullptr)
{
    try
    {
        const ParticleSet ps = swf::readParticlesVtp(file);
        const std::size_t n = ps.size();
        EXPECT_TRUE(ps.z.size() == n && ps.u.size() == n && ps.rho.size() == n && ps.id.size() == n
                    && ps.type.size() == n && ps.bodyId.size() == n);
        if (count) *count = n;
        return "ok";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        return "fatal";
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << "a std::exception that is not a FatalError escaped: " << e.what();
        return "other";
    }
}

} // namespace

TEST(ParticleReader, TruncatedFileIsAFatalErrorAtEveryLength)
{
    swf::test::TempDir dir;
    const fs::path good = dir.path() / "good.vtp", cut = dir.path() / "cut.vtp";
    swf::writeParticlesVtp(good, someParticles(200), 0.5);
    const std::string bytes = swf::test::readFile(good);
    const std::size_t dataEnd = bytes.rfind("</AppendedData>");
    ASSERT_NE(dataEnd, std::string::npos);
    for (std::size_t length = 0; length < bytes.size(); length += 1 + length / 40)
    {
        swf::test::writeFile(cut, bytes.substr(0, length));
        std::size_t n = 0;
        const std::string outcome = readOutcome(cut, &n);
        // Only the closing tags may be missing with all the particles still read.
        if (length < dataEnd)
            EXPECT_EQ(outcome, "fatal") << "cut at " << length << " of " << bytes.size();
        else
            EXPECT_TRUE(outcome == "fatal" || (outcome == "ok" && n == 200)) << "cut at " << length;
    }
}

TEST(ParticleReader, HugeStatedSizesAreRefusedBeforeAllocation)
{
    swf::test::TempDir dir;
    const fs::path good = dir.path() / "good.vtp", bad = dir.path() / "bad.vtp";
    swf::writeParticlesVtp(good, someParticles(20), 0);
    const std::string bytes = swf::test::readFile(good);

    // The first array's block header (UInt64 block count, block size, last size): all 0x7f.
    const std::size_t data = bytes.find('_', bytes.find("<AppendedData")) + 1;
    std::string header = bytes;
    for (std::size_t k = 0; k < 24; ++k)
        header[data + k] = '\x7f';
    swf::test::writeFile(bad, header);
    try
    {
        swf::readParticlesVtp(bad);
        ADD_FAILURE() << "no exception";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot read '" + bad.string() + "': the file is damaged or truncated"),
                  std::string::npos) << e.what();
    }
    catch (const std::exception& e)
    {
        ADD_FAILURE() << "not a FatalError: " << e.what();
    }

    // A point count that no file of this size could hold.
    std::string count = bytes;
    const std::size_t at = count.find("NumberOfPoints=\"20\"");
    ASSERT_NE(at, std::string::npos);
    count.replace(at, 19, "NumberOfPoints=\"200000000000000\"");
    swf::test::writeFile(bad, count);
    try
    {
        swf::readParticlesVtp(bad);
        ADD_FAILURE() << "no exception";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("NumberOfPoints=\"200000000000000\""), std::string::npos) << e.what();
    }
}

TEST(ParticleReader, ChangedBytesNeverCrash)
{
    swf::test::TempDir dir;
    const fs::path good = dir.path() / "good.vtp", bad = dir.path() / "bad.vtp";
    swf::writeParticlesVtp(good, someParticles(50), 0.25);
    const std::string bytes = swf::test::readFile(good);
    std::mt19937 rng(2026);
    int fatal = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        std::string damaged = bytes;
        for (int k = 0; k < 1 + int(rng() % 3); ++k)
            damaged[rng() % damaged.size()] = char(rng() % 256);
        swf::test::writeFile(bad, damaged);
        fatal += readOutcome(bad) == "fatal";
    }
    // Most changes hit the compressed data or the XML and are caught.
    EXPECT_GT(fatal, 100);
}

// Damage that made VTK 9.1 itself crash, found by tests/fuzz/fuzzParticleReader.
TEST(ParticleReader, DamageThatCrashesVtkIsRefusedFirst)
{
    swf::test::TempDir dir;
    const fs::path good = dir.path() / "good.vtp", bad = dir.path() / "bad.vtp";
    swf::writeParticlesVtp(good, someParticles(5), 0);
    const std::string bytes = swf::test::readFile(good);
    const auto expectRefused = [&](std::string damaged, const std::string& why) {
        swf::test::writeFile(bad, damaged);
        try
        {
            swf::readParticlesVtp(bad);
            ADD_FAILURE() << "no exception for " << why;
        }
        catch (const FatalError& e)
        {
            EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
        }
    };
    // A type name VTK does not know: it dereferences a null array (SEGV).
    std::string type = bytes;
    type.replace(type.find("type=\"Float64\" Name=\"dx\""), 14, "type=\"Float28\"");
    expectRefused(type, "unknown type \"Float28\"");
    // The white space and '_' before the appended data lost: VTK then reads every block
    // header a byte off, and the sizes it finds there are nonsense (a 2^51-byte vector).
    std::string shifted = bytes;
    const std::size_t underscore = shifted.find('_', shifted.find("<AppendedData"));
    shifted.erase(shifted.find('>', shifted.find("<AppendedData")) + 1, underscore - shifted.find('>', shifted.find("<AppendedData")));
    expectRefused(shifted, "damaged or truncated");
    // No type at all: the same null array.
    std::string untyped = bytes;
    untyped.replace(untyped.find("type=\"Float64\" Name=\"dx\""), 5, "offs=");
    expectRefused(untyped, "an array has no type");
    // An element that is no array where VTK expects arrays: the same null array.
    std::string element = bytes;
    element.replace(element.find("<DataArray type=\"Float64\" Name=\"dx\""), 10, "<DataArtyar");
    expectRefused(element, "unknown element <DataArtyar>");
    // A block size of 0: VTK divides by it (SIGFPE).
    std::string zero = bytes;
    const std::size_t data = zero.find('_', zero.find("<AppendedData")) + 1;
    for (std::size_t k = 8; k < 16; ++k)
        zero[data + k] = '\0';
    expectRefused(zero, "block size of 0");
    // An entity could spell any type name past the check.
    std::string entity = bytes;
    entity.replace(entity.find("type=\"Float64\" Name=\"dx\""), 14, "type=\"Float&#54;4\"");
    expectRefused(entity, "entity reference");
}
