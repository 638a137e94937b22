// The timing helper's statistics on fixed samples and on a fake clock, worked by hand.
#include "lab/timing.hpp"

#include <gtest/gtest.h>

namespace lab {

// Sorted 1 … 10 at ranks 0 … 9, percentile q at rank 9q: p10 at rank 0.9 is 1 + 0.9·(2 − 1) = 1.9,
// the median at rank 4.5 is (5 + 6)/2 = 5.5, p90 at rank 8.1 is 9 + 0.1·(10 − 9) = 9.1.
TEST(LabTiming, PercentilesOfTenSamplesByHand)
{
    const Timing t = summarise({7, 3, 10, 1, 5, 9, 2, 8, 4, 6});
    EXPECT_EQ(t.runs, 10);
    EXPECT_DOUBLE_EQ(t.median_ms, 5.5);
    EXPECT_DOUBLE_EQ(t.p10_ms, 1.9);
    EXPECT_DOUBLE_EQ(t.p90_ms, 9.1);
}

// An odd count has its middle sample as the median; one sample is every percentile.
TEST(LabTiming, OddCountsAndOneSample)
{
    EXPECT_DOUBLE_EQ(summarise({4, 100, 1}).median_ms, 4);
    const Timing one = summarise({2.5});
    EXPECT_DOUBLE_EQ(one.p10_ms, 2.5);
    EXPECT_DOUBLE_EQ(one.p90_ms, 2.5);
    EXPECT_EQ(summarise({}).runs, 0);
}

// A fake clock that each run of the work moves on by the next of `steps` ms.
struct FakeClock {
    std::vector<double> steps;
    std::size_t next = 0;
    double now = 0;
    void run() { now += steps[next++ % steps.size()]; }
};

// With no warm-up, runs are timed until the budget is spent past minRepeats: 10 ms each against
// 35 ms takes four runs (30 is under the budget, 40 is not).
TEST(LabTiming, RunsUntilTheBudgetOnAFakeClock)
{
    FakeClock c{{10}};
    const Timing t = timeRuns([&] { c.run(); }, {.warmup = 0, .minRepeats = 2, .maxRepeats = 100, .budgetMs = 35}, {},
                              [&] { return c.now; });
    EXPECT_EQ(t.runs, 4);
    EXPECT_DOUBLE_EQ(t.median_ms, 10);
}

// Warm-up runs are not counted: 100 ms then 1, 2, 3 gives the median of 1, 2, 3.
TEST(LabTiming, WarmUpIsNotCounted)
{
    FakeClock c{{100, 1, 2, 3}};
    const Timing t =
        timeRuns([&] { c.run(); }, {.warmup = 1, .maxWarmupMs = 1000, .minRepeats = 3, .maxRepeats = 3, .budgetMs = 0},
                 {}, [&] { return c.now; });
    EXPECT_EQ(t.runs, 3);
    EXPECT_DOUBLE_EQ(t.median_ms, 2);
}

// The repeat count bounds the runs whatever the budget, and progress reaches 1.
TEST(LabTiming, RepeatCountAndProgress)
{
    FakeClock c{{1}};
    double last = 0;
    RunControl control{[&](double f) { last = f; }, nullptr};
    const Timing t = timeRuns([&] { c.run(); }, {.warmup = 0, .minRepeats = 1, .maxRepeats = 7, .budgetMs = 1e9},
                              control, [&] { return c.now; });
    EXPECT_EQ(t.runs, 7);
    EXPECT_DOUBLE_EQ(last, 1);
}

// A cancel flag set from the work itself stops at the next run.
TEST(LabTiming, CancelStopsAtTheNextRun)
{
    std::atomic<bool> cancel{false};
    FakeClock c{{1}};
    int runs = 0;
    const Timing t = timeRuns(
        [&] {
            c.run();
            if (++runs == 3) cancel = true;
        },
        {.warmup = 0, .minRepeats = 50, .maxRepeats = 100, .budgetMs = 1e9}, {{}, &cancel}, [&] { return c.now; });
    EXPECT_TRUE(t.cancelled);
    EXPECT_EQ(t.runs, 3);
}

} // namespace lab
