#include "lab/timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace lab {

double steadyMs()
{
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

double percentile(std::vector<double> samples, double q)
{
    if (samples.empty()) return 0;
    std::sort(samples.begin(), samples.end());
    const double rank = q * static_cast<double>(samples.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(rank));
    const std::size_t hi = std::min(lo + 1, samples.size() - 1);
    return samples[lo] + (rank - static_cast<double>(lo)) * (samples[hi] - samples[lo]);
}

Timing summarise(const std::vector<double>& samplesMs)
{
    Timing t;
    t.runs = static_cast<int>(samplesMs.size());
    t.median_ms = percentile(samplesMs, 0.5);
    t.p10_ms = percentile(samplesMs, 0.1);
    t.p90_ms = percentile(samplesMs, 0.9);
    return t;
}

Timing timeRuns(const std::function<void()>& work, const TimingOptions& opt, const RunControl& control,
                const MsClock& clock)
{
    const double warmFrom = clock();
    for (int i = 0; i < opt.warmup && clock() - warmFrom < opt.maxWarmupMs; ++i) {
        if (control.cancelled()) return {.cancelled = true};
        work();
    }
    std::vector<double> samples;
    double spent = 0;
    while (static_cast<int>(samples.size()) < opt.maxRepeats &&
           (static_cast<int>(samples.size()) < opt.minRepeats || spent < opt.budgetMs)) {
        if (control.cancelled()) {
            Timing t = summarise(samples);
            t.cancelled = true;
            return t;
        }
        const double from = clock();
        work();
        samples.push_back(clock() - from);
        spent += samples.back();
        // Whichever bound comes first ends the run; report the nearer of the two.
        const double byCount = static_cast<double>(samples.size()) / opt.maxRepeats;
        const double byBudget = static_cast<int>(samples.size()) < opt.minRepeats
                                    ? static_cast<double>(samples.size()) / opt.minRepeats
                                    : spent / opt.budgetMs;
        control.report(std::min(1.0, std::max(byCount, byBudget)));
    }
    return summarise(samples);
}

} // namespace lab
