// Golden traces: every lesson's `cgstep trace --json` at its defaults and at one other set of
// parameters, compared with tests/golden/Lxx.json (strings exactly, numbers to 1e-12). They
// guard the lessons' numbers through refactors; CGSTEP_UPDATE_GOLDEN=1 rewrites the files, and
// the commit that does so says which records changed and why.
#include "catalog.hpp"
#include "cli/cli.hpp"
#include "cli/trace_json.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"
#include "session/scene_file.hpp"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace cgstep {

namespace {

const QString kGolden = QStringLiteral(CGSTEP_SOURCE_DIR "/tests/golden");

struct GoldenRun {
    QString name;    // "default" or "other"
    QStringList set; // --set NAME=VALUE
    QString scene;   // a scene file in tests/golden, or none
};

struct Case {
    const char* lesson;
    std::vector<GoldenRun> runs;
};

// One other set per lesson, chosen to reach the branches the defaults do not: negative factors,
// a mirror, angles past 90°, vertices behind the eye (L06), a wide depth range (L07), another
// view, scene and frame (L10); the piercing pair, fig 2.19's triangles and two boxes (L09); a
// view from below, near enough that faces cross the near plane (L08).
const std::vector<Case>& cases()
{
    static const std::vector<Case> all = {
        {"L01",
         {{"default", {}, {}}, {"other", {"theta=135", "sx=-1.5", "sy=3", "L=-2", "M=4", "mu=0.3", "count=5"}, {}}}},
        {"L02", {{"default", {}, {}}, {"other", {}, "L02-other-scene.json"}}},
        {"L03",
         {{"default", {}, {}},
          {"other",
           {"display=hercules", "xwmin=-2", "ywmin=-1", "xwmax=12", "ywmax=9", "xvmin=0", "yvmin=0", "xvmax=720",
            "yvmax=348", "L=10", "M=340"},
           "L03-other-scene.json"}}},
        {"L04",
         {{"default", {}, {}},
          {"other",
           {"D=10", "theta=-60", "phi=120", "L=-1", "M=0.5", "N=2", "A=-1", "E=2", "I=1.5", "angle=-45"},
           {}}}},
        {"L05", {{"default", {}, {}}, {"other", {"L=-2", "M=1", "N=3", "px=-4", "py=6", "pz=-1", "angle=120"}, {}}}},
        {"L06", {{"default", {}, {}}, {"other", {"theta=200", "phi=30", "D=3", "d=2", "S=1"}, {}}}},
        {"L07", {{"default", {}, {}}, {"other", {"K1=0.5", "K2=200", "levels=8"}, {}}}},
        {"L08", {{"default", {}, {}}, {"other", {"theta=150", "phi=120", "D=3", "model=two_boxes"}, {}}}},
        {"L09",
         {{"default", {}, {}},
          {"other", {"model=piercing", "theta=-30", "phi=70"}, {}},
          {"triangles", {"model=triangles"}, {}},
          {"two_boxes", {"model=two_boxes", "theta=-40"}, {}}}},
        {"L11", {{"default", {}, {}}, {"other", {"ka=0", "n=80", "light_theta=150", "light_phi=100", "size=32", "rings=4", "segments=6", "probe_column=0", "probe_row=0"}, {}}}},
        {"L12",
         {{"default", {}, {}},
          {"fig3_13b", {"view_theta=56", "view_phi=56", "light_theta=60", "light_phi=50", "facet=389"}, {}},
          {"backlit", {"light_theta=180", "light_phi=90", "hidden=no", "facet=1"}, {}}}},
        {"L10",
         {{"default", {}, {}},
          {"other", {"theta=30", "phi=80", "model=two_boxes", "columns=16", "size=32", "probe_column=10", "probe_row=20"}, {}}}},
    };
    return all;
}

// A drawing of hundreds of points (L12's 600 facets on every step) is kept as its count and
// the sums of its coordinates: a change still shows, and the file stays small enough to read.
QJsonValue summarised(const QJsonValue& v)
{
    constexpr qsizetype kMaxPoints = 256;
    if (v.isArray()) {
        QJsonArray out;
        for (const QJsonValue& x : v.toArray()) out.append(summarised(x));
        return out;
    }
    if (!v.isObject()) return v;
    QJsonObject o = v.toObject();
    for (const QString& k : o.keys()) {
        const QJsonValue x = o[k];
        if (k == QLatin1String("points") && x.isArray() && x.toArray().size() > kMaxPoints) {
            QJsonArray sums;
            for (const QJsonValue& p : x.toArray()) {
                const QJsonArray c = p.toArray();
                for (qsizetype i = 0; i < c.size(); ++i) {
                    if (sums.size() <= i) sums.append(0.0);
                    sums[i] = sums[i].toDouble() + c[i].toDouble();
                }
            }
            o[k] = QJsonObject{{QStringLiteral("count"), x.toArray().size()}, {QStringLiteral("sums"), sums}};
        } else {
            o[k] = summarised(x);
        }
    }
    return o;
}

QJsonObject traceOf(const Lesson& lesson, const GoldenRun& run)
{
    QString error;
    const auto params = parseSettings(lesson, run.set, &error);
    EXPECT_TRUE(params) << error.toStdString();
    std::optional<cg::Scene> scene = lesson.program->defaultScene();
    if (!run.scene.isEmpty()) {
        scene = readSceneFile(QDir(kGolden).filePath(run.scene), lesson.program->defaultScene(), &error);
        EXPECT_TRUE(scene) << error.toStdString();
    }
    LessonSession s;
    s.open(&lesson, params.value_or(cg::Params{}), scene.value_or(lesson.program->defaultScene()));
    // Through text and back, as the command's reader sees it.
    const QByteArray text = QJsonDocument(traceToJson(lesson.id, s.params(), s.steps())).toJson();
    return summarised(QJsonDocument::fromJson(text).object()).toObject();
}

bool sameNumber(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

// The first difference between two JSON values, as "path: want … got …", or nothing.
std::string difference(const QJsonValue& want, const QJsonValue& got, const std::string& path)
{
    auto say = [&](const std::string& what) { return path + ": " + what; };
    if (want.type() != got.type()) return say("type differs");
    switch (want.type()) {
    case QJsonValue::Double:
        return sameNumber(want.toDouble(), got.toDouble())
                   ? std::string()
                   : say("want " + std::to_string(want.toDouble()) + ", got " + std::to_string(got.toDouble()));
    case QJsonValue::Array: {
        const QJsonArray a = want.toArray(), b = got.toArray();
        if (a.size() != b.size())
            return say("want " + std::to_string(a.size()) + " items, got " + std::to_string(b.size()));
        for (qsizetype i = 0; i < a.size(); ++i)
            if (auto d = difference(a[i], b[i], path + "[" + std::to_string(i) + "]"); !d.empty()) return d;
        return {};
    }
    case QJsonValue::Object: {
        const QJsonObject a = want.toObject(), b = got.toObject();
        if (a.keys() != b.keys())
            return say("keys differ: want " + a.keys().join(u',').toStdString() + ", got " +
                       b.keys().join(u',').toStdString());
        // A record names its step: say which, so that a failure points at the lesson's step.
        const std::string where = a.contains(QLatin1String("step"))
                                      ? path + "(" + a[QLatin1String("step")].toString().toStdString() + " " +
                                            a[QLatin1String("name")].toString().toStdString() + ")"
                                      : path;
        for (const QString& k : a.keys())
            if (auto d = difference(a[k], b[k], where + "." + k.toStdString()); !d.empty()) return d;
        return {};
    }
    default: return want == got ? std::string() : say("differs");
    }
}

// JSON with every array of plain values on one line: a point, a matrix row, a record's inputs
// read as one line each in a diff, so a changed record is easy to find.
void writeCompact(const QJsonValue& v, QByteArray& out, int indent)
{
    auto plain = [](const QJsonValue& x) { return !x.isArray() && !x.isObject(); };
    auto flat = [&](const QJsonArray& a) {
        return std::all_of(a.begin(), a.end(), [&](const QJsonValue& x) {
            return plain(x) || (x.isArray() && std::all_of(x.toArray().begin(), x.toArray().end(), plain));
        });
    };
    const QByteArray pad(indent + 2, ' ');
    if (v.isArray() && flat(v.toArray())) {
        out += QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact);
    } else if (v.isArray()) {
        const QJsonArray a = v.toArray();
        out += "[\n";
        for (qsizetype i = 0; i < a.size(); ++i) {
            out += pad;
            writeCompact(a[i], out, indent + 2);
            out += i + 1 < a.size() ? ",\n" : "\n";
        }
        out += QByteArray(indent, ' ') + "]";
    } else if (v.isObject()) {
        const QJsonObject o = v.toObject();
        out += "{\n";
        const QStringList keys = o.keys();
        for (qsizetype i = 0; i < keys.size(); ++i) {
            out += pad + QJsonDocument(QJsonArray{keys[i]}).toJson(QJsonDocument::Compact).mid(1).chopped(1) + ": ";
            writeCompact(o[keys[i]], out, indent + 2);
            out += i + 1 < keys.size() ? ",\n" : "\n";
        }
        out += QByteArray(indent, ' ') + "}";
    } else {
        out += QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact).mid(1).chopped(1);
    }
}

class GoldenTrace : public ::testing::TestWithParam<Case> {};

void PrintTo(const Case& c, std::ostream* os) { *os << c.lesson; }

} // namespace

TEST_P(GoldenTrace, MatchesTheStoredTrace)
{
    const Case& c = GetParam();
    const Lesson* lesson = builtInCatalog().find(QLatin1String(c.lesson));
    ASSERT_NE(lesson, nullptr);
    QJsonObject runs;
    for (const GoldenRun& run : c.runs) {
        QJsonObject entry{{"set", QJsonArray::fromStringList(run.set)}, {"trace", traceOf(*lesson, run)}};
        if (!run.scene.isEmpty()) entry.insert(QStringLiteral("scene"), run.scene);
        runs.insert(run.name, entry);
    }
    const QString path = QDir(kGolden).filePath(QLatin1String(c.lesson) + QStringLiteral(".json"));
    if (qEnvironmentVariableIntValue("CGSTEP_UPDATE_GOLDEN") == 1) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
        QByteArray text;
        writeCompact(runs, text, 0);
        f.write(text + "\n");
        GTEST_SKIP() << "rewrote " << path.toStdString();
    }
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString() << " is missing: run with CGSTEP_UPDATE_GOLDEN=1";
    const QJsonObject stored = QJsonDocument::fromJson(f.readAll()).object();
    for (const GoldenRun& run : c.runs) {
        const std::string d = difference(stored[run.name].toObject()[QLatin1String("trace")],
                                         runs[run.name].toObject()[QLatin1String("trace")], run.name.toStdString());
        EXPECT_TRUE(d.empty()) << c.lesson << " " << d;
    }
}

INSTANTIATE_TEST_SUITE_P(Lessons, GoldenTrace, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.lesson); });

} // namespace cgstep
