// The Lab's commands as a user runs them: bench rows as JSON with exactly the issue's keys,
// bench --ui's rows of the same shape on the smallest lesson, mesh's answer, and bad values
// refused with one line that names the option.
#include "cli/lab_rows.hpp"
#include "core/program.hpp"
#include "run_cgstep.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using cgstep::test::expectRefused;
using cgstep::test::Result;
using cgstep::test::runCgstep;

const QStringList kGood = {"--size", "48", "--shading", "gouraud", "--max-coverage-error", "0.02", "--max-level-error",
                           "3"};

QStringList meshWith(const QString& option, const QString& value)
{
    QStringList args = {"mesh"};
    args += kGood;
    args[args.indexOf(option) + 1] = value;
    return args;
}

} // namespace

// Exactly the eight keys, params an object, and a NaN (a case over its cap) as null.
TEST(LabCli, BenchRowsAsJsonHaveTheIssuesKeys)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const lab::Rows rows = {{"hidden", "zbuffer", {{"polygons", 10}, {"size", 256}}, 1.5, 1, 2, 0.25, "pixel_fraction"},
                            {"hidden", "raycast", {{"over_cap", 100}}, nan, nan, nan, nan, "not_run"}};
    const QJsonArray a = cgstep::rowsToJson(rows);
    ASSERT_EQ(a.size(), 2);
    QStringList keys = a[0].toObject().keys();
    keys.sort();
    EXPECT_EQ(keys, (QStringList{"error", "error_unit", "median_ms", "method", "p10_ms", "p90_ms", "params", "stage"}));
    const QJsonObject o = a[0].toObject();
    EXPECT_EQ(o["stage"].toString(), "hidden");
    EXPECT_EQ(o["params"].toObject()["polygons"].toDouble(), 10);
    EXPECT_EQ(o["median_ms"].toDouble(), 1.5);
    EXPECT_TRUE(a[1].toObject()["median_ms"].isNull());
    EXPECT_TRUE(a[1].toObject()["error"].isNull());
    // The table has a header and a line per row, "-" for what was not measured.
    const QString table = cgstep::rowsToTable(rows);
    EXPECT_EQ(table.count(u'\n'), 3);
    EXPECT_TRUE(table.startsWith("stage"));
}

TEST(LabCli, MeshPrintsTheChosenMeshAsJson)
{
    QStringList args = {"mesh", "--json"};
    args += kGood;
    const Result r = runCgstep(args);
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QStringList keys = j.keys();
    keys.sort();
    EXPECT_EQ(keys, (QStringList{"coverage_error", "facets", "level_error", "rings", "segments"}));
    EXPECT_EQ(j["facets"].toInt(), j["rings"].toInt() * j["segments"].toInt());
    EXPECT_LE(j["coverage_error"].toDouble(), 0.02);
    EXPECT_LE(j["level_error"].toDouble(), 3);
}

TEST(LabCli, MeshRefusesBadValues)
{
    expectRefused(meshWith("--size", "8"), {"--size", "'8'", "out of range", "16 to 1024"});
    expectRefused(meshWith("--size", "64x64"), {"--size", "not a whole number"});
    expectRefused(meshWith("--shading", "phong"), {"--shading", "'phong'", "flat_centre, gouraud, per_pixel"});
    expectRefused(meshWith("--max-coverage-error", "1.5"), {"--max-coverage-error", "out of range", "0 to 1"});
    expectRefused(meshWith("--max-coverage-error", "nan"), {"--max-coverage-error", "is not a finite number"});
    expectRefused(meshWith("--max-level-error", "-1"), {"--max-level-error", "out of range", "0 to 255"});
    expectRefused(meshWith("--max-level-error", "lots"), {"--max-level-error", "is not a number"});
    expectRefused({"mesh", "--size", "64"}, {"mesh needs --shading"});
    expectRefused({"bench", "extra"}, {"bench takes no argument", "'extra'"});
}

// L05, the lesson of fewest steps: one row, bench's eight keys, what its params hold. The
// numbers are not checked but for the order of percentiles, which no timing can break.
TEST(LabCli, BenchUiPrintsRowsOfBenchsShape)
{
    const Result r = runCgstep({"bench", "--ui", "--json", "--quick", "--lesson", "L05"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString();
    const QJsonArray a = QJsonDocument::fromJson(r.out.toUtf8()).array();
    ASSERT_EQ(a.size(), 1) << r.out.toStdString();
    const QJsonObject o = a[0].toObject();
    QStringList keys = o.keys();
    keys.sort();
    EXPECT_EQ(keys, (QStringList{"error", "error_unit", "median_ms", "method", "p10_ms", "p90_ms", "params", "stage"}));
    EXPECT_EQ(o["stage"].toString(), "ui");
    EXPECT_EQ(o["method"].toString(), "L05");
    EXPECT_TRUE(o["error"].isNull());
    EXPECT_EQ(o["error_unit"].toString(), "none");
    const QJsonObject p = o["params"].toObject();
    keys = p.keys();
    keys.sort();
    EXPECT_EQ(keys, (QStringList{"engine_ms", "p95_ms", "runs", "steps", "worst_step", "worst_step_ms"}));
    cg::Recorder rec;
    const cg::LessonProgram* l05 = cg::findLessonProgram("L05");
    l05->run(l05->defaults(), l05->defaultScene(), rec);
    EXPECT_EQ(p["steps"].toInt(), static_cast<int>(rec.steps().size()));
    EXPECT_EQ(p["runs"].toInt(), 3) << "--quick times each step three times";
    EXPECT_GE(p["worst_step"].toInt(), 1);
    EXPECT_LE(p["worst_step"].toInt(), p["steps"].toInt());
    EXPECT_LE(o["p10_ms"].toDouble(), o["median_ms"].toDouble());
    EXPECT_LE(o["median_ms"].toDouble(), o["p90_ms"].toDouble());
    EXPECT_LE(o["p90_ms"].toDouble(), p["p95_ms"].toDouble());
}

TEST(LabCli, BenchUiPrintsATableLinePerLesson)
{
    const Result r = runCgstep({"bench", "--ui", "--quick", "--lesson", "L05", "--lang", "th"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QStringList lines = r.out.split(u'\n', Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 2) << r.out.toStdString();
    EXPECT_TRUE(lines[0].startsWith("lesson")) << lines[0].toStdString();
    EXPECT_TRUE(lines[0].contains("p95_ms")) << lines[0].toStdString();
    EXPECT_TRUE(lines[1].startsWith("L05")) << lines[1].toStdString();
}

TEST(LabCli, BenchUiRefusesBadOptions)
{
    expectRefused({"bench", "--lesson", "L05"}, {"--lesson", "needs --ui", "--json, --quick"});
    expectRefused({"bench", "--lang", "th"}, {"--lang", "needs --ui"});
    expectRefused({"bench", "--ui", "--lesson", "L99"}, {"unknown lesson 'L99'", "L01, L02"});
    expectRefused({"bench", "--ui", "--lesson", " "}, {"--lesson", "is empty", "a lesson id"});
    expectRefused({"bench", "--ui", "--lang", "fr"}, {"--lang", "'fr'", "th, en"});
    expectRefused({"bench", "--ui", "L05"}, {"bench takes no argument", "'L05'"});
}
