// The Lab's commands as a user runs them: bench rows as JSON with exactly the issue's keys,
// mesh's answer, and bad values of mesh refused with one line that names the option.
#include "cli/lab_rows.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

struct Result {
    int code = -1;
    QString out, err;
};

Result runCgstep(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(CGSTEP_BINARY), args);
    EXPECT_TRUE(p.waitForFinished(120000)) << args.join(u' ').toStdString();
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

void expectRefused(const QStringList& args, const QStringList& mentions)
{
    const Result r = runCgstep(args);
    const std::string what = args.join(u' ').toStdString();
    EXPECT_EQ(r.code, 2) << what;
    EXPECT_EQ(r.err.count(u'\n'), 1) << what << "\n" << r.err.toStdString();
    for (const QString& m : mentions) EXPECT_TRUE(r.err.contains(m)) << what << ": " << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty()) << what;
}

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
