#include "lab/stage.hpp"

#include <limits>

namespace lab {

TimingOptions quickTiming()
{
    return {.warmup = 1, .maxWarmupMs = 50, .minRepeats = 3, .maxRepeats = 30, .budgetMs = 40};
}
TimingOptions fullTiming() { return {}; }

void setTimes(Row& row, const Timing& t)
{
    row.median_ms = t.median_ms;
    row.p10_ms = t.p10_ms;
    row.p90_ms = t.p90_ms;
}

Row overCap(std::string stage, std::string method, RowParams params, double cap)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    params["over_cap"] = cap;
    return {std::move(stage), std::move(method), std::move(params), nan, nan, nan, nan, "not_run"};
}

void reportCase(const StageOptions& o, std::size_t done, std::size_t of)
{
    if (of) o.control.report(static_cast<double>(done) / static_cast<double>(of));
}

} // namespace lab
