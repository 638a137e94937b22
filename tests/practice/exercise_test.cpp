// Exercises: the answer read from a step's records, and a given answer checked against it with
// the stated tolerance. Every kind: a right answer, a wrong one, and one at the tolerance's edge.
#include "session/exercise.hpp"

#include "core/program.hpp"

#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>

namespace cgstep {
namespace {

Exercise numberExercise(double tolerance)
{
    Exercise e;
    e.answer = AnswerKind::Number;
    e.source.type = AnswerSource::Type::MatrixEntry;
    e.source.record = QStringLiteral("R");
    e.source.row = 2;
    e.source.column = 1;
    e.tolerance = tolerance;
    return e;
}

// R for θ = 30° as the thesis writes it: [cos θ  sin θ; −sin θ  cos θ].
cg::Step rotationStep()
{
    cg::Step s;
    s.id = s.kind = "rotate";
    cg::MatrixRecord r;
    r.name = "R";
    r.rows = r.cols = 2;
    r.values = {0.8660254, 0.5, -0.5, 0.8660254};
    s.records.push_back(r);
    cg::PointsRecord p;
    p.name = "rotated";
    p.points = {cg::Vec3{0.3660254, 1.3660254, 0}};
    s.records.push_back(p);
    return s;
}

cg::Step outcodeStep()
{
    cg::Step s;
    s.id = "seg4.outcodes";
    s.kind = "clip_outcodes";
    s.records.push_back(cg::DecisionRecord{"endpoint_code", {{"endpoint", std::int64_t{1}}, {"code", std::string("0000")}}, "inside"});
    s.records.push_back(cg::DecisionRecord{"endpoint_code", {{"endpoint", std::int64_t{2}}, {"code", std::string("0010")}}, "outside"});
    s.records.push_back(cg::DecisionRecord{"intersect", {{"x", 10.0}, {"y", 7.0}}, "moved"});
    return s;
}

TEST(MatrixEntry, IsReadByRowAndColumnFromOne)
{
    const auto a = expectedAnswer(numberExercise(0.001), rotationStep());
    ASSERT_TRUE(a);
    EXPECT_DOUBLE_EQ(a->number, -0.5); // row 2, column 1: −sin 30°
}

TEST(MatrixEntry, RightWrongAndAtTheToleranceEdge)
{
    const Exercise e = numberExercise(0.01);
    const ExpectedAnswer a = *expectedAnswer(e, rotationStep());
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("-0.5")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("\u22120.5")), AnswerCheck::Right); // the Unicode minus
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("-0.49")), AnswerCheck::Right);    // exactly 0.01 off
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("-0.51")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("-0.489")), AnswerCheck::Wrong);   // 0.011 off
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0.5")), AnswerCheck::Wrong);      // the sign is the point
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("-0,5")), AnswerCheck::Right);     // a decimal comma
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("half")), AnswerCheck::Unreadable);
    EXPECT_EQ(checkAnswer(e, a, QString()), AnswerCheck::Unreadable);
}

TEST(MatrixEntry, OutsideTheMatrixAsksNothing)
{
    Exercise e = numberExercise(0);
    e.source.row = 3;
    EXPECT_FALSE(expectedAnswer(e, rotationStep()));
}

TEST(Point, FromAPointsRecordWithinTheTolerance)
{
    Exercise e;
    e.answer = AnswerKind::Point;
    e.source.type = AnswerSource::Type::Point;
    e.source.record = QStringLiteral("rotated");
    e.tolerance = 0.01;
    const ExpectedAnswer a = *expectedAnswer(e, rotationStep());
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0.366, 1.366")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("(0.37, 1.37)")), AnswerCheck::Right); // 0.0040 off each way
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0.3760254 1.3660254")), AnswerCheck::Right); // x exactly 0.01 off
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0.38, 1.366")), AnswerCheck::Wrong);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("1.366, 0.366")), AnswerCheck::Wrong); // x and y swapped
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0.366")), AnswerCheck::Unreadable);
    EXPECT_EQ(answerText(a), QStringLiteral("(0.366, 1.366)"));
}

TEST(Point, FromADecisionsTwoInputs)
{
    Exercise e;
    e.answer = AnswerKind::Point;
    e.source.type = AnswerSource::Type::Decision;
    e.source.record = QStringLiteral("intersect");
    e.source.fields = {QStringLiteral("x"), QStringLiteral("y")};
    e.tolerance = 0.05;
    const ExpectedAnswer a = *expectedAnswer(e, outcodeStep());
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("10, 7")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("10.05, 6.95")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("10, 7.06")), AnswerCheck::Wrong);
}

TEST(Bits, TheDecisionWhoseInputsMatch)
{
    Exercise e;
    e.answer = AnswerKind::Bits;
    e.source.type = AnswerSource::Type::Decision;
    e.source.record = QStringLiteral("endpoint_code");
    e.source.where.insert(QStringLiteral("endpoint"), QStringLiteral("2"));
    e.source.fields = {QStringLiteral("code")};
    const ExpectedAnswer a = *expectedAnswer(e, outcodeStep());
    EXPECT_EQ(a.text, QStringLiteral("0010")); // P2 = (12, 8) lies right of x = 10 only
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0010")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0 0 1 0")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0100")), AnswerCheck::Wrong); // B instead of R
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0000")), AnswerCheck::Wrong); // P1's code
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("010")), AnswerCheck::Unreadable);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("0012")), AnswerCheck::Unreadable);
}

TEST(Choice, AnOutcomeOffered)
{
    Exercise e;
    e.answer = AnswerKind::Choice;
    e.source.type = AnswerSource::Type::Decision;
    e.source.record = QStringLiteral("endpoint_code");
    e.source.where.insert(QStringLiteral("endpoint"), QStringLiteral("1"));
    e.choices = {QStringLiteral("inside"), QStringLiteral("outside")};
    const ExpectedAnswer a = *expectedAnswer(e, outcodeStep());
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("inside")), AnswerCheck::Right);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("outside")), AnswerCheck::Wrong);
    EXPECT_EQ(checkAnswer(e, a, QStringLiteral("partial")), AnswerCheck::Unreadable); // not offered
}

TEST(Choice, AnOutcomeNotOfferedAsksNothing)
{
    Exercise e;
    e.answer = AnswerKind::Choice;
    e.source.type = AnswerSource::Type::Decision;
    e.source.record = QStringLiteral("intersect");
    e.choices = {QStringLiteral("inside"), QStringLiteral("outside")};
    EXPECT_FALSE(expectedAnswer(e, outcodeStep())); // "moved" is no choice of this exercise
}

TEST(Concealed, LeavesOutTheAnswerAndWhatItHides)
{
    Exercise e = numberExercise(0);
    e.hides = {QStringLiteral("rotated")};
    const cg::Step s = concealedStep(rotationStep(), e);
    EXPECT_TRUE(s.records.empty());
    Exercise bits;
    bits.source.type = AnswerSource::Type::Decision;
    bits.source.record = QStringLiteral("endpoint_code");
    EXPECT_EQ(concealedStep(outcodeStep(), bits).records.size(), 1u); // the intersect decision stays
}

// The lesson file's form, with a problem for each field at fault.
QStringList problemsOf(const char* json)
{
    QStringList out;
    struct : cg::LessonProgram {
        std::string_view id() const override { return "T"; }
        const std::vector<cg::ParamSpec>& params() const override
        {
            static const std::vector<cg::ParamSpec> none;
            return none;
        }
        std::vector<std::string> stepKinds() const override { return {"rotate"}; }
        void run(const cg::Params&, const cg::Scene&, cg::Recorder&) const override {}
    } program;
    parseExercises(QJsonDocument::fromJson(json).object().value(QStringLiteral("exercises")), program,
                   [&](const QStringList& path, const QString& m) { out << path.join(u'.') + QStringLiteral(": ") + m; });
    return out;
}

TEST(LessonFile, AWellFormedExerciseHasNoProblem)
{
    EXPECT_EQ(problemsOf(R"({"exercises": {"rotate": {"answer": "number", "from": {"matrix": "R", "entry": [2, 1]},
        "tolerance": 0.01, "question": {"en": "q", "th": "ถาม"}, "hint": {"en": "h", "th": "ใบ้"}}}})"),
              QStringList());
}

TEST(LessonFile, EachFaultIsNamed)
{
    const QStringList p = problemsOf(R"({"exercises": {
        "nosuch": {"answer": "number"},
        "rotate": {"answer": "bits", "from": {"matrix": "R", "entry": [2, 1]}, "question": {"en": "q"}, "hint": {"en": "h", "th": "ใบ้"}}}})");
    ASSERT_EQ(p.size(), 2) << p.join(u'\n').toStdString();
    EXPECT_TRUE(p[0].startsWith(QStringLiteral("nosuch: exercises: \"nosuch\" is not a step of T"))) << p[0].toStdString();
    EXPECT_TRUE(p[1].startsWith(QStringLiteral("rotate.answer: exercises.rotate: this answer cannot come from that record")))
        << p[1].toStdString();
    const QStringList words = problemsOf(R"({"exercises": {"rotate": {"answer": "number", "from": {"scalar": "s"},
        "question": {"en": "q"}, "hint": {"en": "h", "th": "ใบ้"}}}})");
    ASSERT_EQ(words.size(), 1);
    EXPECT_EQ(words[0], QStringLiteral("rotate.question: exercises.rotate.question: no \"th\" text (every exercise needs every language)"));
}

} // namespace
} // namespace cgstep
