#include "session/exercise.hpp"

#include "core/program.hpp"
#include "session/language.hpp"
#include "session/loader_text.hpp"
#include "session/number_format.hpp"

#include <QJsonArray>
#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>
#include <variant>

namespace cgstep {

namespace {

QString valueText(const cg::Value& v)
{
    if (const auto* d = std::get_if<double>(&v)) return formatNumber(*d);
    if (const auto* i = std::get_if<std::int64_t>(&v)) return QString::number(*i);
    if (const auto* b = std::get_if<bool>(&v)) return *b ? QStringLiteral("true") : QStringLiteral("false");
    return QString::fromStdString(std::get<std::string>(v));
}

std::optional<double> valueNumber(const cg::Value& v)
{
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    return std::nullopt;
}

const cg::Value* input(const cg::DecisionRecord& d, const QString& name)
{
    for (const auto& [k, v] : d.inputs)
        if (QString::fromStdString(k) == name) return &v;
    return nullptr;
}

const cg::DecisionRecord* findDecision(const AnswerSource& s, const cg::Step& step)
{
    for (const cg::Record& r : step.records) {
        const auto* d = std::get_if<cg::DecisionRecord>(&r);
        if (!d || QString::fromStdString(d->test) != s.record) continue;
        bool all = true;
        for (auto it = s.where.begin(); it != s.where.end() && all; ++it) {
            const cg::Value* v = input(*d, it.key());
            all = v && valueText(*v) == it.value();
        }
        if (all) return d;
    }
    return nullptr;
}

// A number as a student types it: "0.5", "−3", "-3", "1e-3"; a comma is a decimal point only
// when it is the number's one separator.
std::optional<double> readNumber(QString t)
{
    t = t.trimmed();
    t.replace(QChar(0x2212), u'-');
    if (t.count(u',') == 1 && !t.contains(u'.')) t.replace(u',', u'.');
    static const QRegularExpression number(QStringLiteral("^[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?$"));
    if (!number.match(t).hasMatch()) return std::nullopt;
    return t.toDouble();
}

// "x, y", "(x, y)", "x y" or "x; y".
std::optional<std::pair<double, double>> readPoint(QString t)
{
    t = t.trimmed();
    if (t.startsWith(u'(') && t.endsWith(u')')) t = t.mid(1, t.size() - 2);
    t.replace(QChar(0x2212), u'-');
    static const QRegularExpression split(QStringLiteral("\\s*[,;]\\s*|\\s+"));
    const QStringList parts = t.split(split, Qt::SkipEmptyParts);
    if (parts.size() != 2) return std::nullopt;
    const auto x = readNumber(parts[0]), y = readNumber(parts[1]);
    if (!x || !y) return std::nullopt;
    return std::pair{*x, *y};
}

bool isRecordNamed(const cg::Record& r, const QString& name)
{
    return std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, cg::DecisionRecord>)
                return QString::fromStdString(x.test) == name;
            else
                return QString::fromStdString(x.name) == name;
        },
        r);
}

} // namespace

std::optional<ExpectedAnswer> expectedAnswer(const Exercise& e, const cg::Step& step)
{
    ExpectedAnswer a;
    a.kind = e.answer;
    const AnswerSource& s = e.source;
    switch (s.type) {
    case AnswerSource::Type::Scalar:
        for (const cg::Record& r : step.records)
            if (const auto* x = std::get_if<cg::ScalarRecord>(&r); x && QString::fromStdString(x->name) == s.record) {
                a.number = x->value;
                return a;
            }
        return std::nullopt;
    case AnswerSource::Type::MatrixEntry:
        for (const cg::Record& r : step.records)
            if (const auto* m = std::get_if<cg::MatrixRecord>(&r); m && QString::fromStdString(m->name) == s.record) {
                if (s.row < 1 || s.row > m->rows || s.column < 1 || s.column > m->cols) return std::nullopt;
                a.number = m->at(s.row - 1, s.column - 1);
                return a;
            }
        return std::nullopt;
    case AnswerSource::Type::Point:
        for (const cg::Record& r : step.records)
            if (const auto* p = std::get_if<cg::PointsRecord>(&r); p && QString::fromStdString(p->name) == s.record) {
                if (s.index < 0 || s.index >= static_cast<int>(p->points.size()) || !p->points[s.index]) return std::nullopt;
                a.x = p->points[s.index]->x;
                a.y = p->points[s.index]->y;
                return a;
            }
        return std::nullopt;
    case AnswerSource::Type::Decision: {
        const cg::DecisionRecord* d = findDecision(s, step);
        if (!d) return std::nullopt;
        if (e.answer == AnswerKind::Point) {
            const cg::Value* x = input(*d, s.fields.value(0));
            const cg::Value* y = input(*d, s.fields.value(1));
            if (!x || !y || !valueNumber(*x) || !valueNumber(*y)) return std::nullopt;
            a.x = *valueNumber(*x);
            a.y = *valueNumber(*y);
            return a;
        }
        const QString field = s.fields.value(0, QStringLiteral("outcome"));
        if (field == QLatin1String("outcome")) {
            a.text = QString::fromStdString(d->outcome);
            // An outcome the exercise does not offer (a case it was not written for) asks nothing.
            if (e.answer == AnswerKind::Choice && !e.choices.contains(a.text)) return std::nullopt;
            return a;
        }
        const cg::Value* v = input(*d, field);
        if (!v) return std::nullopt;
        if (e.answer == AnswerKind::Number) {
            if (!valueNumber(*v)) return std::nullopt;
            a.number = *valueNumber(*v);
        } else {
            a.text = valueText(*v);
        }
        return a;
    }
    }
    return std::nullopt;
}

AnswerCheck checkAnswer(const Exercise& e, const ExpectedAnswer& expected, const QString& given)
{
    // The tolerance with a little room for the decimal text of a number: 0.1 + 0.2 is 0.3.
    const double tol = e.tolerance + 1e-9 * (1 + std::abs(expected.number) + std::abs(expected.x) + std::abs(expected.y));
    switch (expected.kind) {
    case AnswerKind::Number: {
        const auto v = readNumber(given);
        if (!v) return AnswerCheck::Unreadable;
        return std::abs(*v - expected.number) <= tol ? AnswerCheck::Right : AnswerCheck::Wrong;
    }
    case AnswerKind::Point: {
        const auto p = readPoint(given);
        if (!p) return AnswerCheck::Unreadable;
        return std::abs(p->first - expected.x) <= tol && std::abs(p->second - expected.y) <= tol ? AnswerCheck::Right
                                                                                               : AnswerCheck::Wrong;
    }
    case AnswerKind::Bits: {
        QString bits = given;
        bits.remove(QRegularExpression(QStringLiteral("\\s")));
        static const QRegularExpression fourBits(QStringLiteral("^[01]{4}$"));
        if (!fourBits.match(bits).hasMatch()) return AnswerCheck::Unreadable;
        return bits == expected.text ? AnswerCheck::Right : AnswerCheck::Wrong;
    }
    case AnswerKind::Choice:
        if (!e.choices.contains(given)) return AnswerCheck::Unreadable;
        return given == expected.text ? AnswerCheck::Right : AnswerCheck::Wrong;
    }
    return AnswerCheck::Unreadable;
}

QString answerText(const ExpectedAnswer& a)
{
    switch (a.kind) {
    case AnswerKind::Number: return formatNumber(a.number);
    case AnswerKind::Point: return QStringLiteral("(%1, %2)").arg(formatNumber(a.x), formatNumber(a.y));
    case AnswerKind::Bits:
    case AnswerKind::Choice: return a.text;
    }
    return {};
}

cg::Step concealedStep(const cg::Step& step, const Exercise& e)
{
    cg::Step out = step;
    std::erase_if(out.records, [&](const cg::Record& r) {
        if (isRecordNamed(r, e.source.record)) return true;
        for (const QString& h : e.hides)
            if (isRecordNamed(r, h)) return true;
        return false;
    });
    return out;
}

namespace {

std::optional<AnswerKind> kindNamed(const QString& s)
{
    if (s == QLatin1String("number")) return AnswerKind::Number;
    if (s == QLatin1String("point")) return AnswerKind::Point;
    if (s == QLatin1String("bits")) return AnswerKind::Bits;
    if (s == QLatin1String("choice")) return AnswerKind::Choice;
    return std::nullopt;
}

QStringList strings(const QJsonValue& v)
{
    QStringList out;
    if (v.isString()) out << v.toString();
    for (const QJsonValue& x : v.toArray()) out << x.toString();
    return out;
}

// The words of `field` in every language, or a problem.
bool readWords(const QJsonObject& o, const QString& field, QHash<QString, QString>& out, const QString& kind,
               const ExerciseProblem& problem)
{
    const QJsonObject words = o.value(field).toObject();
    bool ok = true;
    for (const QString& lang : Language::codes()) {
        const QString w = words.value(lang).toString();
        if (w.isEmpty()) {
            problem({kind, field}, LoaderText::tr("exercises.%1.%2: no \"%3\" text (every exercise needs every language)")
                                       .arg(kind, field, lang));
            ok = false;
        }
        out.insert(lang, w);
    }
    return ok;
}

std::optional<AnswerSource> readSource(const QJsonObject& from, AnswerKind kind, const QString& name,
                                       const ExerciseProblem& problem)
{
    AnswerSource s;
    if (from.contains(QLatin1String("scalar"))) {
        s.type = AnswerSource::Type::Scalar;
        s.record = from.value(QLatin1String("scalar")).toString();
    } else if (from.contains(QLatin1String("matrix"))) {
        s.type = AnswerSource::Type::MatrixEntry;
        s.record = from.value(QLatin1String("matrix")).toString();
        const QJsonArray entry = from.value(QLatin1String("entry")).toArray();
        s.row = entry.at(0).toInt();
        s.column = entry.at(1).toInt();
        if (entry.size() != 2 || s.row < 1 || s.column < 1) {
            problem({name, QStringLiteral("from"), QStringLiteral("entry")},
                    LoaderText::tr("exercises.%1.from.entry must be [row, column], each from 1").arg(name));
            return std::nullopt;
        }
    } else if (from.contains(QLatin1String("points"))) {
        s.type = AnswerSource::Type::Point;
        s.record = from.value(QLatin1String("points")).toString();
        s.index = from.value(QLatin1String("index")).toInt();
    } else if (from.contains(QLatin1String("decision"))) {
        s.type = AnswerSource::Type::Decision;
        s.record = from.value(QLatin1String("decision")).toString();
        const QJsonObject where = from.value(QLatin1String("where")).toObject();
        for (auto it = where.begin(); it != where.end(); ++it)
            s.where.insert(it.key(), it.value().isDouble() ? formatNumber(it.value().toDouble()) : it.value().toString());
        s.fields = strings(from.value(QLatin1String("field")));
        if (s.fields.isEmpty()) s.fields << QStringLiteral("outcome");
    } else {
        problem({name, QStringLiteral("from")},
                LoaderText::tr("exercises.%1.from must name a \"scalar\", a \"matrix\" with its \"entry\", \"points\" "
                               "with an \"index\", or a \"decision\"")
                    .arg(name));
        return std::nullopt;
    }
    if (s.record.isEmpty()) {
        problem({name, QStringLiteral("from")}, LoaderText::tr("exercises.%1.from: the record's name is empty").arg(name));
        return std::nullopt;
    }
    const bool pointFromDecision = s.type == AnswerSource::Type::Decision && kind == AnswerKind::Point;
    if ((kind == AnswerKind::Point) != (s.type == AnswerSource::Type::Point || pointFromDecision) ||
        (pointFromDecision && s.fields.size() != 2) ||
        ((kind == AnswerKind::Bits || kind == AnswerKind::Choice) && s.type != AnswerSource::Type::Decision)) {
        problem({name, QStringLiteral("answer")},
                LoaderText::tr("exercises.%1: this answer cannot come from that record (a point from points or a "
                               "decision's two inputs, bits and choices from a decision)")
                    .arg(name));
        return std::nullopt;
    }
    return s;
}

} // namespace

QHash<QString, Exercise> parseExercises(const QJsonValue& v, const cg::LessonProgram& program,
                                        const ExerciseProblem& problem)
{
    QHash<QString, Exercise> out;
    if (v.isUndefined()) return out;
    if (!v.isObject()) {
        problem({}, LoaderText::tr("field \"exercises\" must be an object of step kinds"));
        return out;
    }
    const auto kinds = program.stepKinds();
    const QJsonObject all = v.toObject();
    for (auto it = all.begin(); it != all.end(); ++it) {
        const QString kind = it.key();
        if (std::find(kinds.begin(), kinds.end(), kind.toStdString()) == kinds.end()) {
            problem({kind}, LoaderText::tr("exercises: \"%1\" is not a step of %2").arg(kind, QString::fromUtf8(program.id().data(), program.id().size())));
            continue;
        }
        const QJsonObject o = it.value().toObject();
        Exercise e;
        e.kind = kind;
        const auto answer = kindNamed(o.value(QLatin1String("answer")).toString());
        if (!answer) {
            problem({kind, QStringLiteral("answer")},
                    LoaderText::tr("exercises.%1.answer must be number, point, bits or choice").arg(kind));
            continue;
        }
        e.answer = *answer;
        const auto source = readSource(o.value(QLatin1String("from")).toObject(), e.answer, kind, problem);
        if (!source) continue;
        e.source = *source;
        e.tolerance = o.value(QLatin1String("tolerance")).toDouble(0);
        if (!(e.tolerance >= 0) || !std::isfinite(e.tolerance)) {
            problem({kind, QStringLiteral("tolerance")}, LoaderText::tr("exercises.%1.tolerance must be a number ≥ 0").arg(kind));
            continue;
        }
        e.choices = strings(o.value(QLatin1String("choices")));
        if (e.answer == AnswerKind::Choice && e.choices.size() < 2) {
            problem({kind, QStringLiteral("choices")},
                    LoaderText::tr("exercises.%1.choices must list at least two outcomes").arg(kind));
            continue;
        }
        e.hides = strings(o.value(QLatin1String("hides")));
        bool words = readWords(o, QStringLiteral("question"), e.question, kind, problem) &
                     readWords(o, QStringLiteral("hint"), e.hint, kind, problem);
        if (o.contains(QLatin1String("title"))) words = readWords(o, QStringLiteral("title"), e.title, kind, problem) && words;
        if (words) out.insert(kind, e);
    }
    return out;
}

} // namespace cgstep
