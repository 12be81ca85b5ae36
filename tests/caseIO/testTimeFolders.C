// Time folders (names, listing, -time selection), the command line (ArgList) and
// atomic writes.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "argList.H"
#include "atomicFile.H"
#include "error.H"
#include "timeFolders.H"
#include "testTools.H"

namespace fs = std::filesystem;
using namespace swf;
using swf::test::readFile;
using swf::test::TempDir;
using swf::test::writeFile;

namespace {

std::vector<std::string> names(const std::vector<TimeFolder>& times)
{
    std::vector<std::string> n;
    for (const auto& t : times) n.push_back(t.name);
    return n;
}

std::vector<TimeFolder> makeTimes(const std::vector<double>& values)
{
    std::vector<TimeFolder> t;
    for (double v : values) t.push_back({v, timeName(v)});
    return t;
}


// Files in `dir` other than the ones listed.
std::vector<std::string> othersIn(const fs::path& dir, const std::vector<std::string>& expected)
{
    std::vector<std::string> others;
    for (const auto& e : fs::directory_iterator(dir))
    {
        const std::string n = e.path().filename().string();
        if (std::find(expected.begin(), expected.end(), n) == expected.end()) others.push_back(n);
    }
    return others;
}

// argv as the C runtime gives it: mutable strings, null-terminated array.
struct Argv
{
    explicit Argv(std::vector<std::string> args) : strings(std::move(args))
    {
        for (auto& s : strings) pointers.push_back(s.data());
        pointers.push_back(nullptr);
    }
    int argc() const { return int(strings.size()); }
    char** argv() { return pointers.data(); }

    std::vector<std::string> strings;
    std::vector<char*> pointers;
};

} // namespace

// ---------------------------------------------------------------- timeName

TEST(TimeName, generalFormatSixDigits)
{
    EXPECT_EQ(timeName(3 * 0.1), "0.3");          // 0.30000000000000004
    EXPECT_EQ(timeName(1e-5), "1e-05");
    EXPECT_EQ(timeName(100), "100");
    EXPECT_EQ(timeName(2), "2");
    EXPECT_EQ(timeName(0.05 * 7), "0.35");        // 0.35000000000000003
    EXPECT_EQ(timeName(0.05), "0.05");
    EXPECT_EQ(timeName(0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(1234567.0), "1.23457e+06");
}

TEST(TimeName, precision)
{
    EXPECT_EQ(timeName(1.0 / 3, 3), "0.333");
    EXPECT_EQ(timeName(1.0 / 3, 10), "0.3333333333");
    EXPECT_EQ(timeName(0.1 + 0.2, 17), "0.30000000000000004");
}

// ---------------------------------------------------------------- listTimes

TEST(ListTimes, numericFoldersOnlySortedByValue)
{
    TempDir dir;
    for (const char* n : {"0.1", "constant", "1e-05", "0.2.tmp", "0", "system", "0.05.old.123", "2", "10",
                          "nan", "inf", " 1", "0.3x"})
        fs::create_directories(dir.path() / n);
    writeFile(dir.path() / "0.7", "a file, not a time folder\n");

    const auto times = listTimes(dir.path());
    EXPECT_EQ(names(times), (std::vector<std::string>{"0", "1e-05", "0.1", "2", "10"}));
    ASSERT_EQ(times.size(), 5u);
    EXPECT_EQ(times[1].value, 1e-5);
    EXPECT_EQ(times[4].value, 10.0);
}

TEST(ListTimes, missingCaseThrows)
{
    EXPECT_THROW(listTimes("/nonexistent/swf/case"), FatalError);
}

// ---------------------------------------------------------------- TimeSelection

TEST(TimeSelection, emptyMeansAll)
{
    const auto times = makeTimes({0, 0.1, 0.2, 0.3});
    EXPECT_EQ(names(TimeSelection{}.select(times)), names(times));
}

TEST(TimeSelection, ranges)
{
    const auto times = makeTimes({0, 0.1, 0.2, 0.3, 0.4, 1, 2});
    auto sel = [&](const std::string& r) { return names(TimeSelection{r}.select(times)); };
    using V = std::vector<std::string>;
    EXPECT_EQ(sel("0.1:0.3"), (V{"0.1", "0.2", "0.3"}));              // inclusive both ends
    EXPECT_EQ(sel("0.2"), (V{"0.2"}));
    EXPECT_EQ(sel(":0.1"), (V{"0", "0.1"}));
    EXPECT_EQ(sel("1:"), (V{"1", "2"}));
    EXPECT_EQ(sel("0.1:0.2,1,2:"), (V{"0.1", "0.2", "1", "2"}));
    EXPECT_EQ(sel(" 0.3 , 0.4 "), (V{"0.3", "0.4"}));
    EXPECT_EQ(sel("0.3000000000000001"), (V{"0.3"}));                 // relative tolerance
    EXPECT_EQ(sel("0.31"), V{});                                       // not a time: empty
    EXPECT_EQ(sel("0.25:0.35"), (V{"0.3"}));
    // the folder of 3*0.1 is named "0.3" and found by "0.3" and by 3*0.1
    EXPECT_EQ(names(TimeSelection{"0.30000000000000004"}.select(makeTimes({0.3}))), (V{"0.3"}));
}

TEST(TimeSelection, latestTimeAndNoZero)
{
    const auto times = makeTimes({0, 0.1, 0.2});
    using V = std::vector<std::string>;

    TimeSelection latest;
    latest.latestTime = true;
    EXPECT_EQ(names(latest.select(times)), (V{"0.2"}));

    TimeSelection noZero;
    noZero.noZero = true;
    EXPECT_EQ(names(noZero.select(times)), (V{"0.1", "0.2"}));

    // -time and -latestTime add up, as in OpenFOAM
    TimeSelection both{"0", true, false};
    EXPECT_EQ(names(both.select(times)), (V{"0", "0.2"}));

    // -noZero excludes 0 even when -time or -latestTime names it
    TimeSelection zeroRange{"0:0.1", false, true};
    EXPECT_EQ(names(zeroRange.select(times)), (V{"0.1"}));
    TimeSelection onlyZero{"", true, true};
    EXPECT_EQ(names(onlyZero.select(makeTimes({0}))), V{});

    EXPECT_TRUE(latest.select({}).empty());
}

TEST(TimeSelection, malformedThrowsWithExpectedForm)
{
    const auto times = makeTimes({0, 1});
    for (const char* bad : {"0.x:1", "a", "1:2:3", ":", "0,,1", "1,", "2:1", "0;1"})
    {
        try
        {
            TimeSelection{bad}.select(times);
            ADD_FAILURE() << "no error for '" << bad << "'";
        }
        catch (const FatalError& e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find("-time"), std::string::npos) << m;
            EXPECT_NE(m.find(std::string("'") + bad + "'"), std::string::npos) << m;
            EXPECT_NE(m.find("0:1"), std::string::npos) << "message should show the expected form: " << m;
        }
    }
}

// ---------------------------------------------------------------- ArgList

TEST(ArgList, caseTimeOptions)
{
    TempDir dir;
    ArgList args("testApp", "Does nothing.");
    args.withTimeSelection();
    Argv a({"testApp", "-case", dir.path().string(), "-latestTime", "-time", "0:1,2", "-noZero"});
    args.parse(a.argc(), a.argv());

    EXPECT_EQ(args.caseDir(), dir.path());
    EXPECT_EQ(args.timeSelection().ranges, "0:1,2");
    EXPECT_TRUE(args.timeSelection().latestTime);
    EXPECT_TRUE(args.timeSelection().noZero);
    EXPECT_TRUE(args.found("latestTime"));
    EXPECT_FALSE(args.found("help"));
}

TEST(ArgList, defaultsAndDoubleDash)
{
    ArgList defaults("testApp", "");
    defaults.withTimeSelection();
    Argv none({"testApp"});
    defaults.parse(none.argc(), none.argv());
    EXPECT_EQ(defaults.caseDir(), fs::path("."));
    EXPECT_EQ(defaults.timeSelection().ranges, "");
    EXPECT_FALSE(defaults.timeSelection().latestTime);
    EXPECT_FALSE(defaults.timeSelection().noZero);
    EXPECT_FALSE(defaults.found("latestTime"));

    TempDir dir;
    ArgList args("testApp", "");
    args.withTimeSelection();
    Argv a({"testApp", "--case", dir.path().string(), "--time=0.5"});
    args.parse(a.argc(), a.argv());
    EXPECT_EQ(args.caseDir(), dir.path());
    EXPECT_EQ(args.timeSelection().ranges, "0.5");
}

TEST(ArgList, applicationOptionsAndPositionals)
{
    ArgList args("waveEnergy", "Energy of a wave record.");
    args.addOptions()("depth", boost::program_options::value<double>()->default_value(0.5), "Water depth [m]")(
        "verbose", "Say more");
    args.addPositional("input", "probe file", 1).addPositional("more", "other files", -1);
    Argv a({"waveEnergy", "probes.dat", "-depth", "0.7", "b.dat", "c.dat", "-verbose"});
    args.parse(a.argc(), a.argv());

    EXPECT_DOUBLE_EQ(args.get<double>("depth"), 0.7);
    EXPECT_TRUE(args.found("verbose"));
    EXPECT_EQ(args.positional("input"), (std::vector<std::string>{"probes.dat"}));
    EXPECT_EQ(args.positional("more"), (std::vector<std::string>{"b.dat", "c.dat"}));
    EXPECT_TRUE(args.positional("nothing").empty());
}

TEST(ArgList, timeOptionsOnlyWhenAsked)
{
    ArgList args("testApp", "");
    Argv a({"testApp", "-latestTime"});
    EXPECT_EXIT(args.parse(a.argc(), a.argv()), ::testing::ExitedWithCode(1), "unknown option '-latestTime'");
}

TEST(ArgList, helpPrintsUsageAndExitsZero)
{
    ArgList args("testApp", "Computes the answer.");
    args.withTimeSelection();
    args.addOptions()("depth", boost::program_options::value<double>(), "Water depth [m]");
    args.addPositional("input", "probe file");
    Argv a({"testApp", "-help"});
    // Death tests see stderr only: send the usage there, in the child.
    EXPECT_EXIT(
        {
            std::cout.rdbuf(std::cerr.rdbuf());
            args.parse(a.argc(), a.argv());
        },
        ::testing::ExitedWithCode(0),
        "Usage: testApp \\[OPTIONS\\] <input>.*Computes the answer\\..*probe file.*-case <dir>.*-latestTime.*"
        "-noZero.*-depth <arg>.*Water depth");
}

TEST(ArgList, unknownOptionSuggestsNearest)
{
    ArgList args("testApp", "");
    args.withTimeSelection();
    Argv a({"testApp", "-lateTime"});
    EXPECT_EXIT(args.parse(a.argc(), a.argv()), ::testing::ExitedWithCode(1),
                "testApp: unknown option '-lateTime'; did you mean '-latestTime'\\?.*Usage: testApp");

    Argv b({"testApp", "--noZro"});
    EXPECT_EXIT(args.parse(b.argc(), b.argv()), ::testing::ExitedWithCode(1),
                "unknown option '--noZro'; did you mean '-noZero'\\?");
}

TEST(ArgList, missingCaseDirectory)
{
    ArgList args("testApp", "");
    Argv a({"testApp", "-case", "/nonexistent/swfCase"});
    EXPECT_EXIT(args.parse(a.argc(), a.argv()), ::testing::ExitedWithCode(1),
                "cannot open case directory '/nonexistent/swfCase'");
}

TEST(ArgList, malformedTimeStopsAtParse)
{
    ArgList args("testApp", "");
    args.withTimeSelection();
    Argv a({"testApp", "-time", "0.x:1"});
    EXPECT_EXIT(args.parse(a.argc(), a.argv()), ::testing::ExitedWithCode(1), "cannot read '0.x:1'");
    Argv b({"testApp", "-time"});
    EXPECT_EXIT(args.parse(b.argc(), b.argv()), ::testing::ExitedWithCode(1), "testApp: .*time");
}

TEST(ArgList, banner)
{
    TempDir dir;
    ArgList args("testApp", "");
    Argv a({"testApp", "-case", dir.path().string()});
    args.parse(a.argc(), a.argv());
    std::ostringstream os;
    args.printBanner(os);
    const std::string b = os.str();
    EXPECT_NE(b.find("testApp"), std::string::npos) << b;
    EXPECT_NE(b.find("Case   : " + fs::canonical(dir.path()).string() + "\n"), std::string::npos) << b;
    EXPECT_NE(b.find("Host   : "), std::string::npos) << b;
    EXPECT_NE(b.find("Date   : "), std::string::npos) << b;
    EXPECT_NE(b.find("Time   : "), std::string::npos) << b;
    EXPECT_NE(b.find("nThreads : "), std::string::npos) << b;
}

// ---------------------------------------------------------------- atomic writes

TEST(AtomicFile, replacesTarget)
{
    TempDir dir;
    const fs::path target = dir.path() / "controlDict";
    writeFile(target, "old\n");
    writeAtomically(target, [](std::ostream& os) { os << "new\n"; });
    EXPECT_EQ(readFile(target), "new\n");
    EXPECT_TRUE(othersIn(dir.path(), {"controlDict"}).empty());

    writeAtomically(dir.path() / "fresh", [](std::ostream& os) { os << "x"; });
    EXPECT_EQ(readFile(dir.path() / "fresh"), "x");
}

TEST(AtomicFile, targetUnchangedWhenWriteThrows)
{
    TempDir dir;
    const fs::path target = dir.path() / "data";
    writeFile(target, "precious\n");

    try
    {
        writeAtomically(target, [](std::ostream& os) {
            os << "half of the new cont";
            throw std::runtime_error("disk on fire");
        });
        ADD_FAILURE() << "no exception";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find(target.string()), std::string::npos) << m;
        EXPECT_NE(m.find("disk on fire"), std::string::npos) << m;
    }
    EXPECT_EQ(readFile(target), "precious\n");
    EXPECT_TRUE(othersIn(dir.path(), {"data"}).empty()) << "temporary left behind";

    // a FatalError from the callback passes through unchanged
    EXPECT_THROW(writeAtomically(target, [](std::ostream&) { fatal("bad value"); }), FatalError);
    EXPECT_EQ(readFile(target), "precious\n");
    EXPECT_TRUE(othersIn(dir.path(), {"data"}).empty());
}

TEST(AtomicFile, unwritableTargetNamesIt)
{
    try
    {
        writeAtomically("/nonexistent/folder/file", [](std::ostream& os) { os << "x"; });
        ADD_FAILURE() << "no exception";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/folder/file"), std::string::npos) << e.what();
    }
}

TEST(AtomicFile, renameFolderReplacesWholeFolder)
{
    TempDir dir;
    const fs::path target = dir.path() / "0.1";
    fs::create_directories(target);
    writeFile(target / "stale", "old\n");

    const fs::path tmp = dir.path() / "0.1.tmp";
    fs::create_directories(tmp / "uniform");
    writeFile(tmp / "particles.vtp", "new\n");
    writeFile(tmp / "uniform" / "time", "t\n");
    renameFolderAtomically(tmp, target);

    EXPECT_FALSE(fs::exists(target / "stale"));
    EXPECT_EQ(readFile(target / "particles.vtp"), "new\n");
    EXPECT_EQ(readFile(target / "uniform" / "time"), "t\n");
    EXPECT_TRUE(othersIn(dir.path(), {"0.1"}).empty()) << "tmp or old folder left behind";

    // into a fresh place
    fs::create_directories(dir.path() / "b.tmp");
    renameFolderAtomically(dir.path() / "b.tmp", dir.path() / "b");
    EXPECT_TRUE(fs::is_directory(dir.path() / "b"));
    EXPECT_FALSE(fs::exists(dir.path() / "b.tmp"));

    EXPECT_THROW(renameFolderAtomically(dir.path() / "missing.tmp", dir.path() / "c"), FatalError);
}
