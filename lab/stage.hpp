// What every stage of the Lab takes: whether to run the quick series (cgstep bench --quick, a
// test at a tiny size), how to time, and the progress and cancel of the run around it.
#pragma once

#include "lab/row.hpp"
#include "lab/timing.hpp"

#include <functional>
#include <string>

namespace lab {

struct StageOptions {
    bool quick = false;
    TimingOptions timing;
    RunControl control;
    int tinySize = 0; // > 0: every image of the stage at this size, the smallest cases only (tests)
};

// The timing each mode uses: quick keeps every case to a few runs.
TimingOptions quickTiming();
TimingOptions fullTiming();

// `t` as the row's times.
void setTimes(Row& row, const Timing& t);

// A row for a case not run because it would cost too much in this mode: its times and error are
// NaN and params say at how many polygons the method stops (over_cap).
Row overCap(std::string stage, std::string method, RowParams params, double cap);

// Progress within a stage: case k of n done.
void reportCase(const StageOptions& o, std::size_t done, std::size_t of);

} // namespace lab
