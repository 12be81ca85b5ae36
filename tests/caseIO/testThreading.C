// -threads N (ArgList) and the thread summary of the banner (threading.H). The wait
// policy and its restart are checked on an application by threadDefaults.sh.

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "argList.H"
#include "threading.H"
#include "testTools.H"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace swf;
using swf::test::TempDir;

namespace {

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

#ifdef _OPENMP
TEST(Threading, threadsOptionWinsOverTheEnvironment)
{
    // With OMP_NUM_THREADS set too, the count and the banner follow -threads.
    ::setenv("OMP_NUM_THREADS", "2", 1);
    TempDir dir;
    ArgList args("testApp", "");
    Argv a({"testApp", "-case", dir.path().string(), "-threads", "3"});
    args.parse(a.argc(), a.argv());
    EXPECT_EQ(args.get<int>("threads"), 3);
    EXPECT_EQ(threadCount(), 3);
    int inRegion = 0;
#pragma omp parallel
#pragma omp single
    inRegion = omp_get_num_threads();
    EXPECT_EQ(inRegion, 3);
    EXPECT_EQ(threadSummary().rfind("3 (-threads)", 0), 0u) << threadSummary();
}
#endif

TEST(Threading, threadsOptionTakesAnEqualsSignAndTwoDashes)
{
    TempDir dir;
    ArgList args("testApp", "");
    Argv a({"testApp", "--threads=2", "-case", dir.path().string()});
    args.parse(a.argc(), a.argv());
    EXPECT_EQ(args.get<int>("threads"), 2);
#ifdef _OPENMP
    EXPECT_EQ(threadCount(), 2);
#endif
}

TEST(Threading, badThreadCountsStopAtParse)
{
    ArgList args("testApp", "");
    Argv zero({"testApp", "-threads", "0"});
    EXPECT_EXIT(args.parse(zero.argc(), zero.argv()), ::testing::ExitedWithCode(1),
                "testApp: -threads needs a positive number of threads, not 0");
    Argv negative({"testApp", "-threads", "-2"});
    EXPECT_EXIT(args.parse(negative.argc(), negative.argv()), ::testing::ExitedWithCode(1), "testApp: .*threads");
    Argv word({"testApp", "-threads", "two"});
    EXPECT_EXIT(args.parse(word.argc(), word.argv()), ::testing::ExitedWithCode(1), "testApp: .*threads.*");
    Argv missing({"testApp", "-threads"});
    EXPECT_EXIT(args.parse(missing.argc(), missing.argv()), ::testing::ExitedWithCode(1), "testApp: .*threads");
}

TEST(Threading, bannerNamesTheSourceOfTheThreadCount)
{
    ::unsetenv("GOMP_SPINCOUNT");
    ::setenv("OMP_WAIT_POLICY", "active", 1);
    TempDir dir;
    ArgList args("testApp", "");
    Argv a({"testApp", "-case", dir.path().string(), "-threads", "2"});
    args.parse(a.argc(), a.argv());
    std::ostringstream os;
    args.printBanner(os);
#ifdef _OPENMP
    EXPECT_NE(os.str().find("nThreads : 2 (-threads), wait policy active (OMP_WAIT_POLICY)\n"), std::string::npos)
        << os.str();
#else
    EXPECT_NE(os.str().find("nThreads : 1 (OpenMP not compiled in)\n"), std::string::npos) << os.str();
#endif
    ::unsetenv("OMP_WAIT_POLICY");
}
