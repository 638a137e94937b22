// The command line, run as a user runs it: help, version, lessons, trace, and bad input
// answered with one line on stderr that names it and exit code 2.
#include "core/program.hpp"
#include "records.hpp"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include "run_cgstep.hpp"

#include <gtest/gtest.h>

namespace {

using cgstep::test::expectRefused;
using cgstep::test::How;
using cgstep::test::Result;
using cgstep::test::runCgstep;


// Bad input: exit code 2, nothing on stdout, and on stderr exactly `line` (with its newline).
void expectLine(const QStringList& args, const QString& line, const How& how = {})
{
    const Result r = runCgstep(args, how);
    const std::string what = args.join(u' ').toStdString();
    EXPECT_EQ(r.code, 2) << what;
    EXPECT_EQ(r.err.toStdString(), line.toStdString()) << what;
    EXPECT_TRUE(r.out.isEmpty()) << what;
}

} // namespace

TEST(Cli, HelpAndVersion)
{
    const Result help = runCgstep({QStringLiteral("--help")});
    EXPECT_EQ(help.code, 0);
    for (const char* word : {"lessons", "trace", "export", "frame", "--method", "--json", "--set", "--lang"})
        EXPECT_TRUE(help.out.contains(QLatin1String(word))) << word;
    const Result version = runCgstep({QStringLiteral("--version")});
    EXPECT_EQ(version.code, 0);
    EXPECT_TRUE(version.out.startsWith(QStringLiteral("cgstep 0."))) << version.out.toStdString();
}

TEST(Cli, LessonsListsIdsAndTitles)
{
    const Result en = runCgstep({QStringLiteral("lessons")});
    EXPECT_EQ(en.code, 0);
    EXPECT_TRUE(en.out.startsWith(QStringLiteral("L01  "))) << en.out.toStdString();
    EXPECT_TRUE(en.err.isEmpty()) << en.err.toStdString();
    const Result th = runCgstep({QStringLiteral("lessons"), QStringLiteral("--lang"), QStringLiteral("th")});
    EXPECT_EQ(th.code, 0);
    EXPECT_NE(th.out, en.out);
}

TEST(Cli, TraceJsonHasTheCompositeMatrices)
{
    const Result r = runCgstep({QStringLiteral("trace"), QStringLiteral("L01"), QStringLiteral("--set"),
                             QStringLiteral("theta=90"), QStringLiteral("--set"), QStringLiteral("L=3"),
                             QStringLiteral("--set"), QStringLiteral("M=2"), QStringLiteral("--json")});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    QJsonParseError e;
    const QJsonObject t = QJsonDocument::fromJson(r.out.toUtf8(), &e).object();
    ASSERT_EQ(e.error, QJsonParseError::NoError);
    EXPECT_EQ(t[QStringLiteral("lesson")].toString(), QStringLiteral("L01"));
    EXPECT_EQ(t[QStringLiteral("params")].toObject()[QStringLiteral("theta")].toDouble(), 90);
    QSet<QString> names;
    for (const QJsonValue& v : t[QStringLiteral("records")].toArray())
        if (v[QStringLiteral("type")] == QStringLiteral("matrix")) names.insert(v[QStringLiteral("name")].toString());
    for (const char* n : {"T1", "T2", "T3", "T"}) EXPECT_TRUE(names.contains(QLatin1String(n))) << n;
}

TEST(Cli, TraceOneStepAsText)
{
    const Result r =
        runCgstep({QStringLiteral("trace"), QStringLiteral("L01"), QStringLiteral("--step"), QStringLiteral("3")});
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(r.out.contains(QStringLiteral("reflect_y")));
    EXPECT_TRUE(r.out.contains(QStringLiteral("RefY")));
    EXPECT_FALSE(r.out.contains(QStringLiteral("step 4/")));
}

TEST(Cli, UnknownLesson) { expectRefused({"trace", "L99"}, {"L99", "L01"}); }
TEST(Cli, UnknownStep) { expectRefused({"trace", "L01", "--step", "spin"}, {"spin", "figure", "1 to 16"}); }
TEST(Cli, StepNumberOutOfRange) { expectRefused({"trace", "L01", "--step", "17"}, {"'17'", "1 to 16"}); }
TEST(Cli, UnknownParameter) { expectRefused({"trace", "L01", "--set", "phi=3"}, {"phi", "theta", "count"}); }
TEST(Cli, ValueNotANumber) { expectRefused({"trace", "L01", "--set", "theta=abc"}, {"abc", "theta", "not a number"}); }
TEST(Cli, ValueOutOfRange) { expectRefused({"trace", "L01", "--set", "mu=1.5"}, {"mu", "1.5", "0.01 to 0.99"}); }
TEST(Cli, CountMustBeWhole) { expectRefused({"trace", "L01", "--set", "count=2.5"}, {"count", "whole numbers"}); }
TEST(Cli, SetWithoutEquals) { expectRefused({"trace", "L01", "--set", "theta"}, {"NAME=VALUE"}); }
TEST(Cli, UnknownOption) { expectRefused({"trace", "L01", "--colour"}, {"colour"}); }
TEST(Cli, UnknownCommand) { expectRefused({"draw", "L01"}, {"draw", "trace"}); }
TEST(Cli, UnknownLanguage) { expectRefused({"lessons", "--lang", "fr"}, {"fr", "th", "en"}); }
TEST(Cli, ExportNeedsOut) { expectRefused({"export", "L01"}, {"--out"}); }
TEST(Cli, ExportBadSize)
{
    expectRefused({"export", "L01", "--out", "/tmp/x", "--size", "big"}, {"big", "WIDTHxHEIGHT"});
}
TEST(Cli, FrameNeedsAPolygonLesson)
{
    expectLine({"frame", "L01"}, "cgstep: L01 has no frame (frame draws those of L08 to L12)\n");
    expectRefused({"frame"}, {"frame needs a lesson id"});
    expectRefused({"frame", "L01", "L02"}, {"one lesson", "'L02'"});
}
TEST(Cli, FrameBadOptions)
{
    // Checked before the lesson: the line names the option and what it accepts.
    expectLine({"frame", "L10", "--method", "phong"},
               "cgstep: --method 'phong' is not a method of L10's frame (accepted: zbuffer, raycast)\n");
    for (const char* size : {"8x8", "4097x16", "16x0"})
        expectLine(
            {"frame", "L01", "--size", size},
            QStringLiteral("cgstep: --size '%1' is out of range (accepted: WIDTHxHEIGHT from 16x16 to 4096x4096)\n")
                .arg(QLatin1String(size)));
    expectRefused({"frame", "L01", "--size", "big"}, {"'big'", "16x16"});
    const QTemporaryDir dir;
    expectLine({"frame", "L01", "--out", dir.path()},
               QStringLiteral("cgstep: --out '%1' is a folder (accepted: a PNG file to write)\n").arg(dir.path()));
    // export keeps its own range for the window's size.
    expectRefused({"export", "L01", "--out", dir.path(), "--size", "16x16"}, {"320x240"});
}
TEST(Cli, SceneForALessonWithoutOne) { expectRefused({"trace", "L01", "--scene", "s.json"}, {"L01", "scene"}); }
TEST(Cli, WindowWithoutDisplaySaysSo) { expectRefused({}, {"display", "export"}); }

namespace {

QString writeTemp(const QString& name, const QByteArray& text)
{
    static QTemporaryDir dir;
    const QString path = dir.filePath(name);
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return path;
}

QJsonObject traceJson(const QStringList& args)
{
    const Result r = runCgstep(QStringList{QStringLiteral("trace")} + args + QStringList{QStringLiteral("--json")});
    EXPECT_EQ(r.code, 0) << r.err.toStdString();
    return QJsonDocument::fromJson(r.out.toUtf8()).object();
}

} // namespace

TEST(Cli, TraceL02SceneGivesOutcodesAndClippedSegments)
{
    // Segment 0 crosses from left (0001) to above (1000) and is cut to (2, 6)–(4, 8);
    // segment 1 lies above (1000, 1000); segment 2 is a point inside; segment 3 runs along the
    // bottom edge, which counts as inside.
    const QString scene = writeTemp(
        QStringLiteral("s.json"),
        R"({"window": [2, 2, 10, 8], "segments": [[0, 4, 8, 12], [3, 9, 9, 11], [5, 5, 5, 5], [0, 2, 12, 2]]})");
    const QJsonArray records =
        traceJson({QStringLiteral("L02"), QStringLiteral("--scene"), scene})[QStringLiteral("records")].toArray();
    QMap<int, QJsonObject> codes, clipped;
    for (const QJsonValue& v : records) {
        const QJsonObject r = v.toObject();
        if (r[QStringLiteral("type")] == QStringLiteral("decision") &&
            r[QStringLiteral("test")] == QStringLiteral("outcode")) {
            const int i = r[QStringLiteral("inputs")][QStringLiteral("segment")].toInt();
            EXPECT_FALSE(codes.contains(i)) << "one outcode decision per segment";
            codes.insert(i, r);
        }
        if (r[QStringLiteral("type")] == QStringLiteral("segment") &&
            r[QStringLiteral("name")] == QStringLiteral("clipped")) {
            const int i = r[QStringLiteral("inputs")][QStringLiteral("segment")].toInt();
            EXPECT_FALSE(clipped.contains(i)) << "one clipped record per segment";
            clipped.insert(i, r);
        }
    }
    ASSERT_EQ(codes.size(), 4);
    ASSERT_EQ(clipped.size(), 4);
    auto expectCodes = [&](int i, const char* c1, const char* c2, const char* outcome) {
        const QJsonObject in = codes[i][QStringLiteral("inputs")].toObject();
        EXPECT_EQ(in[QStringLiteral("code1")].toString(), QLatin1String(c1)) << i;
        EXPECT_EQ(in[QStringLiteral("code2")].toString(), QLatin1String(c2)) << i;
        EXPECT_EQ(codes[i][QStringLiteral("outcome")].toString(), QLatin1String(outcome)) << i;
    };
    // The outcome is the thesis's case (§2.1.4.1): both ends outside, AND 0, is case 3.
    expectCodes(0, "0001", "1000", "case3");
    expectCodes(1, "1000", "1000", "case2");
    expectCodes(2, "0000", "0000", "case1");
    expectCodes(3, "0001", "0010", "case3");
    EXPECT_EQ(clipped[0][QStringLiteral("points")].toArray(), (QJsonArray{QJsonArray{2, 6}, QJsonArray{4, 8}}));
    EXPECT_FALSE(clipped[1][QStringLiteral("visible")].toBool());
    EXPECT_FALSE(clipped[1].contains(QStringLiteral("points")));
    EXPECT_EQ(clipped[2][QStringLiteral("points")].toArray(), (QJsonArray{QJsonArray{5, 5}, QJsonArray{5, 5}}));
    EXPECT_EQ(clipped[3][QStringLiteral("points")].toArray(), (QJsonArray{QJsonArray{2, 2}, QJsonArray{10, 2}}));
}

// L06's eye at φ 65° looks 25° down at the origin from 10.6 above the ground; the screen's rows
// (±1 at d = 6 for 32 × 16 pixels over ±2) reach 9.5° either way, so every ray meets the ground
// within 40 of the origin: a square ±1000 on the ground fills the whole frame, cut at the near
// plane where it passes under the eye.
TEST(Cli, FrameOfTheGroundSeenFromAboveIsAllGround)
{
    const QString scene = writeTemp(QStringLiteral("ground.json"),
                                    R"({"polygons": [{"vertices": [[-1000, -1000, 0], [1000, -1000, 0], [1000, 1000, 0],
                                        [-1000, 1000, 0]], "color": "#336699"}], "view": {"theta": 35, "phi": 65}})");
    const QTemporaryDir dir;
    for (const char* method : {"zbuffer", "raycast"}) {
        const QString out = dir.filePath(QStringLiteral("%1.png").arg(QLatin1String(method)));
        const Result r =
            runCgstep({"frame", "L08", "--scene", scene, "--method", method, "--size", "32x16", "--out", out});
        ASSERT_EQ(r.code, 0) << r.err.toStdString();
        EXPECT_EQ(r.out, QStringLiteral("L08: 32x16 %1 frame in %2\n").arg(QLatin1String(method), out));
        EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString();
        const QImage img(out);
        ASSERT_EQ(img.size(), QSize(32, 16));
        int ground = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x) ground += (img.pixel(x, y) & 0xffffff) == 0x336699u;
        EXPECT_EQ(ground, 32 * 16) << method;
    }
}

// The built-in two boxes at L08's own view, by both methods: the same pixels but for rays that
// graze an edge (at most 4 of 12,288 may differ), both boxes' colours seen, the corners black.
TEST(Cli, FrameOfTwoBoxesByBothMethodsAgrees)
{
    const QTemporaryDir dir;
    QImage frames[2];
    for (int i = 0; i < 2; ++i) {
        const QString out = dir.filePath(QStringLiteral("f%1.png").arg(i));
        const Result r = runCgstep({"frame", "L08", "--set", "model=two_boxes", "--method", i ? "raycast" : "zbuffer",
                                 "--size", "128x96", "--out", out});
        ASSERT_EQ(r.code, 0) << r.err.toStdString();
        frames[i] = QImage(out);
        ASSERT_EQ(frames[i].size(), QSize(128, 96));
    }
    int differ = 0;
    QSet<QRgb> colours;
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 128; ++x) {
            differ += frames[0].pixel(x, y) != frames[1].pixel(x, y);
            colours.insert(frames[0].pixel(x, y) & 0xffffff);
        }
    EXPECT_LE(differ, 4);
    EXPECT_GE(colours.size(), 4); // black and at least three faces
    EXPECT_EQ(frames[0].pixel(0, 0) & 0xffffff, 0u);
    EXPECT_EQ(frames[0].pixel(127, 95) & 0xffffff, 0u);
}

namespace {

// How many pixels of the frame written to `file` are not the lesson's image `shown`, each of its
// pixels read through `asFramed` (the frame's colour for what the lesson shows).
int pixelsNotAsShown(const QString& file, const cg::ImageRecord& shown, QRgb (*asFramed)(QRgb) = nullptr)
{
    const QImage img(file);
    if (img.size() != QSize(shown.width, shown.height)) return shown.width * shown.height;
    int differ = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QRgb lesson = shown.rgb[static_cast<std::size_t>(y) * shown.width + x];
            differ += (img.pixel(x, y) & 0xffffff) != (asFramed ? asFramed(lesson) : lesson);
        }
    return differ;
}

} // namespace

// L10's own last step shows the z-buffer's and the ray cast's frames at its defaults (64 × 64):
// `frame L10` at that size writes the same pixels by each method, black where L10 shows white.
TEST(Cli, FrameOfL10IsTheLessonsOwnFrame)
{
    const cg::LessonProgram* l10 = cg::findLessonProgram("L10");
    ASSERT_TRUE(l10);
    cg::Recorder rec;
    l10->run(l10->defaults(), l10->defaultScene(), rec);
    const QTemporaryDir dir;
    for (const auto& [method, name] : {std::pair{"zbuffer", "zbuffer_frame"}, {"raycast", "raycast_frame"}}) {
        const cg::ImageRecord* shown = nullptr;
        for (const cg::Record& r : rec.steps().back().records)
            if (const auto* i = std::get_if<cg::ImageRecord>(&r); i && i->name == name) shown = i;
        ASSERT_TRUE(shown) << name;
        const QString out = dir.filePath(QLatin1String(method) + QStringLiteral(".png"));
        const QString size = QStringLiteral("%1x%2").arg(shown->width).arg(shown->height);
        const Result r = runCgstep({"frame", "L10", "--method", method, "--size", size, "--out", out});
        ASSERT_EQ(r.code, 0) << r.err.toStdString();
        EXPECT_EQ(pixelsNotAsShown(out, *shown, [](QRgb lesson) { return lesson == 0xffffff ? 0u : lesson; }), 0)
            << method;
    }
}

// `frame L12` writes the card's frame memory as it is: 256 × 256, 8-bit grey, 255 around the
// sphere; each method's pixels are the lesson's own show_frame pictures, cell for cell.
TEST(Cli, FrameOfL12IsTheCardsMemory)
{
    const cg::LessonProgram* l12 = cg::findLessonProgram("L12");
    cg::Recorder rec;
    l12->run(l12->defaults(), l12->defaultScene(), rec);
    const QTemporaryDir dir;
    for (const char* method : {"thesis", "corrected", "direct"}) {
        const cg::ImageRecord* shown = nullptr;
        for (const cg::Record& r : rec.steps().back().records)
            if (const auto* i = std::get_if<cg::ImageRecord>(&r); i && i->name == std::string("monitor_") + method) shown = i;
        ASSERT_TRUE(shown) << method;
        const QString out = dir.filePath(QLatin1String(method) + QStringLiteral(".png"));
        const Result r = runCgstep({"frame", "L12", "--method", method, "--out", out});
        ASSERT_EQ(r.code, 0) << r.err.toStdString();
        EXPECT_EQ(r.out, QStringLiteral("L12: 256x256 %1 frame in %2\n").arg(QLatin1String(method), out));
        const QImage img(out);
        ASSERT_EQ(img.size(), QSize(256, 256));
        EXPECT_TRUE(img.isGrayscale());
        EXPECT_EQ(qGray(img.pixel(0, 0)), 255);
        EXPECT_EQ(pixelsNotAsShown(out, *shown), 0) << method;
    }
    expectLine({"frame", "L12", "--size", "128x128"},
               "cgstep: --size '128x128' is not the size of L12's frame (accepted: 256x256)\n");
    expectLine({"frame", "L12", "--method", "zbuffer"},
               "cgstep: --method 'zbuffer' is not a method of L12's frame (accepted: thesis, corrected, direct)\n");
}

// --preset sets a figure's parameters, --set goes over them; an unknown one is refused by name.
TEST(Cli, PresetsSetAFiguresParameters)
{
    const Result r = runCgstep({"trace", "L12", "--preset", "fig3_13b", "--set", "facet=7", "--step", "model"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.startsWith(QStringLiteral(
        "L12  facet=7 hidden=0 light_D=10 light_phi=50 light_theta=60 view_D=10 view_phi=56 view_theta=56\n")))
        << r.out.toStdString();
    expectLine({"trace", "L01", "--preset", "fig3_13b"}, "cgstep: --preset 'fig3_13b' is not a preset of L01 (accepted: none)\n");
    expectRefused({"trace", "L12", "--preset", "fig9"}, {"'fig9'", "fig3_5a", "backlit"});
    expectRefused({"export", "all", "--out", "/tmp/x", "--preset", "fig3_13a"}, {"--preset", "one lesson"});
}

// L11's colour step shows the exact sphere in colour at its image size (96 × 96 at the
// defaults): `frame L11` at that size, by its default method, writes the same pixels.
TEST(Cli, FrameOfL11IsTheColourStepsImage)
{
    const cg::LessonProgram* l11 = cg::findLessonProgram("L11");
    ASSERT_TRUE(l11);
    cg::Recorder rec;
    l11->run(l11->defaults(), l11->defaultScene(), rec);
    const cg::Step* colour = cg::test::findStep(rec.steps(), "colour");
    ASSERT_TRUE(colour);
    const auto* shown = cg::test::findRecord<cg::ImageRecord>(*colour, "colour_image");
    ASSERT_TRUE(shown);
    const QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("l11.png"));
    const QString size = QStringLiteral("%1x%2").arg(shown->width).arg(shown->height);
    const Result r = runCgstep({"frame", "L11", "--size", size, "--out", out});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_EQ(r.out, QStringLiteral("L11: %1 exact frame in %2\n").arg(size, out));
    EXPECT_EQ(pixelsNotAsShown(out, *shown), 0);
}

// Every method of L11 at any size: the faceted sphere's three shadings and the exact one, a
// coloured middle and black corners; a method of another lesson is refused, naming L11's.
TEST(Cli, FrameOfL11ByEachMethod)
{
    const QTemporaryDir dir;
    for (const char* method : {"exact", "flat", "gouraud", "per_pixel"}) {
        const QString out = dir.filePath(QStringLiteral("%1.png").arg(QLatin1String(method)));
        const Result r = runCgstep({"frame", "L11", "--method", method, "--size", "48x32", "--out", out});
        ASSERT_EQ(r.code, 0) << r.err.toStdString();
        EXPECT_EQ(r.out, QStringLiteral("L11: 48x32 %1 frame in %2\n").arg(QLatin1String(method), out));
        const QImage img(out);
        ASSERT_EQ(img.size(), QSize(48, 32)) << method;
        EXPECT_EQ(img.pixel(0, 0) & 0xffffff, 0u) << method;
        EXPECT_NE(img.pixel(24, 16) & 0xffffff, 0u) << method;
    }
    expectLine(
        {"frame", "L11", "--method", "zbuffer"},
        "cgstep: --method 'zbuffer' is not a method of L11's frame (accepted: exact, flat, gouraud, per_pixel)\n");
}

TEST(Cli, FrameThatCannotBeWritten)
{
    expectRefused({"frame", "L08", "--out", "/nonexistent/f.png"}, {"cannot write", "'/nonexistent/f.png'"});
}

TEST(Cli, BadSceneFileIsNamedWithItsLine)
{
    const QString scene = writeTemp(QStringLiteral("bad.json"), "{\"window\": [10, 2, 2, 8],\n\"segments\": []}");
    expectRefused({QStringLiteral("trace"), QStringLiteral("L02"), QStringLiteral("--scene"), scene},
                  {QStringLiteral("bad.json:1: window: xmin (10) must be less than xmax (2)")});
    expectRefused(
        {QStringLiteral("trace"), QStringLiteral("L02"), QStringLiteral("--scene"), QStringLiteral("/no/such.json")},
        {QStringLiteral("/no/such.json"), QStringLiteral("cannot be read")});
}

TEST(Cli, TraceL03NamesTheMatricesOfTheWayToTheScreen)
{
    const QJsonObject t = traceJson({QStringLiteral("L03"), QStringLiteral("--set"), QStringLiteral("display=hercules"),
                                     QStringLiteral("--set"), QStringLiteral("M=348")});
    EXPECT_EQ(t[QStringLiteral("params")][QStringLiteral("display")].toString(), QStringLiteral("hercules"));
    QMap<QString, QJsonObject> byName;
    for (const QJsonValue& v : t[QStringLiteral("records")].toArray())
        if (v[QStringLiteral("type")] == QStringLiteral("matrix") &&
            !byName.contains(v[QStringLiteral("name")].toString()))
            byName.insert(v[QStringLiteral("name")].toString(), v.toObject());
    for (const char* n : {"Tw", "S", "Tv", "W", "F", "O"}) EXPECT_TRUE(byName.contains(QLatin1String(n))) << n;
    // Defaults by hand: window (−1, −1)–(11, 9) to viewport (20, 40)–(620, 440), S = diag(600/12,
    // 400/10, 1) = diag(50, 40, 1); W's bottom row (20 − 50·(−1), 40 − 40·(−1)) = (70, 80);
    // O = translate(0, 348).
    EXPECT_EQ(byName[QStringLiteral("S")][QStringLiteral("rows")].toArray()[0].toArray()[0].toDouble(), 50);
    EXPECT_EQ(byName[QStringLiteral("W")][QStringLiteral("rows")].toArray()[2].toArray(), (QJsonArray{70, 80, 1}));
    EXPECT_EQ(byName[QStringLiteral("O")][QStringLiteral("rows")].toArray()[2].toArray(), (QJsonArray{0, 348, 1}));
    EXPECT_EQ(byName[QStringLiteral("F")][QStringLiteral("rows")].toArray()[1].toArray(), (QJsonArray{0, -1, 0}));
}

TEST(Cli, ChoiceAndOrderErrors)
{
    expectRefused({"trace", "L03", "--set", "display=vga"}, {"vga", "cga, hercules, digiimage, square"});
    expectRefused({"trace", "L03", "--set", "xwmin=20"}, {"xwmin = 20", "less than xwmax = 11"});
}

// K1 ≥ K2 is not refused: L07 reports it. The export walks to the degenerate step, whose test
// says what is wrong (backwards here; no thickness for K1 = K2), and the trace shows the same.
TEST(Cli, L07DepthRangeBackwardsIsExportedAsTheDegenerateStep)
{
    QTemporaryDir dir;
    const Result r = runCgstep({"export", "L07", "--set", "K1=10", "--set", "K2=5", "--out", dir.path(), "--size", "1440x900"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QStringList files = QDir(dir.path()).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
    EXPECT_EQ(files, (QStringList{QStringLiteral("L07-01-size_with_depth.png"), QStringLiteral("L07-02-degenerate.png")}));
    const QJsonArray records = traceJson({QStringLiteral("L07"), QStringLiteral("--set"), QStringLiteral("K1=10"),
                                          QStringLiteral("--set"), QStringLiteral("K2=5")})[QStringLiteral("records")]
                                   .toArray();
    bool found = false;
    for (const auto& v : records) {
        const QJsonObject o = v.toObject();
        if (o[QStringLiteral("test")].toString() != QStringLiteral("depth_range")) continue;
        found = true;
        EXPECT_EQ(o[QStringLiteral("outcome")].toString(), QStringLiteral("reversed"));
    }
    EXPECT_TRUE(found);
    for (const char* k2 : {"K2=10", "K2=3.5"}) {
        const Result t = runCgstep({"trace", "L07", "--set", "K1=10", "--set", k2, "--step", "degenerate"});
        EXPECT_EQ(t.code, 0) << k2 << ": " << t.err.toStdString();
    }
}

TEST(Cli, TraceL06GivesTheViewingMatricesAndEveryVertexOnTheScreen)
{
    // θ = 35, φ = 65, D = 3 (the eye close enough that some vertices are behind it), d = 6.
    const QJsonObject t = traceJson({QStringLiteral("L06"), QStringLiteral("--set"), QStringLiteral("theta=35"),
                                     QStringLiteral("--set"), QStringLiteral("phi=65"), QStringLiteral("--set"),
                                     QStringLiteral("D=3"), QStringLiteral("--set"), QStringLiteral("d=6")});
    QSet<QString> matrices;
    QJsonArray eye, screen;
    for (const QJsonValue& v : t[QStringLiteral("records")].toArray()) {
        const QJsonObject r = v.toObject();
        if (r[QStringLiteral("type")] == QStringLiteral("matrix"))
            matrices.insert(r[QStringLiteral("name")].toString());
        if (r[QStringLiteral("type")] == QStringLiteral("points") && r[QStringLiteral("name")] == QStringLiteral("eye"))
            eye = r[QStringLiteral("points")].toArray();
        if (r[QStringLiteral("type")] == QStringLiteral("points") &&
            r[QStringLiteral("name")] == QStringLiteral("screen"))
            screen = r[QStringLiteral("points")].toArray();
    }
    for (const char* n : {"T1", "T2", "T3", "T4", "T"}) EXPECT_TRUE(matrices.contains(QLatin1String(n))) << n;
    ASSERT_EQ(eye.size(), 18);
    ASSERT_EQ(screen.size(), eye.size());
    int nulls = 0;
    for (qsizetype i = 0; i < eye.size(); ++i) {
        const QJsonArray e = eye[i].toArray(), s = screen[i].toArray();
        ASSERT_EQ(e.size(), 3);
        ASSERT_EQ(s.size(), 2);
        const double ze = e[2].toDouble();
        if (ze <= 0) {
            EXPECT_TRUE(s[0].isNull() && s[1].isNull()) << i;
            ++nulls;
        } else {
            EXPECT_NEAR(s[0].toDouble(), 6 * e[0].toDouble() / ze, 1e-9);
            EXPECT_NEAR(s[1].toDouble(), 6 * e[1].toDouble() / ze, 1e-9);
        }
    }
    EXPECT_GT(nulls, 0);
}

// --- Lesson folders (--lessons DIR): a run that needs a lesson fails on that lesson's problems.

namespace {

const QString kLessonSource = QStringLiteral(CGSTEP_SOURCE_DIR "/lessons");

// A copy of a built-in lesson folder under `root`/`name`.
QString copyLesson(const QString& from, const QString& root, const QString& name)
{
    const QString to = root + u'/' + name;
    QDir().mkpath(to);
    for (const QString& f : {QStringLiteral("lesson.json"), QStringLiteral("en.md"), QStringLiteral("th.md")})
        EXPECT_TRUE(QFile::copy(kLessonSource + u'/' + from + u'/' + f, to + u'/' + f)) << f.toStdString();
    return to;
}

// Replaces the first `from` in a file by `to`.
void edit(const QString& path, const QString& from, const QString& to)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QString text = QString::fromUtf8(f.readAll());
    f.close();
    const qsizetype at = text.indexOf(from);
    ASSERT_GE(at, 0) << from.toStdString();
    text.replace(at, from.size(), to);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text.toUtf8());
}

} // namespace

TEST(Cli, LessonsFolderThatDoesNotExist)
{
    const QString line = QStringLiteral(
        "cgstep: --lessons '/nonexistent' does not exist (accepted: a folder that holds lesson folders)\n");
    expectLine({"lessons", "--lessons", "/nonexistent"}, line);
    expectLine({"trace", "L01", "--lessons", "/nonexistent"}, line);
    expectLine({"export", "L01", "--out", "/tmp/unused", "--lessons", "/nonexistent"}, line);
    expectLine({"--lessons", "/nonexistent"}, line, {.offscreen = true});
}

TEST(Cli, LessonsFolderThatIsAFile)
{
    expectLine({"lessons", "--lessons", CGSTEP_SOURCE_DIR "/README.md"},
               QStringLiteral("cgstep: --lessons '" CGSTEP_SOURCE_DIR
                              "/README.md' is not a folder (accepted: a folder that holds lesson folders)\n"));
}

TEST(Cli, LessonsFolderWithNoLessonFolder)
{
    QTemporaryDir dir;
    const QString line =
        QStringLiteral("cgstep: --lessons '%1' holds no lesson folder (a folder with a lesson.json)\n").arg(dir.path());
    expectLine({"lessons", "--lessons", dir.path()}, line);
    expectLine({"trace", "L01", "--lessons", dir.path()}, line);
    expectLine({"export", "all", "--out", dir.path() + "/out", "--lessons", dir.path()}, line);
    expectLine({"--lessons", dir.path()}, line, {.offscreen = true});
}

TEST(Cli, LessonsFolderWhoseOnlyLessonIsRefused)
{
    QTemporaryDir dir;
    QDir().mkpath(dir.filePath("L01"));
    expectLine(
        {"lessons", "--lessons", dir.path()},
        QStringLiteral("cgstep: --lessons '%1' has no lesson that loads (lessons refused: 1); the first problem: "
                       "%1/L01/lesson.json: is missing (every lesson folder needs one)\n")
            .arg(dir.path()));
}

TEST(Cli, BrokenLessonIsNamedFirstAndTheOthersStaySilent)
{
    QTemporaryDir dir;
    const QString l01 =
        copyLesson(QStringLiteral("L01-transforms-2d"), dir.path(), QStringLiteral("L01-transforms-2d"));
    copyLesson(QStringLiteral("L02-clipping"), dir.path(), QStringLiteral("L02-clipping"));
    edit(l01 + "/lesson.json", QStringLiteral("\"id\": \"L01\","), QStringLiteral("\"id\": \"L01\"")); // line 2
    // The missing comma is noticed where the next field starts, line 3.
    const QString refused =
        QStringLiteral("lesson 'L01' is refused: %1/lesson.json:3: JSON syntax: unterminated object").arg(l01);
    expectLine({"trace", "L01", "--lessons", dir.path()}, "cgstep: " + refused + "\n");
    expectLine({"trace", "l01", "--json", "--lessons", dir.path()},
               "cgstep: " + QString(refused).replace("'L01'", "'l01'") + "\n");
    expectLine({"export", "L01", "--out", dir.path() + "/out", "--lessons", dir.path()}, "cgstep: " + refused + "\n");
    // "all" needs every lesson; one whose id could not be read goes by its folder's name.
    expectLine({"export", "all", "--out", dir.path() + "/out", "--lessons", dir.path()},
               "cgstep: export all: " + QString(refused).replace("'L01'", "'L01-transforms-2d'") + "\n");
    expectLine({"--lesson", "L01", "--lessons", dir.path()}, "cgstep: " + refused + "\n", {.offscreen = true});

    // A run of another lesson says nothing of L01; the listing warns of it.
    const Result other = runCgstep({"trace", "L02", "--step", "1", "--lessons", dir.path()});
    EXPECT_EQ(other.code, 0);
    EXPECT_EQ(other.err.toStdString(), "");
    const Result list = runCgstep({"lessons", "--lessons", dir.path()});
    EXPECT_EQ(list.code, 0);
    EXPECT_TRUE(list.out.startsWith("L02  ")) << list.out.toStdString();
    EXPECT_EQ(
        list.err.toStdString(),
        QStringLiteral("cgstep: warning: %1/lesson.json:3: JSON syntax: unterminated object\n").arg(l01).toStdString());
}

TEST(Cli, RefusedLessonWithSeveralProblemsCountsTheRest)
{
    QTemporaryDir dir;
    const QString l01 = copyLesson(QStringLiteral("L01-transforms-2d"), dir.path(), QStringLiteral("L01"));
    edit(l01 + "/th.md", QStringLiteral("{#rotate}"), QStringLiteral("{#rotation}"));
    QFile th(l01 + "/th.md");
    ASSERT_TRUE(th.open(QIODevice::ReadOnly));
    int rotation = 0;
    for (int n = 1; !th.atEnd(); ++n)
        if (th.readLine().contains("{#rotation}")) rotation = n;
    ASSERT_GT(rotation, 0);
    // The unknown heading, then the Thai text that step rotate now lacks.
    expectLine({"trace", "L01", "--lessons", dir.path()},
               QStringLiteral("cgstep: lesson 'L01' is refused: %1/th.md:%2: {#rotation} is not a step of L01 "
                              "(and 1 more; cgstep lessons --lessons '%3' lists them)\n")
                   .arg(l01)
                   .arg(rotation)
                   .arg(dir.path()));
}

TEST(Cli, LessonFolderWithoutLessonJsonIsReported)
{
    QTemporaryDir dir;
    copyLesson(QStringLiteral("L01-transforms-2d"), dir.path(), QStringLiteral("L01"));
    QDir().mkpath(dir.filePath("L05"));
    const Result list = runCgstep({"lessons", "--lessons", dir.path()});
    EXPECT_EQ(list.code, 0);
    EXPECT_EQ(list.err.toStdString(),
              QStringLiteral("cgstep: warning: %1/L05/lesson.json: is missing (every lesson folder needs one)\n")
                  .arg(dir.path())
                  .toStdString());
    expectLine({"trace", "L05", "--lessons", dir.path()},
               QStringLiteral("cgstep: lesson 'L05' is refused: %1/L05/lesson.json: is missing (every lesson folder "
                              "needs one)\n")
                   .arg(dir.path()));
}

// --- Values: checked before any work, so that Qt never speaks first.

TEST(Cli, EmptyValuesAreRefusedFirst)
{
    expectLine({"trace", "L02", "--scene", ""}, "cgstep: --scene '' is empty (accepted: a JSON scene file)\n");
    expectLine({"export", "L01", "--out", ""}, "cgstep: --out '' is empty (accepted: a folder for the PNG files)\n");
    expectLine({"trace", "L01", "--lessons", ""},
               "cgstep: --lessons '' is empty (accepted: a folder that holds lesson folders)\n");
    expectLine({"lessons", "--lang", ""}, "cgstep: --lang '' is empty (accepted: th, en)\n");
    expectLine({"trace", "L01", "--step", ""},
               "cgstep: --step '' is empty (accepted: a step's number from 1, or its id)\n");
    expectLine({"trace", "L01", "--step", " "},
               "cgstep: --step ' ' is empty (accepted: a step's number from 1, or its id)\n");
    expectLine({"export", "L01", "--out", "/tmp/unused", "--size", ""},
               "cgstep: --size '' is empty (accepted: WIDTHxHEIGHT from 320x240 to 3840x2160)\n");
    expectLine({"export", "L01", "--out", "/tmp/unused", "--scale", ""},
               "cgstep: --scale '' is empty (accepted: 0.5 to 4)\n");
    expectLine({"trace", "L01", "--set", ""}, "cgstep: --set '' is empty (accepted: NAME=VALUE)\n");
    expectLine({"--lesson", ""}, "cgstep: --lesson '' is empty (accepted: a lesson id such as L01)\n",
               {.offscreen = true});
}

TEST(Cli, OutThatIsAFile)
{
    expectLine({"export", "L01", "--out", CGSTEP_SOURCE_DIR "/README.md"},
               "cgstep: --out '" CGSTEP_SOURCE_DIR
               "/README.md' is not a folder (accepted: a folder for the PNG files, made when missing)\n");
}

TEST(Cli, OutputThatCannotBeWrittenFails)
{
    const QString line = QStringLiteral("cgstep: cannot write the output: No space left on device\n");
    const How full{.stdoutFile = QStringLiteral("/dev/full")};
    for (const QStringList& args : {QStringList{"trace", "L01"}, QStringList{"trace", "L01", "--json"},
                                    QStringList{"lessons"}, QStringList{"--help"}, QStringList{"--version"}}) {
        const Result r = runCgstep(args, full);
        EXPECT_EQ(r.code, 2) << args.join(u' ').toStdString();
        EXPECT_EQ(r.err.toStdString(), line.toStdString()) << args.join(u' ').toStdString();
    }
}

TEST(Cli, UnknownStepNamesAFewIdsAndTheCount)
{
    expectLine({"trace", "L01", "--step", "nope"},
               "cgstep: L01 has no step 'nope' (steps: 1 to 16, or one of their 16 ids: figure, scale, reflect_y, "
               "reflect_x, rotate, …, nest_many)\n");
    // 200 segments, each cut twice (left edge, then top): outcodes, or, and, clip1, clip2 and
    // result; then the window, the regions and the summary. The list was 69 KB long.
    QByteArray segments;
    for (int i = 0; i < 200; ++i) segments += QByteArray(i ? ", " : "") + "[0, 4, 8, 12]";
    const QString scene =
        writeTemp(QStringLiteral("many.json"), R"({"window": [2, 2, 10, 8], "segments": [)" + segments + "]}");
    expectLine({"trace", "L02", "--scene", scene, "--step", "nope"},
               "cgstep: L02 has no step 'nope' (steps: 1 to 1203, or one of their 1203 ids: window, regions, "
               "seg1.outcodes, seg1.or, seg1.and, …, summary)\n");
    for (const char* lesson : {"L01", "L02", "L03", "L04", "L05", "L06", "L07"}) {
        const Result r = runCgstep({"trace", lesson, "--step", "nope"});
        EXPECT_EQ(r.code, 2) << lesson;
        EXPECT_EQ(r.err.count(u'\n'), 1) << lesson;
        EXPECT_LT(r.err.size(), 300) << r.err.toStdString();
    }
}

TEST(Cli, NonFiniteValuesGetOneMessage)
{
    for (const char* v : {"nan", "-nan", "NaN", "inf", "-inf", "Infinity", "1e999", "-1e999"})
        expectLine({"trace", "L06", "--set", QStringLiteral("phi=%1").arg(QLatin1String(v))},
                   QStringLiteral("cgstep: L06: phi = '%1' is not a finite number (accepted: 0 to 180 degrees)\n")
                       .arg(QLatin1String(v)));
    expectLine({"trace", "L06", "--set", "phi=abc"},
               "cgstep: L06: phi = 'abc' is not a number (accepted: 0 to 180 degrees)\n");
    expectLine({"trace", "L06", "--set", "phi=200"},
               "cgstep: L06: phi = '200' is out of range (accepted: 0 to 180 degrees)\n");
    for (const char* v : {"nan", "-nan", "inf", "1e999"})
        expectLine(
            {"export", "L01", "--out", "/tmp/unused", "--scale", v},
            QStringLiteral("cgstep: --scale '%1' is not a finite number (accepted: 0.5 to 4)\n").arg(QLatin1String(v)));
    expectLine({"export", "L01", "--out", "/tmp/unused", "--scale", "two"},
               "cgstep: --scale 'two' is not a number (accepted: 0.5 to 4)\n");
}

TEST(Cli, ControlCharactersAreShownVisibly)
{
    expectLine({"trace", "L0\x1b[31m1\n"},
               "cgstep: unknown lesson 'L0\\x1b[31m1\\n' (lessons: L01, L02, L03, L04, L05, L06, L07, L08, L09, L10, L11, L12)\n");
    expectLine({"trace", "L01", "--set", "th\001eta=5"},
               "cgstep: L01 has no parameter 'th\\x01eta' (parameters: theta, sx, sy, L, M, mu, count)\n");
    expectLine({"trace", "L01", "--set", "theta=5\x1b[2J"},
               "cgstep: L01: theta = '5\\x1b[2J' is not a number (accepted: −360 to 360 degrees)\n");
    expectLine({"trace", "L01", "--step", "a\tb\rc"},
               "cgstep: L01 has no step 'a\\tb\\rc' (steps: 1 to 16, or one of their 16 ids: figure, scale, reflect_y, "
               "reflect_x, rotate, …, nest_many)\n");
    // A file name: the scene reader's own message, shown visibly.
    expectLine({"trace", "L02", "--scene", "/no/such\nfile.json"},
               "cgstep: /no/such\\nfile.json: cannot be read: No such file or directory\n");
    expectLine({"trace", "L01", "--col\x1bour"}, "cgstep: Unknown option 'col\\x1bour'. (see cgstep --help)\n");
}

// L09 on a scene worked by hand. The eye on the Z axis (θ = −90°, φ = 0, D = d = 10) sees a
// point as 10·(X, Y)/(10 − Z). Square 0 at z = 0 spans (−1, −1)–(1, 1) on the screen; square 1
// at z = 5 is nearer and spans (0, 0)–(2, 2); triangle 2 at z = −1 faces away. So: 0 and 1 are
// front, 2 back; one minimax (0, 1), inconclusive; square 0 loses edge 1 above y = 0 and edge 2
// right of x = 0 to square 1, and every edge of square 1 shows whole.
TEST(Cli, TraceL09GivesEveryDecisionAndTheVisiblePieces)
{
    const QString scene = writeTemp(QStringLiteral("l09.json"), R"({"polygons": [
        {"vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]},
        {"vertices": [[0, 0, 5], [1, 0, 5], [1, 1, 5], [0, 1, 5]]},
        {"vertices": [[-1, -1, -1], [-1, 1, -1], [1, -1, -1]]}],
        "view": {"theta": -90, "phi": 0, "D": 10, "d": 10}})");
    const QJsonArray records =
        traceJson({QStringLiteral("L09"), QStringLiteral("--scene"), scene})[QStringLiteral("records")].toArray();
    QMap<int, QString> sides;
    int minimax = 0;
    QMap<QPair<int, int>, QJsonArray> pieces;
    for (const QJsonValue& v : records) {
        const QJsonObject r = v.toObject();
        const QJsonObject in = r[QStringLiteral("inputs")].toObject();
        if (r[QStringLiteral("test")] == QStringLiteral("backface") && r[QStringLiteral("step")] == QStringLiteral("backfaces"))
            sides.insert(in[QStringLiteral("polygon")].toInt(), r[QStringLiteral("outcome")].toString());
        if (r[QStringLiteral("test")] == QStringLiteral("minimax")) {
            ++minimax;
            EXPECT_EQ(in[QStringLiteral("a")].toInt(), 0);
            EXPECT_EQ(in[QStringLiteral("b")].toInt(), 1);
            EXPECT_EQ(r[QStringLiteral("outcome")].toString(), QStringLiteral("inconclusive"));
        }
        if (r[QStringLiteral("type")] == QStringLiteral("segment") && r[QStringLiteral("name")] == QStringLiteral("visible"))
            pieces.insert({in[QStringLiteral("polygon")].toInt(), in[QStringLiteral("edge")].toInt()},
                          r[QStringLiteral("pieces")].toArray());
    }
    EXPECT_EQ(sides, (QMap<int, QString>{{0, "front"}, {1, "front"}, {2, "back"}}));
    EXPECT_EQ(minimax, 1);
    ASSERT_EQ(pieces.size(), 8); // four edges of each front square, none of the back triangle
    auto expectPieces = [&](int p, int e, std::vector<std::array<double, 4>> want) {
        const QJsonArray got = pieces[{p, e}];
        ASSERT_EQ(got.size(), static_cast<qsizetype>(want.size())) << p << "." << e;
        for (std::size_t k = 0; k < want.size(); ++k) {
            const QJsonArray a = got[static_cast<qsizetype>(k)][0].toArray(), b = got[static_cast<qsizetype>(k)][1].toArray();
            const double xy[4] = {a[0].toDouble(), a[1].toDouble(), b[0].toDouble(), b[1].toDouble()};
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(xy[c], want[k][static_cast<std::size_t>(c)], 1e-9) << p << "." << e;
        }
    };
    expectPieces(0, 0, {{-1, -1, 1, -1}});
    expectPieces(0, 1, {{1, -1, 1, 0}});
    expectPieces(0, 2, {{0, 1, -1, 1}});
    expectPieces(0, 3, {{-1, 1, -1, -1}});
    expectPieces(1, 0, {{0, 0, 2, 0}});
    expectPieces(1, 2, {{2, 2, 0, 2}});
}

// A scene's own view goes under --set: D comes from the file, θ from the command line; a view
// past a lesson's range is refused in one line.
TEST(Cli, TheScenesViewGoesUnderSet)
{
    const QString scene = writeTemp(QStringLiteral("view.json"),
                                    R"({"polygons": [{"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}],
                                        "view": {"theta": 30, "D": 8}})");
    const QJsonObject params = traceJson({QStringLiteral("L08"), QStringLiteral("--scene"), scene, QStringLiteral("--set"),
                                          QStringLiteral("theta=10")})[QStringLiteral("params")]
                                   .toObject();
    EXPECT_EQ(params[QStringLiteral("theta")].toDouble(), 10);
    EXPECT_EQ(params[QStringLiteral("D")].toDouble(), 8);
    const QString far = writeTemp(QStringLiteral("far.json"),
                                  R"({"polygons": [{"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}], "view": {"D": 1000}})");
    expectRefused({QStringLiteral("trace"), QStringLiteral("L08"), QStringLiteral("--scene"), far},
                  {QStringLiteral("view"), QStringLiteral("D"), QStringLiteral("1000")});
}
