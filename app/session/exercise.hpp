// Predict, then reveal: a lesson file marks a step kind as an exercise, names the record (and
// the field of it) that holds the answer, and gives the question and the hint in each
// language. The answer is read from the same records the step draws, so an exercise can never
// disagree with the lesson; a typed answer is checked with the tolerance the file states.
#pragma once

#include "core/record.hpp"

#include <QHash>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>

namespace cg {
class LessonProgram;
}

namespace cgstep {

// What the student gives: a number (a matrix entry, a scalar such as a grey level), a point
// "x, y", the four bits of an outcode "TBRL", or one of a decision's outcomes.
enum class AnswerKind { Number, Point, Bits, Choice };

// Where the answer is: a scalar by name; a matrix's entry (row, column from 1); a point of a
// points record (from 0); a decision by its test, the first whose inputs match `where`, and its
// outcome or one of its inputs (two for a point, "x" and "y").
struct AnswerSource {
    enum class Type { Scalar, MatrixEntry, Point, Decision } type = Type::Scalar;
    QString record; // the record's name, or the decision's test
    int row = 0, column = 0, index = 0;
    QHash<QString, QString> where;
    QStringList fields; // of a decision: "outcome", an input, or two inputs for a point
};

struct Exercise {
    QString kind; // the step kind it belongs to
    AnswerKind answer = AnswerKind::Number;
    AnswerSource source;
    double tolerance = 0;                     // for numbers and points: the largest error accepted
    QStringList choices;                      // for Choice: the outcome ids offered
    QStringList hides;                        // records (names or tests) not drawn until revealed
    QHash<QString, QString> question, hint;   // language → words, with {placeholders}
    QHash<QString, QString> title;            // while asking, when the step's own title tells the answer
};

struct ExpectedAnswer {
    AnswerKind kind = AnswerKind::Number;
    double number = 0;
    double x = 0, y = 0;
    QString text; // bits or an outcome id
};

enum class AnswerCheck { Right, Wrong, Unreadable };

// The answer the step's records hold, or nullopt when they hold none (a step of that kind that
// ended another way).
std::optional<ExpectedAnswer> expectedAnswer(const Exercise& e, const cg::Step& step);
// Whether `given` (typed, or the outcome id chosen) is the expected answer within the tolerance.
// Numbers are read in the C locale and with the Unicode minus; a point as "x, y" or "(x, y)".
AnswerCheck checkAnswer(const Exercise& e, const ExpectedAnswer& expected, const QString& given);
// The answer as the values panel writes it ("0010", "(10, 7)", "0.866"); an outcome as its id.
QString answerText(const ExpectedAnswer& a);
// The step without the records the exercise hides and the one that holds its answer.
cg::Step concealedStep(const cg::Step& step, const Exercise& e);

// Reads lesson.json's "exercises": {KIND: {...}}; each problem goes to `problem` with the path
// of the field at fault (for its line) and the message.
using ExerciseProblem = std::function<void(const QStringList& path, const QString& message)>;
QHash<QString, Exercise> parseExercises(const QJsonValue& v, const cg::LessonProgram& program,
                                        const ExerciseProblem& problem);

} // namespace cgstep
