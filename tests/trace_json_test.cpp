// The JSON trace's schema (what `cgstep trace L01 --json` prints) and L01's matrices in it.
#include "catalog.hpp"
#include "cli/trace_json.hpp"
#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <gtest/gtest.h>

namespace cgstep {

namespace {

QJsonObject traceL01(const cg::Params& params)
{
    const Lesson* l01 = builtInCatalog().find(QStringLiteral("L01"));
    LessonSession s;
    s.open(l01, params, l01->program->defaultScene());
    // Through text and back, as a consumer of the command's output reads it.
    const QByteArray text = QJsonDocument(traceToJson(QStringLiteral("L01"), s.params(), s.steps())).toJson();
    return QJsonDocument::fromJson(text).object();
}

QJsonObject findMatrix(const QJsonArray& records, const QString& step, const QString& name)
{
    for (const QJsonValue& v : records) {
        const QJsonObject r = v.toObject();
        if (r[QStringLiteral("type")] == QStringLiteral("matrix") && r[QStringLiteral("step")] == step &&
            r[QStringLiteral("name")] == name)
            return r;
    }
    return {};
}

void expectRows(const QJsonObject& m, const std::vector<std::vector<double>>& want)
{
    const QJsonArray rows = m[QStringLiteral("rows")].toArray();
    ASSERT_EQ(rows.size(), static_cast<qsizetype>(want.size())) << m[QStringLiteral("name")].toString().toStdString();
    for (std::size_t r = 0; r < want.size(); ++r) {
        const QJsonArray row = rows[static_cast<qsizetype>(r)].toArray();
        ASSERT_EQ(row.size(), static_cast<qsizetype>(want[r].size()));
        for (std::size_t c = 0; c < want[r].size(); ++c)
            EXPECT_NEAR(row[static_cast<qsizetype>(c)].toDouble(), want[r][c], 1e-12) << "row " << r << " col " << c;
    }
}

} // namespace

TEST(TraceJson, TopLevelShape)
{
    const QJsonObject t = traceL01({});
    EXPECT_EQ(t[QStringLiteral("lesson")].toString(), QStringLiteral("L01"));
    const QJsonObject p = t[QStringLiteral("params")].toObject();
    for (const char* name : {"theta", "sx", "sy", "L", "M", "mu", "count"})
        EXPECT_TRUE(p.contains(QLatin1String(name))) << name;
    EXPECT_EQ(p[QStringLiteral("theta")].toDouble(), 30);
    EXPECT_TRUE(t[QStringLiteral("records")].isArray());
    EXPECT_EQ(t[QStringLiteral("steps")].toArray().size(), 16);
}

TEST(TraceJson, EveryRecordFollowsItsSchema)
{
    const QJsonObject t = traceL01({});
    QSet<QString> stepIds;
    for (const QJsonValue& s : t[QStringLiteral("steps")].toArray()) stepIds.insert(s[QStringLiteral("id")].toString());
    const QJsonArray records = t[QStringLiteral("records")].toArray();
    ASSERT_GT(records.size(), 40);
    for (const QJsonValue& v : records) {
        const QJsonObject r = v.toObject();
        const QString type = r[QStringLiteral("type")].toString();
        ASSERT_TRUE(stepIds.contains(r[QStringLiteral("step")].toString())) << type.toStdString();
        if (type == QStringLiteral("matrix")) {
            ASSERT_TRUE(r[QStringLiteral("name")].isString());
            // A 2×2 or 3×3 matrix, or a point as a row [x y] or [x y 1] (p and p′).
            const QJsonArray rows = r[QStringLiteral("rows")].toArray();
            ASSERT_TRUE(rows.size() >= 1 && rows.size() <= 3) << r[QStringLiteral("name")].toString().toStdString();
            const qsizetype cols = rows[0].toArray().size();
            ASSERT_TRUE(cols == 2 || cols == 3) << r[QStringLiteral("name")].toString().toStdString();
            if (rows.size() > 1) EXPECT_EQ(cols, rows.size()) << r[QStringLiteral("name")].toString().toStdString();
            for (const QJsonValue& row : rows) {
                ASSERT_EQ(row.toArray().size(), cols);
                for (const QJsonValue& x : row.toArray()) EXPECT_TRUE(x.isDouble());
            }
            // The symbolic form has the same shape and holds strings.
            const QJsonArray sym = r[QStringLiteral("symbolic")].toArray();
            ASSERT_EQ(sym.size(), rows.size()) << r[QStringLiteral("name")].toString().toStdString();
            for (const QJsonValue& row : sym) {
                ASSERT_EQ(row.toArray().size(), cols);
                for (const QJsonValue& x : row.toArray()) EXPECT_TRUE(x.isString());
            }
        } else if (type == QStringLiteral("points")) {
            EXPECT_TRUE(r[QStringLiteral("name")].isString());
            for (const QJsonValue& pt : r[QStringLiteral("points")].toArray()) {
                ASSERT_EQ(pt.toArray().size(), 2);
                EXPECT_TRUE(pt.toArray()[0].isDouble());
            }
        } else if (type == QStringLiteral("decision")) {
            EXPECT_TRUE(r[QStringLiteral("test")].isString());
            EXPECT_TRUE(r[QStringLiteral("inputs")].isObject());
            EXPECT_TRUE(r[QStringLiteral("outcome")].isString());
        } else {
            EXPECT_EQ(type, QStringLiteral("scalar"));
            EXPECT_TRUE(r[QStringLiteral("value")].isDouble());
        }
    }
}

TEST(TraceJson, CompositeMatricesWorkedByHand)
{
    // θ = 90, L = 3, M = 2: T = T1·T2·T3 has bottom row (−5, 1) (see transform2d_test).
    const QJsonArray r = traceL01({{"theta", 90}, {"L", 3}, {"M", 2}})[QStringLiteral("records")].toArray();
    const QString step = QStringLiteral("composite_t3");
    expectRows(findMatrix(r, step, QStringLiteral("T1")), {{1, 0, 0}, {0, 1, 0}, {3, 2, 1}});
    expectRows(findMatrix(r, step, QStringLiteral("T2")), {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}});
    expectRows(findMatrix(r, step, QStringLiteral("T3")), {{1, 0, 0}, {0, 1, 0}, {-3, -2, 1}});
    const QJsonObject T = findMatrix(r, step, QStringLiteral("T"));
    expectRows(T, {{0, 1, 0}, {-1, 0, 0}, {-5, 1, 1}});
    EXPECT_EQ(T[QStringLiteral("product_of")].toArray(), (QJsonArray{"T1", "T2", "T3"}));
    EXPECT_EQ(findMatrix(r, step, QStringLiteral("T1"))[QStringLiteral("symbolic")].toArray()[2].toArray(),
              (QJsonArray{"L", "M", "1"}));
}

TEST(TraceJson, NoNegativeZero)
{
    // cos 90° · something may come out −0; the trace says 0.
    const QByteArray text = QJsonDocument(traceL01({{"theta", 90}})).toJson(QJsonDocument::Compact);
    EXPECT_FALSE(text.contains("-0,"));
    EXPECT_FALSE(text.contains("-0]"));
}

TEST(TraceJson, FixedPointDecision)
{
    const QJsonArray r = traceL01({{"L", 3}, {"M", 2}})[QStringLiteral("records")].toArray();
    int seen = 0;
    for (const QJsonValue& v : r) {
        const QJsonObject d = v.toObject();
        if (d[QStringLiteral("type")] != QStringLiteral("decision") ||
            d[QStringLiteral("step")] != QStringLiteral("fixed_point"))
            continue;
        const QJsonObject in = d[QStringLiteral("inputs")].toObject();
        if (in[QStringLiteral("x")].toDouble() == -3 && in[QStringLiteral("y")].toDouble() == -2) {
            EXPECT_EQ(d[QStringLiteral("outcome")].toString(), QStringLiteral("fixed"));
            ++seen;
        }
        if (in[QStringLiteral("x")].toDouble() == 3 && in[QStringLiteral("y")].toDouble() == 2) {
            EXPECT_EQ(d[QStringLiteral("outcome")].toString(), QStringLiteral("moved"));
            ++seen;
        }
    }
    EXPECT_EQ(seen, 2);
}

} // namespace cgstep

namespace cgstep {

// The lesson text reads numbers from the step's own records, in the values panel's format.
TEST(RecordValues, ScalarsMatrixEntriesAndPointsOfTheStep)
{
    LessonSession s;
    s.setLesson(builtInCatalog().find(QStringLiteral("L01")));
    s.setParams(s.lesson()->program->withDefaults({{"theta", 90}, {"L", 3}, {"M", 2}, {"mu", 0.5}}));
    const int t3 = s.indexOfStep(QStringLiteral("composite_t3")), nest = s.indexOfStep(QStringLiteral("nest_one"));
    const int rotate = s.indexOfStep(QStringLiteral("rotate"));
    // θ = 90, (L, M) = (3, 2): T's bottom row is (L cos θ − M sin θ − L, L sin θ + M cos θ − M) = (−5, 1).
    EXPECT_EQ(s.recordValue(t3, QStringLiteral("T[3,1]")), QStringLiteral("\u22125"));
    EXPECT_EQ(s.recordValue(t3, QStringLiteral("T[3,2]")), QStringLiteral("1"));
    EXPECT_EQ(s.recordValue(t3, QStringLiteral("T[4,1]")), std::nullopt); // no fourth row
    // μ = ½: α = atan(1) = 45°.
    EXPECT_EQ(s.recordValue(nest, QStringLiteral("alpha")), QStringLiteral("45"));
    // The first vertex (1, 1) turned by 90° is (−1, 1).
    EXPECT_EQ(s.recordValue(rotate, QStringLiteral("rotated[0]")), QStringLiteral("(\u22121, 1)"));
    EXPECT_EQ(s.recordValue(rotate, QStringLiteral("rotated[0].y")), QStringLiteral("1"));
    EXPECT_EQ(s.recordValue(rotate, QStringLiteral("nothing")), std::nullopt);
}

} // namespace cgstep

namespace cgstep {

// No step's text shows a {placeholder} unfilled, in either language, at the defaults or at any
// parameter's extremes: each names a parameter, a variable or a record the step has.
TEST(RecordValues, EveryPlaceholderOfEveryStepIsFilled)
{
    static const QRegularExpression left(QStringLiteral(R"(\{[A-Za-z_][A-Za-z0-9_\x{00b7}\x{2032}]*(\[[0-9,]+\])?(\.[xyz])?\})"));
    for (const Lesson& lesson : builtInCatalog().lessons) {
        std::vector<cg::Params> runs = {lesson.program->defaults()};
        for (const auto& p : lesson.program->params())
            for (double v : {p.min, p.max}) runs.push_back(lesson.program->withDefaults({{p.name, v}}));
        for (const cg::Params& params : runs) {
            LessonSession s; // one run; its texts read in each language
            s.open(&lesson, params, lesson.program->defaultScene());
            for (const QString& lang : Language::codes()) {
                Language::instance().set(lang);
                for (int i = 0; i < s.stepCount(); ++i) {
                    const QString text = s.stepTitle(i) + u'\n' + s.stepBody(i);
                    const auto m = left.match(text);
                    EXPECT_FALSE(m.hasMatch()) << lesson.id.toStdString() << " " << lang.toStdString() << " "
                                               << s.steps()[static_cast<std::size_t>(i)].id << ": " << m.captured(0).toStdString();
                }
            }
        }
    }
    Language::instance().set(QStringLiteral("en"));
}

} // namespace cgstep
