#include "session/lesson_catalog.hpp"

#include "session/json_locate.hpp"
#include "session/language.hpp"
#include "session/loader_text.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace cgstep {

namespace {

const QString kLessonJson = QStringLiteral("lesson.json");

class LessonReader {
public:
    LessonReader(const QString& folder, QList<LessonProblem>& problems) : folder_(folder), problems_(problems) {}

    bool read(Lesson& lesson)
    {
        lesson.folder = folder_;
        const int before = problems_.size();
        readJson(lesson);
        if (lesson.program)
            for (const QString& lang : Language::codes()) readText(lesson, lang);
        if (lesson.program) checkParity(lesson);
        return problems_.size() == before;
    }

private:
    QString path(const QString& name) const { return QDir(folder_).filePath(name); }

    void problem(const QString& file, int line, const QString& message)
    {
        problems_.append({path(file), line, message});
    }

    // Whether lesson.json's `field` is an object; given as anything else, it is reported.
    bool isObjectField(const QJsonValue& v, const QString& field, const QString& message)
    {
        if (!v.isObject() && !v.isUndefined()) problem(kLessonJson, jsonLine(json_, {field}), message);
        return v.isObject();
    }

    bool readFile(const QString& name, QByteArray& out)
    {
        QFile f(path(name));
        if (!f.open(QIODevice::ReadOnly)) {
            problem(name, 0, LoaderText::tr("cannot be read: %1").arg(f.errorString()));
            return false;
        }
        out = f.readAll();
        return true;
    }

    void readJson(Lesson& lesson)
    {
        const QString& file = kLessonJson;
        if (!readFile(file, json_)) return;
        QJsonParseError err;
        const QJsonDocument doc = QJsonDocument::fromJson(json_, &err);
        if (err.error != QJsonParseError::NoError) {
            problem(file, lineAtOffset(json_, err.offset), LoaderText::tr("JSON syntax: %1").arg(err.errorString()));
            return;
        }
        if (!doc.isObject()) {
            problem(file, 1, LoaderText::tr("must hold one JSON object"));
            return;
        }
        const QJsonObject root = doc.object();
        lesson.id = root.value(QLatin1String("id")).toString();
        if (lesson.id.isEmpty()) {
            problem(file, jsonLine(json_, {QStringLiteral("id")}),
                    LoaderText::tr("field \"id\": a lesson id such as \"L01\" is needed"));
            return;
        }
        lesson.program = cg::findLessonProgram(lesson.id.toStdString());
        if (!lesson.program) {
            QStringList known;
            for (auto* p : cg::lessonPrograms()) known << QString::fromUtf8(p->id().data(), p->id().size());
            problem(file, jsonLine(json_, {QStringLiteral("id")}),
                    LoaderText::tr("field \"id\": the engine has no lesson \"%1\" (it has: %2)")
                        .arg(lesson.id, known.join(QLatin1String(", "))));
            return;
        }
        // "thesis": the sections in words of each language, or one text for all.
        const QJsonValue thesis = root.value(QLatin1String("thesis"));
        for (const QString& lang : Language::codes())
            lesson.thesis.insert(lang, thesis.isObject() ? thesis.toObject().value(lang).toString() : thesis.toString());
        for (const QJsonValue& w : root.value(QLatin1String("latin")).toArray()) lesson.latin << w.toString();
        readSteps(lesson, root.value(QLatin1String("steps")));
        readLabels(lesson, root.value(QLatin1String("labels")));
        lesson.exercises = parseExercises(root.value(QLatin1String("exercises")), *lesson.program,
                                          [&](const QStringList& path, const QString& message) {
                                              JsonPath p{QStringLiteral("exercises")};
                                              for (const QString& k : path) p << k;
                                              problem(kLessonJson, jsonLine(json_, p), message);
                                          });
        readPractice(lesson, root.value(QLatin1String("practice")));
    }

    // "practice": {"params": {NAME: [from, to]}, "segments": N}: what "another one" draws.
    void readPractice(Lesson& lesson, const QJsonValue& v)
    {
        if (!isObjectField(v, QStringLiteral("practice"), LoaderText::tr("field \"practice\" must be an object"))) return;
        const QJsonObject o = v.toObject();
        const QJsonObject params = o.value(QLatin1String("params")).toObject();
        for (auto it = params.begin(); it != params.end(); ++it) {
            const cg::ParamSpec* spec = lesson.program->param(it.key().toStdString());
            const QJsonArray range = it.value().toArray();
            const double from = range.at(0).toDouble(NAN), to = range.at(1).toDouble(NAN);
            if (!spec || range.size() != 2 || !(from <= to) || from < spec->min || to > spec->max) {
                problem(kLessonJson, jsonLine(json_, {QStringLiteral("practice"), QStringLiteral("params"), it.key()}),
                        LoaderText::tr("practice.params.%1 must be [from, to] within the parameter's range").arg(it.key()));
                continue;
            }
            lesson.practiceRanges.insert(it.key(), {from, to});
        }
        lesson.practiceSegments = o.value(QLatin1String("segments")).toInt(0);
    }

    void readSteps(Lesson& lesson, const QJsonValue& v)
    {
        const QString& file = kLessonJson;
        if (!isObjectField(v, QStringLiteral("steps"), LoaderText::tr("field \"steps\" must be an object of step kinds")))
            return;
        const auto kinds = lesson.program->stepKinds();
        const QJsonObject steps = v.toObject();
        for (auto it = steps.begin(); it != steps.end(); ++it) {
            const QString kind = it.key();
            // Found in the file only for a problem: a scan of the text each time.
            const auto line = [&] { return jsonLine(json_, {QStringLiteral("steps"), kind}); };
            if (std::find(kinds.begin(), kinds.end(), kind.toStdString()) == kinds.end()) {
                problem(file, line(), LoaderText::tr("steps: \"%1\" is not a step of %2").arg(kind, lesson.id));
                continue;
            }
            const QJsonValue params = it.value().toObject().value(QLatin1String("params"));
            if (!params.isArray() && !params.isUndefined()) {
                problem(file, line(), LoaderText::tr("steps.%1.params must be a list of parameter names").arg(kind));
                continue;
            }
            QStringList names;
            const QJsonArray list = params.toArray();
            for (int i = 0; i < list.size(); ++i) {
                const QString name = list[i].toString();
                if (!lesson.program->param(name.toStdString())) {
                    problem(file, jsonLine(json_, {QStringLiteral("steps"), kind, QStringLiteral("params"), i}),
                            LoaderText::tr("steps.%1.params: %2 has no parameter \"%3\"").arg(kind, lesson.id, name));
                    continue;
                }
                names << name;
            }
            lesson.stepParams.insert(kind, names);
        }
    }

    void readLabels(Lesson& lesson, const QJsonValue& v)
    {
        const QString& file = kLessonJson;
        if (!isObjectField(v, QStringLiteral("labels"), LoaderText::tr("field \"labels\" must be an object"))) return;
        const QJsonObject labels = v.toObject();
        for (auto it = labels.begin(); it != labels.end(); ++it) {
            const QJsonObject words = it.value().toObject();
            for (const QString& lang : Language::codes()) {
                const QString w = words.value(lang).toString();
                if (w.isEmpty())
                    problem(file, jsonLine(json_, {QStringLiteral("labels"), it.key()}),
                            LoaderText::tr("labels.%1: no \"%2\" text (every label needs every language)")
                                .arg(it.key(), lang));
                else
                    lesson.labels[it.key()].insert(lang, w);
            }
        }
    }

    void readText(Lesson& lesson, const QString& lang)
    {
        const QString file = lang + QStringLiteral(".md");
        QByteArray raw;
        if (!readFile(file, raw)) return;
        const ParsedText parsed = parseLessonMarkdown(QString::fromUtf8(raw));
        for (const auto& [line, message] : parsed.problems) problem(file, line, message);
        lesson.titles.insert(lang, parsed.title);
        const auto kinds = lesson.program->stepKinds();
        auto& texts = lesson.steps[lang];
        for (const auto& [kind, text] : parsed.sections) {
            if (std::find(kinds.begin(), kinds.end(), kind.toStdString()) == kinds.end()) {
                problem(file, text.line, LoaderText::tr("{#%1} is not a step of %2").arg(kind, lesson.id));
            } else if (texts.contains(kind)) {
                problem(file, text.line,
                        LoaderText::tr("{#%1} appears twice (first at line %2)").arg(kind).arg(texts.value(kind).line));
            } else if (text.body.isEmpty()) {
                problem(file, text.line, LoaderText::tr("{#%1} has a heading but no text").arg(kind));
            } else {
                texts.insert(kind, text);
            }
        }
    }

    // Every step kind needs text in every language; a kind written in one only is named with
    // the place where the other language has it.
    void checkParity(const Lesson& lesson)
    {
        for (const std::string& k : lesson.program->stepKinds()) {
            const QString kind = QString::fromStdString(k);
            for (const QString& lang : Language::codes()) {
                if (lesson.steps.value(lang).contains(kind)) continue;
                QString where;
                for (const QString& other : Language::codes())
                    if (other != lang && lesson.steps.value(other).contains(kind))
                        where = LoaderText::tr(" (%1.md has it at line %2)")
                                    .arg(other)
                                    .arg(lesson.steps.value(other).value(kind).line);
                const QString file = lang + QStringLiteral(".md");
                if (!QFile::exists(path(file))) continue; // already reported as unreadable
                problem(file, 0, LoaderText::tr("no text for step {#%1}%2").arg(kind, where));
            }
        }
    }

    QString folder_;
    QList<LessonProblem>& problems_;
    QByteArray json_;
};

} // namespace

StepText Lesson::stepText(const QString& kind, const QString& lang) const { return steps.value(lang).value(kind); }

QString Lesson::label(const QString& kind, const QString& name, const QString& lang) const
{
    auto scoped = labels.constFind(kind + u'/' + name);
    if (scoped != labels.constEnd()) return scoped->value(lang, name);
    auto plain = labels.constFind(name);
    if (plain != labels.constEnd()) return plain->value(lang, name);
    return name;
}

bool Lesson::hasLabel(const QString& kind, const QString& name) const
{
    return labels.contains(kind + u'/' + name) || labels.contains(name);
}

QString LessonProblem::text() const
{
    return line > 0 ? QStringLiteral("%1:%2: %3").arg(file).arg(line).arg(message)
                    : QStringLiteral("%1: %2").arg(file, message);
}

const Lesson* LessonCatalog::find(const QString& id) const
{
    for (const Lesson& l : lessons)
        if (l.id.compare(id, Qt::CaseInsensitive) == 0) return &l;
    return nullptr;
}

QStringList LessonCatalog::ids() const
{
    QStringList out;
    for (const Lesson& l : lessons) out << l.id;
    return out;
}

const RefusedLesson* LessonCatalog::findRefused(const QString& id) const
{
    for (const RefusedLesson& r : refused) {
        const QString name = QFileInfo(r.folder).fileName();
        if (r.id.isEmpty()
                ? name.compare(id, Qt::CaseInsensitive) == 0 || name.startsWith(id + u'-', Qt::CaseInsensitive)
                : r.id.compare(id, Qt::CaseInsensitive) == 0)
            return &r;
    }
    return nullptr;
}

namespace {

// Why `root` cannot be read as a folder of lessons, or nothing when it can.
QString rootProblem(const QString& root)
{
    const QFileInfo info(root);
    if (!info.exists()) return LoaderText::tr("no such folder");
    if (!info.isDir()) return LoaderText::tr("is not a folder");
    if (!QDir(root).isReadable()) return LoaderText::tr("cannot be read (permission denied)");
    return {};
}

} // namespace

LessonCatalog loadLessonCatalog(const QString& root)
{
    LessonCatalog catalog;
    if (const QString problem = rootProblem(root); !problem.isEmpty()) {
        catalog.problems.append({root, 0, problem});
        return catalog;
    }
    const QDir dir(root);
    const QStringList folders = dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
    for (const QString& name : folders) {
        const QString folder = dir.filePath(name);
        const qsizetype before = catalog.problems.size();
        Lesson lesson;
        if (!QFile::exists(QDir(folder).filePath(kLessonJson)))
            catalog.problems.append(
                {QDir(folder).filePath(kLessonJson), 0, LoaderText::tr("is missing (every lesson folder needs one)")});
        else if (LessonReader(folder, catalog.problems).read(lesson) && catalog.find(lesson.id))
            catalog.problems.append({QDir(folder).filePath(kLessonJson), 0,
                                     LoaderText::tr("lesson %1 is already loaded from another folder").arg(lesson.id)});
        if (catalog.problems.size() > before) {
            catalog.refused.push_back(
                {lesson.id, folder, catalog.problems[before], static_cast<int>(catalog.problems.size() - before)});
            continue;
        }
        catalog.lessons.push_back(std::move(lesson));
    }
    std::sort(catalog.lessons.begin(), catalog.lessons.end(),
              [](const Lesson& a, const Lesson& b) { return a.id < b.id; });
    if (catalog.lessons.empty() && catalog.problems.isEmpty())
        catalog.problems.append({root, 0, LoaderText::tr("holds no lesson folder (a folder with a lesson.json)")});
    return catalog;
}

} // namespace cgstep
