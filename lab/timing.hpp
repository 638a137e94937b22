// How long a method takes: a few warm-up runs (caches, page faults, the branch predictor),
// then runs until a time budget or a repeat count is spent, summed up as the median and the
// 10th and 90th percentiles in milliseconds. A progress callback and a cancel flag let the Lab
// window run it on a worker thread behind a progress bar.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

namespace lab {

struct TimingOptions {
    int warmup = 2;           // runs not counted
    double maxWarmupMs = 200; // fewer when they take this long: one slow run has warmed the caches
    int minRepeats = 5;       // counted runs at least, whatever the budget
    int maxRepeats = 200;     // and at most
    double budgetMs = 300;    // stop once the counted runs have taken this long (past minRepeats)
};

struct Timing {
    double median_ms = 0, p10_ms = 0, p90_ms = 0;
    int runs = 0; // counted runs; 0 when cancelled before the first
    bool cancelled = false;
};

// What a long measurement reports to, and listens to, on its way: `progress` gets the fraction
// done (0 … 1) of the current piece of work; `cancel`, when set, stops at the next run.
struct RunControl {
    std::function<void(double fraction)> progress;
    const std::atomic<bool>* cancel = nullptr;
    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
    void report(double fraction) const
    {
        if (progress) progress(fraction);
    }
};

// A clock that reads milliseconds; steadyMs (std::chrono::steady_clock) unless a test fakes it.
using MsClock = std::function<double()>;
double steadyMs();

// Percentile q (0 … 1) of the samples by linear interpolation between the order statistics
// (rank q·(n − 1)), so the median of an even count is the mean of the two middle ones.
double percentile(std::vector<double> samples, double q);
// Median, p10 and p90 of the samples (runs = their count); all 0 for none.
Timing summarise(const std::vector<double>& samplesMs);

// Runs `work` under `opt`, timing each counted run on `clock`.
Timing timeRuns(const std::function<void()>& work, const TimingOptions& opt, const RunControl& control = {},
                const MsClock& clock = steadyMs);

} // namespace lab
