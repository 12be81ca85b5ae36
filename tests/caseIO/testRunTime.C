// RunTime (system/controlDict): write times and their folder names, the end time, and the
// keywords it refuses. The clock is driven by hand with a fixed step.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "runTime.H"
#include "testTools.H"

using namespace swf;
namespace fs = std::filesystem;

namespace {

struct Case : swf::test::TempDir
{
    Case() { fs::create_directories(path() / "0"); }
    Dictionary controlDict(const std::string& entries) const
    {
        return Dictionary::parse(entries, (path() / "system" / "controlDict").string());
    }
};

// Runs the clock to the end with step dt; the names of the folders written, in order.
std::vector<std::string> writeNames(RunTime& rt, double dt)
{
    std::vector<std::string> names;
    while (rt.running())
    {
        rt.advance(rt.adjustDeltaT(dt));
        if (rt.writeTime()) names.push_back(rt.timeName());
    }
    return names;
}

std::string fatalMessage(const Case& c, const std::string& entries)
{
    try
    {
        RunTime rt(c.path(), c.controlDict(entries));
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

// timePrecision 1 with writeInterval 0.02 would name 0.12 and 0.14 both "0.1": raised to 2
// before the run, and every name is its time.
TEST(RunTime, precisionRaisedUntilEveryWriteTimeHasItsOwnName)
{
    Case c;
    RunTime rt(c.path(), c.controlDict("endTime 0.2; writeInterval 0.02; timePrecision 1;"));
    EXPECT_EQ(rt.timePrecision(), 2);
    const auto names = writeNames(rt, 0.0005);
    ASSERT_EQ(names.size(), 10u);
    const std::set<std::string> distinct(names.begin(), names.end());
    EXPECT_EQ(distinct.size(), names.size());
    for (std::size_t k = 0; k < names.size(); ++k)
        EXPECT_DOUBLE_EQ(std::strtod(names[k].c_str(), nullptr), 0.02 * double(k + 1));
}

// Far from 0 the names need more digits: 1000.02 apart from 1000.
TEST(RunTime, precisionFollowsTheLargestTime)
{
    Case c;
    RunTime rt(c.path(), c.controlDict("endTime 1000.1; writeInterval 0.02;"));
    EXPECT_EQ(rt.timePrecision(), 6);     // 1000.02 has 6 digits, enough
    RunTime longer(c.path(), c.controlDict("endTime 100000; writeInterval 0.02;"));
    EXPECT_EQ(longer.timePrecision(), 7);  // 99999.98
    // A precision already large enough is kept.
    RunTime given(c.path(), c.controlDict("endTime 1; writeInterval 0.1; timePrecision 9;"));
    EXPECT_EQ(given.timePrecision(), 9);
}

// writeControl timeStep: the write times are not known in advance; the precision rises at
// the write that needs it (step 0.0005 names 0.0015 "0.002" at one digit).
TEST(RunTime, timeStepWritesRaiseThePrecisionAtTheWrite)
{
    Case c;
    RunTime rt(c.path(), c.controlDict("endTime 0.004; writeControl timeStep; writeInterval 1; timePrecision 1;"));
    EXPECT_EQ(rt.timePrecision(), 1);
    const auto names = writeNames(rt, 0.0005);
    ASSERT_EQ(names.size(), 8u);
    EXPECT_EQ(rt.timePrecision(), 2);
    for (std::size_t k = 0; k < names.size(); ++k)
        EXPECT_NEAR(std::strtod(names[k].c_str(), nullptr), 0.0005 * double(k + 1), 1e-12) << names[k];
}

TEST(RunTime, endTimeBeforeTheStartIsAnError)
{
    Case c;
    const std::string m = fatalMessage(c, "endTime -1; writeInterval 0.1;");
    EXPECT_NE(m.find("controlDict:1: keyword 'endTime': must be after startTime 0, found -1"), std::string::npos) << m;
    const std::string atStart = fatalMessage(c, "endTime 0; writeInterval 0.1;");
    EXPECT_NE(atStart.find("nothing would run"), std::string::npos) << atStart;
}

// A restart at or after endTime has nothing to do: not an error, but said.
TEST(RunTime, restartAtEndTimeHasNothingToDo)
{
    Case c;
    fs::create_directories(c.path() / "0.5");
    try
    {
        RunTime rt(c.path(), c.controlDict("startFrom latestTime;\nendTime 0.5; writeInterval 0.1;"));
        FAIL() << "no NothingToDo";
    }
    catch (const NothingToDo& e)
    {
        EXPECT_NE(std::string(e.what()).find("the latest time 0.5"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("controlDict:2): nothing to do"), std::string::npos) << e.what();
    }
    RunTime later(c.path(), c.controlDict("startFrom latestTime;\nendTime 0.6; writeInterval 0.1;"));
    EXPECT_DOUBLE_EQ(later.startTime(), 0.5);
}

TEST(RunTime, unknownAndForeignKeywordsAreRefused)
{
    Case c;
    const std::string typo = fatalMessage(c, "endTime 1;\nwriteIntervall 0.1;");
    EXPECT_NE(typo.find("controlDict:2: unknown keyword 'writeIntervall'"), std::string::npos) << typo;
    EXPECT_NE(typo.find("did you mean 'writeInterval'?"), std::string::npos) << typo;
    const std::string foam = fatalMessage(c, "endTime 1; writeInterval 0.1;\nwriteFormat binary;");
    EXPECT_NE(foam.find("controlDict:2: keyword 'writeFormat': OpenFOAM's writeFormat is not used"), std::string::npos)
        << foam;
    const std::string steps = fatalMessage(c, "endTime 1; writeControl timeStep; writeInterval 0.5;");
    EXPECT_NE(steps.find("whole number"), std::string::npos) << steps;
    const std::string digits = fatalMessage(c, "endTime 1; writeInterval 0.1; timePrecision 18;");
    EXPECT_NE(digits.find("between 1 and 17"), std::string::npos) << digits;
}
