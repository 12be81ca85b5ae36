// The solver's thread count adapted to the machine's load (adaptiveThreads.H), on a
// model machine whose step time is a function of the thread count and of time. No
// clock and no threads: each step "takes" the model's time.

#include <gtest/gtest.h>

#include <functional>

#include "adaptiveThreads.H"

using namespace swf;

namespace {

// Runs `seconds` of simulated wall time; the step time on t threads at time s is
// stepTime(t, s). Returns the wall time the run took.
double run(AdaptiveThreads& a, double seconds, const std::function<double(int, double)>& stepTime, double start = 0)
{
    double s = start;
    while (s < start + seconds)
    {
        const double dt = stepTime(a.threads(), s);
        a.record(dt);
        s += dt;
    }
    return s - start;
}

double fraction(const AdaptiveThreads& a, int t)
{
    long total = 0;
    for (long n : a.stepsOn()) total += n;
    return double(a.stepsOn()[std::size_t(t)]) / double(total);
}

} // namespace

// The 2-core tutorial case with another process on a core: 6.4 ms per step on 2 threads,
// 6.0 on 1 (bench/busyCore.sh). The run moves to one thread at its first probe.
TEST(AdaptiveThreads, oneCoreBusyMovesToOneThread)
{
    AdaptiveThreads a(2);
    run(a, 30.0, [](int t, double) { return t == 2 ? 6.4e-3 : 6.0e-3; });
    EXPECT_EQ(a.chosen(), 1);
    EXPECT_EQ(a.adoptions(), 1);
    EXPECT_GT(fraction(a, 1), 0.95);
    EXPECT_NE(a.lastChange().find("threads 2 -> 1"), std::string::npos) << a.lastChange();
}

// An idle machine: 2 threads take 0.6 of one thread's time. The run stays on 2, and the
// probes on one thread back off so that they take under 1 % of the steps of a 10-minute run.
TEST(AdaptiveThreads, idleMachineKeepsAllThreadsAndProbesRarely)
{
    AdaptiveThreads a(2);
    const double wall = run(a, 600.0, [](int t, double) { return t == 2 ? 3.6e-3 : 6.0e-3; });
    EXPECT_EQ(a.chosen(), 2);
    EXPECT_EQ(a.adoptions(), 0);
    EXPECT_LT(fraction(a, 1), 0.01);
    // Probes at 1, 2, 4, ... 32 s and then every 60 s of step time: about 16 in 600 s.
    EXPECT_GE(a.probes(), 10);
    EXPECT_LE(a.probes(), 20);
    // What the probes cost: the wall time against 2 threads throughout.
    const long steps = a.stepsOn()[1] + a.stepsOn()[2];
    EXPECT_LT(wall / (double(steps) * 3.6e-3) - 1.0, 0.01);
}

// The other process stops at 40 s: the run goes back to 2 threads within the longest
// probe interval (60 s of step time) and a few windows.
TEST(AdaptiveThreads, returnsToAllThreadsWhenTheLoadEnds)
{
    AdaptiveThreads a(2);
    auto machine = [](int t, double s) { return s < 40.0 ? (t == 2 ? 6.4e-3 : 6.0e-3) : (t == 2 ? 3.6e-3 : 6.0e-3); };
    run(a, 40.0, machine);
    ASSERT_EQ(a.chosen(), 1);
    run(a, 65.0, machine, 40.0);
    EXPECT_EQ(a.chosen(), 2);
    EXPECT_EQ(a.adoptions(), 2);
    EXPECT_NE(a.lastChange().find("threads 1 -> 2"), std::string::npos) << a.lastChange();
}

// Equal times (within the 3 % the probe must gain): no change, however long the run.
TEST(AdaptiveThreads, noChangeWithoutAGain)
{
    AdaptiveThreads a(2);
    run(a, 300.0, [](int t, double) { return t == 2 ? 5.0e-3 : 4.9e-3; });
    EXPECT_EQ(a.chosen(), 2);
    EXPECT_EQ(a.adoptions(), 0);
    EXPECT_GT(a.probes(), 0);
}

// Four cores, one busy: 3 threads are the fastest; the run walks down to 3 and stays.
TEST(AdaptiveThreads, settlesOnTheFastestCount)
{
    AdaptiveThreads a(4);
    run(a, 120.0, [](int t, double) {
        switch (t)
        {
        case 4: return 10e-3;
        case 3: return 7e-3;
        case 2: return 9e-3;
        default: return 16e-3;
        }
    });
    EXPECT_EQ(a.chosen(), 3);
    EXPECT_GT(fraction(a, 3), 0.9);
}

// One thread: nothing to adapt, no probe.
TEST(AdaptiveThreads, oneThreadNeverProbes)
{
    AdaptiveThreads a(1);
    run(a, 10.0, [](int, double) { return 1e-3; });
    EXPECT_EQ(a.threads(), 1);
    EXPECT_EQ(a.probes(), 0);
}
