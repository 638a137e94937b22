// `cgstep bench --ui`: every step of every lesson drawn as `export` draws it (the same
// MainWindow, offscreen, at 1920×1080), each step timed several times from the engine's run to
// the painted image. Per lesson: the median and the 95th percentile of all its steps' runs and
// the worst step, as a table or as rows of `bench`'s shape (stage "ui", method the lesson).
#pragma once

#include "lab/row.hpp"

#include <QSize>
#include <QString>
#include <QStringList>

#include <vector>

namespace cgstep {

class MainWindow;
struct Lesson;
struct Options;

namespace limits {
constexpr QSize kUiBenchSize{1920, 1080};
constexpr double kUiTargetMs = 16; // issue 11: every step within 16 ms at the 95th percentile
} // namespace limits

// One step's timed runs: the whole run (engine and paint) and the engine's share of it.
struct StepTimes {
    QString id;
    std::vector<double> totalMs, engineMs;
};

struct LessonTimes {
    QString lesson;
    std::vector<StepTimes> steps;
};

// Walks every step of `lesson` in `window`: one run to warm it (the first paint of a step lays
// out its text and fills its caches), then `repeats` timed runs.
LessonTimes timeLessonSteps(MainWindow& window, const Lesson& lesson, int repeats);

// The row of `bench`'s shape: median_ms, p10_ms and p90_ms over every run of every step;
// params steps, runs (per step), p95_ms, worst_step (from 1, the highest median),
// worst_step_ms (its median) and engine_ms (the median of the engine's share); error null,
// error_unit "none".
lab::Row uiRow(const LessonTimes& lesson);
// Every run of every step of all the lessons, as the row "all": no worst step, which the
// lessons' rows name.
lab::Row uiAllRow(const std::vector<LessonTimes>& lessons);
// One line per lesson (and "all" when there are several): steps, median, p95, the worst step,
// and whether the p95 meets the target.
QString uiTable(const std::vector<LessonTimes>& lessons);

// `bench --ui [--json] [--quick] [--lang th|en] [--lesson ID]`, in a QApplication; the exit
// code, *error set when not 0.
int runUiBench(const Options& o, void (*print)(const QString&), QString* error);

} // namespace cgstep
