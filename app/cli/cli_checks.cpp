#include "cli/cli_checks.hpp"

#include "cli/cli.hpp"
#include "session/language.hpp"
#include "window/animation.hpp"
#include "session/number_format.hpp"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>

namespace cgstep {

namespace {

constexpr qsizetype kQuotedLength = 120;
const QString kFolderOfLessons = QStringLiteral("a folder that holds lesson folders");
const QString kSizeAccepted = QStringLiteral("WIDTHxHEIGHT from %1x%2 to %3x%4")
                                  .arg(limits::kMinSize.width())
                                  .arg(limits::kMinSize.height())
                                  .arg(limits::kMaxSize.width())
                                  .arg(limits::kMaxSize.height());
const QString kFrameSizeAccepted = QStringLiteral("WIDTHxHEIGHT from %1x%2 to %3x%4")
                                       .arg(limits::kMinFrame.width())
                                       .arg(limits::kMinFrame.height())
                                       .arg(limits::kMaxFrame.width())
                                       .arg(limits::kMaxFrame.height());
const QString kScaleAccepted = QStringLiteral("%1 to %2").arg(limits::kMinScale).arg(limits::kMaxScale);
const QString kLangAccepted = QStringLiteral("th, en");

// What each value option accepts, for the message when it is given empty.
struct ValueOption {
    const QCommandLineOption Options::*option;
    QString accepted;
};
const ValueOption kValueOptions[] = {
    {&Options::lessons, kFolderOfLessons},
    {&Options::lang, kLangAccepted},
    {&Options::lesson, QStringLiteral("a lesson id such as L01")},
    {&Options::step, QStringLiteral("a step's number from 1, or its id")},
    {&Options::set, QStringLiteral("NAME=VALUE")},
    {&Options::preset, QStringLiteral("a preset of the lesson, such as fig3_13a")},
    {&Options::scene, QStringLiteral("a JSON scene file")},
    {&Options::out, QStringLiteral("a folder for the PNG files")},
    {&Options::size, kSizeAccepted},
    {&Options::scale, kScaleAccepted},
    {&Options::method, QStringLiteral("a method of the lesson's frame, such as zbuffer")},
    {&Options::shading, QStringLiteral("flat_centre, gouraud, per_pixel")},
    {&Options::maxCoverage, QStringLiteral("a fraction of the pixels from 0 to 1")},
    {&Options::maxLevel, QStringLiteral("grey levels from 0 to 255")},
    {&Options::animate, QStringLiteral("NAME=FROM:TO:FRAMES, as theta=0:360:73")},
};

QString optionName(const QCommandLineOption& o) { return QStringLiteral("--") + o.names().constLast(); }

QString escape(char16_t c)
{
    switch (c) {
    case u'\n': return QStringLiteral("\\n");
    case u'\r': return QStringLiteral("\\r");
    case u'\t': return QStringLiteral("\\t");
    default: break;
    }
    if (c < 0x20 || (c >= 0x7f && c <= 0x9f)) return QStringLiteral("\\x%1").arg(int(c), 2, 16, QLatin1Char('0'));
    // Line and paragraph separators, and the bidirectional overrides that reorder what follows.
    if (c == 0x2028 || c == 0x2029 || (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069))
        return QStringLiteral("\\u%1").arg(int(c), 4, 16, QLatin1Char('0'));
    return {};
}

QString checkEmptyValues(const Options& o)
{
    for (const ValueOption& v : kValueOptions)
        for (const QString& value : o.parser.values(o.*v.option))
            if (value.trimmed().isEmpty())
                return refusal(optionName(o.*v.option), value, QStringLiteral("is empty"), v.accepted);
    return {};
}

QString checkLessonsFolder(const Options& o)
{
    if (!o.parser.isSet(o.lessons)) return {};
    const QString dir = o.parser.value(o.lessons);
    const QFileInfo info(dir);
    const QString fault = !info.exists()            ? QStringLiteral("does not exist")
                          : !info.isDir()           ? QStringLiteral("is not a folder")
                          : !QDir(dir).isReadable() ? QStringLiteral("cannot be read")
                                                    : QString();
    return fault.isEmpty() ? QString() : refusal(QStringLiteral("--lessons"), dir, fault, kFolderOfLessons);
}

QString checkOut(const Options& o, ExportOptions* e)
{
    if (!o.parser.isSet(o.out)) return {};
    if (animationFormat(o.parser.value(o.out))) {
        e->animationFile = o.parser.value(o.out);
        return {};
    }
    if (o.parser.isSet(o.animate))
        return refusal(QStringLiteral("--out"), o.parser.value(o.out),
                       QStringLiteral("is not an animation's file for --animate"), QStringLiteral("FILE.gif or FILE.mp4"));
    e->outDir = o.parser.value(o.out);
    const QFileInfo info(e->outDir);
    if (info.exists() && !info.isDir())
        return refusal(QStringLiteral("--out"), e->outDir, QStringLiteral("is not a folder"),
                       QStringLiteral("a folder for the PNG files, made when missing"));
    return {};
}

// --size WxH within min and max, or the refusal naming `accepted`.
QString readSize(const Options& o, QSize min, QSize max, const QString& accepted, QSize* size)
{
    if (!o.parser.isSet(o.size)) return {};
    static const QRegularExpression re(QStringLiteral("^(\\d+)[xX](\\d+)$"));
    const QString text = o.parser.value(o.size);
    const auto m = re.match(text.trimmed());
    if (!m.hasMatch())
        return refusal(QStringLiteral("--size"), text, QStringLiteral("is not WIDTHxHEIGHT in pixels"), accepted);
    const int w = m.captured(1).toInt(), h = m.captured(2).toInt(); // 0 when too long for an int
    if (w < min.width() || w > max.width() || h < min.height() || h > max.height())
        return refusal(QStringLiteral("--size"), text, QStringLiteral("is out of range"), accepted);
    *size = QSize(w, h);
    return {};
}

QString checkSize(const Options& o, ExportOptions* e)
{
    return readSize(o, limits::kMinSize, limits::kMaxSize, kSizeAccepted, &e->size);
}

QString checkScale(const Options& o, ExportOptions* e)
{
    if (!o.parser.isSet(o.scale)) return {};
    const QString text = o.parser.value(o.scale);
    const NumberText t = readNumber(text, &e->scale);
    if (t != NumberText::Finite) return refusal(QStringLiteral("--scale"), text, numberFault(t), kScaleAccepted);
    if (!(e->scale >= limits::kMinScale && e->scale <= limits::kMaxScale))
        return refusal(QStringLiteral("--scale"), text, QStringLiteral("is out of range"), kScaleAccepted);
    return {};
}

// The image is the window's size times the scale, as MainWindow::grabImage makes it.
QString checkImage(const ExportOptions& e)
{
    const QSize image = (QSizeF(e.size) * e.scale).toSize();
    if (image.width() <= limits::kMaxImageSide && image.height() <= limits::kMaxImageSide) return {};
    return QStringLiteral("--size %1x%2 at --scale %3: the image would be %4×%5 pixels; at most %6 on each side")
        .arg(e.size.width())
        .arg(e.size.height())
        .arg(e.scale)
        .arg(image.width())
        .arg(image.height())
        .arg(limits::kMaxImageSide);
}

// `frame`'s --out is the PNG file itself, its --size the image's; the method is the lesson's to check.
QString checkFrameOptions(const Options& o, FrameOptions* f)
{
    if (o.parser.isSet(o.out)) {
        f->out = o.parser.value(o.out);
        if (QFileInfo(f->out).isDir())
            return refusal(QStringLiteral("--out"), f->out, QStringLiteral("is a folder"),
                           QStringLiteral("a PNG file to write"));
    }
    f->method = o.parser.value(o.method).trimmed(); // the lesson says which it has
    f->sizeGiven = o.parser.isSet(o.size);
    return readSize(o, limits::kMinFrame, limits::kMaxFrame, kFrameSizeAccepted, &f->size);
}

} // namespace

Options::Options()
{
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    parser.addOptions({lessons, lang, lesson, step, set, preset, scene, out, size, scale, method, json, quick, ui, shading,
                       maxCoverage, maxLevel, animate, presentation, practice, measure, help, version});
}

QString Options::lessonsRoot() const
{
    return parser.isSet(lessons) ? parser.value(lessons) : QStringLiteral(":/lessons");
}

QString visible(const QString& text)
{
    QString out;
    out.reserve(text.size());
    for (const QChar c : text) {
        const QString e = escape(c.unicode());
        if (e.isEmpty())
            out += c;
        else
            out += e;
    }
    return out;
}

QString quoted(const QString& text)
{
    QString shown = visible(text);
    if (shown.size() > kQuotedLength) shown = shown.left(kQuotedLength - 1) + u'…';
    return u'\'' + shown + u'\'';
}

QString refusal(const QString& what, const QString& value, const QString& fault, const QString& accepted)
{
    return QStringLiteral("%1 %2 %3 (accepted: %4)").arg(what, quoted(value), fault, accepted);
}

NumberText readNumber(const QString& text, double* value)
{
    static const QRegularExpression number(QStringLiteral("^[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?$"));
    static const QRegularExpression notFinite(QStringLiteral("^[+-]?(nan|inf|infinity)$"),
                                              QRegularExpression::CaseInsensitiveOption);
    const QString t = text.trimmed();
    if (notFinite.match(t).hasMatch()) return NumberText::NotFinite;
    if (!number.match(t).hasMatch()) return NumberText::NotANumber;
    const double v = t.toDouble(); // C locale; infinite past a double's range, 0 below it
    if (!std::isfinite(v)) return NumberText::NotFinite;
    *value = v;
    return NumberText::Finite;
}

QString numberFault(NumberText t)
{
    return t == NumberText::NotFinite ? QStringLiteral("is not a finite number") : QStringLiteral("is not a number");
}

QString checkOptions(const Options& o, const QString& command, ExportOptions* e, FrameOptions* f)
{
    for (auto check : {checkEmptyValues, checkLessonsFolder})
        if (QString r = check(o); !r.isEmpty()) return r;
    if (o.parser.isSet(o.lang) && !Language::isKnown(o.parser.value(o.lang)))
        return refusal(QStringLiteral("--lang"), o.parser.value(o.lang), QStringLiteral("is not a language of cgstep"),
                       kLangAccepted);
    if (o.parser.isSet(o.lang)) e->lang = o.parser.value(o.lang);
    e->presentation = o.parser.isSet(o.presentation);
    e->practice = o.parser.isSet(o.practice);
    if (command == QLatin1String("frame")) return checkFrameOptions(o, f);
    if (command == QLatin1String("mesh") || command == QLatin1String("bench")) return {}; // lab_commands checks mesh
    if (command == QLatin1String("handout")) {
        if (o.parser.isSet(o.out)) {
            e->handoutFile = o.parser.value(o.out);
            if (QFileInfo(e->handoutFile).suffix().toLower() != QLatin1String("pdf"))
                return refusal(QStringLiteral("--out"), e->handoutFile, QStringLiteral("is not a PDF file's name"),
                               QStringLiteral("FILE.pdf"));
        }
        return checkSize(o, e);
    }
    for (auto check : {checkOut, checkSize, checkScale})
        if (QString r = check(o, e); !r.isEmpty()) return r;
    return checkImage(*e);
}

QString refusedLessonText(const RefusedLesson& r, const QString& id, const QString& root)
{
    QString s = QStringLiteral("lesson %1 is refused: %2").arg(quoted(id), r.problem.text());
    if (r.problemCount > 1)
        s += QStringLiteral(" (and %1 more; cgstep lessons --lessons %2 lists them)")
                 .arg(r.problemCount - 1)
                 .arg(quoted(root));
    return s;
}

QString noLessonText(const LessonCatalog& catalog, const QString& root)
{
    if (catalog.refused.empty()) // the folder's own problem: it holds no lesson folder
        return QStringLiteral("--lessons %1 %2").arg(quoted(root), catalog.problems.value(0).message);
    return QStringLiteral("--lessons %1 has no lesson that loads (lessons refused: %2); the first problem: %3")
        .arg(quoted(root))
        .arg(catalog.refused.size())
        .arg(catalog.refused.front().problem.text());
}

const Lesson* findLessonOrExplain(const LessonCatalog& catalog, const QString& id, const QString& root, QString* error)
{
    if (const Lesson* l = catalog.find(id)) return l;
    if (const RefusedLesson* r = catalog.findRefused(id))
        *error = refusedLessonText(*r, id, root);
    else if (catalog.lessons.empty())
        *error = noLessonText(catalog, root);
    else
        *error =
            QStringLiteral("unknown lesson %1 (lessons: %2)").arg(quoted(id), catalog.ids().join(QStringLiteral(", ")));
    return nullptr;
}

namespace {

QString describeRange(const cg::ParamSpec& p)
{
    if (p.kind == cg::ParamKind::Choice) {
        QStringList ids;
        for (const auto& c : p.choices) ids << QString::fromStdString(c);
        return QStringLiteral("one of %1").arg(ids.join(QStringLiteral(", ")));
    }
    if (p.kind == cg::ParamKind::Integer)
        return QStringLiteral("whole numbers from %1 to %2").arg(formatNumber(p.min), formatNumber(p.max));
    return QStringLiteral("%1 to %2%3")
        .arg(formatNumber(p.min), formatNumber(p.max),
             p.kind == cg::ParamKind::Angle ? QStringLiteral(" degrees") : QString());
}

QString paramNames(const cg::LessonProgram& program)
{
    QStringList out;
    for (const auto& p : program.params()) out << QString::fromStdString(p.name);
    return out.join(QStringLiteral(", "));
}

// Why `text` is no value of `spec` ("is not a number"), or empty with *value set.
QString valueFault(const cg::LessonProgram& program, const cg::ParamSpec& spec, const QString& text, double* value)
{
    if (spec.kind == cg::ParamKind::Choice) {
        // A choice by its id ("hercules"); its index is accepted too.
        const int i = program.choiceIndex(spec.name, text.toStdString());
        double v = i;
        if ((i < 0 && readNumber(text, &v) != NumberText::Finite) ||
            program.check(spec.name, v) != cg::ParamProblem::None)
            return QStringLiteral("is not a choice");
        *value = v;
        return {};
    }
    if (const NumberText t = readNumber(text, value); t != NumberText::Finite) return numberFault(t);
    switch (program.check(spec.name, *value)) {
    case cg::ParamProblem::None: return {};
    case cg::ParamProblem::NotAnInteger: return QStringLiteral("is not a whole number");
    case cg::ParamProblem::NotFinite: return numberFault(NumberText::NotFinite);
    case cg::ParamProblem::OutOfRange:
    case cg::ParamProblem::Unknown: break;
    }
    return QStringLiteral("is out of range");
}

} // namespace

std::optional<cg::Params> parseSettings(const Lesson& lesson, const QStringList& settings, QString* error,
                                        const cg::Params& under)
{
    const cg::LessonProgram& program = *lesson.program;
    cg::Params given;
    // A scene's own view comes first, checked as a setting would be; --set goes over it.
    for (const auto& [name, v] : under) {
        const cg::ParamSpec* spec = program.param(name);
        if (!spec) continue;
        if (program.check(name, v) != cg::ParamProblem::None) {
            *error = refusal(QStringLiteral("%1: the scene's view: %2 =").arg(lesson.id, QString::fromStdString(name)),
                             formatNumber(v), QStringLiteral("is out of range"), describeRange(*spec));
            return std::nullopt;
        }
        given[name] = v;
    }
    for (const QString& s : settings) {
        const qsizetype eq = s.indexOf(u'=');
        if (eq <= 0) {
            *error = refusal(QStringLiteral("--set"), s, QStringLiteral("is not NAME=VALUE"),
                             QStringLiteral("NAME=VALUE, NAME one of %1").arg(paramNames(program)));
            return std::nullopt;
        }
        const QString name = s.left(eq).trimmed(), text = s.mid(eq + 1).trimmed();
        const cg::ParamSpec* spec = program.param(name.toStdString());
        if (!spec) {
            *error = QStringLiteral("%1 has no parameter %2 (parameters: %3)")
                         .arg(lesson.id, quoted(name), paramNames(program));
            return std::nullopt;
        }
        double v = 0;
        if (const QString fault = valueFault(program, *spec, text, &v); !fault.isEmpty()) {
            *error = refusal(QStringLiteral("%1: %2 =").arg(lesson.id, name), text, fault, describeRange(*spec));
            return std::nullopt;
        }
        given[spec->name] = v;
    }
    const cg::Params all = program.withDefaults(given);
    if (const auto o = program.breachedOrder(all)) {
        *error = QStringLiteral("%1: %2 = %3 must be less than %4 = %5")
                     .arg(lesson.id, QString::fromStdString(o->lower), formatNumber(all.at(o->lower)),
                          QString::fromStdString(o->upper), formatNumber(all.at(o->upper)));
        return std::nullopt;
    }
    return all;
}

QString describeSteps(const std::vector<QString>& ids)
{
    const qsizetype n = static_cast<qsizetype>(ids.size());
    QStringList shown;
    if (n <= 8) {
        for (const QString& id : ids) shown << id;
        return QStringLiteral("1 to %1, or an id: %2").arg(n).arg(shown.join(QStringLiteral(", ")));
    }
    for (qsizetype i = 0; i < 5; ++i) shown << ids[static_cast<std::size_t>(i)];
    shown << QStringLiteral("…") << ids.back();
    return QStringLiteral("1 to %1, or one of their %1 ids: %2").arg(n).arg(shown.join(QStringLiteral(", ")));
}

} // namespace cgstep
