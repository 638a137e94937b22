// bench --ui's rows and table from runs made up here: the pooled percentiles, the worst step by
// its median, the row "all" without one, and the verdict against 16 ms. Nothing is timed.
#include "cli/ui_bench.hpp"

#include <QStringList>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using cgstep::LessonTimes;
using cgstep::StepTimes;

// Two steps of four runs each; "slow" has the higher median but not the slowest run.
LessonTimes twoSteps()
{
    return {"L01", {{"fast", {1, 2, 3, 40}, {0.5, 0.5, 0.5, 0.5}}, {"slow", {10, 11, 12, 13}, {1, 1, 1, 1}}}};
}

} // namespace

TEST(UiRows, ARowPoolsEveryRunOfEveryStep)
{
    const lab::Row r = cgstep::uiRow(twoSteps());
    EXPECT_EQ(r.stage, "ui");
    EXPECT_EQ(r.method, "L01");
    // The eight runs sorted: 1 2 3 10 11 12 13 40.
    EXPECT_DOUBLE_EQ(r.median_ms, 10.5);
    EXPECT_DOUBLE_EQ(r.params.at("p95_ms"), 13 + 0.65 * 27);
    EXPECT_DOUBLE_EQ(r.params.at("steps"), 2);
    EXPECT_DOUBLE_EQ(r.params.at("runs"), 4);
    EXPECT_DOUBLE_EQ(r.params.at("engine_ms"), 0.75);
    EXPECT_TRUE(std::isnan(r.error));
    EXPECT_EQ(r.error_unit, "none");
}

TEST(UiRows, TheWorstStepIsTheOneOfHighestMedian)
{
    const lab::Row r = cgstep::uiRow(twoSteps());
    EXPECT_DOUBLE_EQ(r.params.at("worst_step"), 2);
    EXPECT_DOUBLE_EQ(r.params.at("worst_step_ms"), 11.5);
}

TEST(UiRows, TheRowAllPoolsTheLessonsAndNamesNoWorstStep)
{
    LessonTimes other = twoSteps();
    other.lesson = "L02";
    const lab::Row all = cgstep::uiAllRow({twoSteps(), other});
    EXPECT_EQ(all.method, "all");
    EXPECT_DOUBLE_EQ(all.params.at("steps"), 4);
    EXPECT_DOUBLE_EQ(all.median_ms, 10.5);
    EXPECT_EQ(all.params.count("worst_step"), 0u);
}

TEST(UiRows, TheTableSaysWhichLessonsMeetTheTarget)
{
    const LessonTimes quick{"L03", {{"only", {5, 6, 7}, {1, 1, 1}}}};
    const QStringList lines = cgstep::uiTable({twoSteps(), quick}).split(u'\n', Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 4); // the header, two lessons, all
    EXPECT_TRUE(lines[1].startsWith("L01"));
    EXPECT_TRUE(lines[1].contains(" no ")) << lines[1].toStdString();
    EXPECT_TRUE(lines[1].contains("2 slow (11.5)")) << lines[1].toStdString();
    EXPECT_TRUE(lines[2].contains(" yes ")) << lines[2].toStdString();
    EXPECT_TRUE(lines[3].startsWith("all"));
}
