// The lesson loader on the built-in lessons and on broken copies of them: a broken file is
// named with its line and problem, and the lessons that are fine still load.
#include "session/language.hpp"
#include "session/lesson_catalog.hpp"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace cgstep {

namespace {

const QString kSource = QStringLiteral(CGSTEP_SOURCE_DIR "/lessons");

QString readAll(const QString& path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return QString::fromUtf8(f.readAll());
}

void writeAll(const QString& path, const QString& text)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
    f.write(text.toUtf8());
}

// A copy of the L01 folder under `root`/`name`, to break one file of.
QString copyL01(const QString& root, const QString& name)
{
    const QString from = kSource + QStringLiteral("/L01-transforms-2d");
    const QString to = root + u'/' + name;
    QDir().mkpath(to);
    for (const QString& f : {QStringLiteral("lesson.json"), QStringLiteral("en.md"), QStringLiteral("th.md")})
        QFile::copy(from + u'/' + f, to + u'/' + f);
    return to;
}

// The 1-based line of the first line of `text` that contains `needle`.
int lineOf(const QString& text, const QString& needle)
{
    const QStringList lines = text.split(u'\n');
    for (int i = 0; i < lines.size(); ++i)
        if (lines[i].contains(needle)) return i + 1;
    return -1;
}

std::string all(const QList<LessonProblem>& ps)
{
    std::string s;
    for (const auto& p : ps) s += p.text().toStdString() + "\n";
    return s;
}

} // namespace

TEST(LessonCatalog, BuiltInLessonsLoadWithoutProblems)
{
    const LessonCatalog c = loadLessonCatalog();
    EXPECT_TRUE(c.problems.isEmpty()) << all(c.problems);
    ASSERT_NE(c.find(QStringLiteral("L01")), nullptr);
    EXPECT_NE(c.find(QStringLiteral("l01")), nullptr); // ids are not case-sensitive on input
}

TEST(LessonCatalog, SourceFolderMatchesTheBuiltInOne)
{
    const LessonCatalog built = loadLessonCatalog(), source = loadLessonCatalog(kSource);
    EXPECT_TRUE(source.problems.isEmpty()) << all(source.problems);
    EXPECT_EQ(built.ids(), source.ids());
}

TEST(LessonCatalog, ThaiAndEnglishHaveTheSameStepIds)
{
    const LessonCatalog c = loadLessonCatalog(kSource);
    ASSERT_FALSE(c.lessons.empty());
    for (const Lesson& l : c.lessons) {
        for (const std::string& kind : l.program->stepKinds()) {
            const QString k = QString::fromStdString(kind);
            for (const QString& lang : Language::codes()) {
                const StepText t = l.stepText(k, lang);
                EXPECT_FALSE(t.title.isEmpty()) << l.id.toStdString() << " " << kind << " " << lang.toStdString();
                EXPECT_FALSE(t.body.isEmpty()) << l.id.toStdString() << " " << kind << " " << lang.toStdString();
            }
        }
        EXPECT_EQ(l.steps.value(QStringLiteral("en")).keys().size(), l.steps.value(QStringLiteral("th")).keys().size());
        EXPECT_NE(l.title(QStringLiteral("th")), l.title(QStringLiteral("en")));
        // Thai text is Thai: every step's Thai body has Thai letters in it.
        for (const auto& t : l.steps.value(QStringLiteral("th")))
            EXPECT_TRUE(t.body.contains(QRegularExpression(QStringLiteral("[\\x{0E01}-\\x{0E5B}]"))))
                << t.title.toStdString();
    }
}

TEST(LessonCatalog, L05AngleSliderSaysWhatTurnsOnEachStep)
{
    // On turn_axes the axes turn by −α; on turn_points the point turns by +α (issue 12).
    const LessonCatalog c = loadLessonCatalog(kSource);
    const Lesson* l = c.find(QStringLiteral("L05"));
    ASSERT_NE(l, nullptr);
    for (const QString& lang : Language::codes()) {
        const QString axes = l->label(QStringLiteral("turn_axes"), QStringLiteral("param.angle"), lang);
        const QString point = l->label(QStringLiteral("turn_points"), QStringLiteral("param.angle"), lang);
        EXPECT_TRUE(axes.contains(QStringLiteral("\u2212\u03b1"))) << axes.toStdString();
        EXPECT_FALSE(axes.contains(QStringLiteral("+\u03b1"))) << axes.toStdString();
        EXPECT_TRUE(point.contains(QStringLiteral("+\u03b1"))) << point.toStdString();
        EXPECT_FALSE(point.contains(QStringLiteral("\u2212\u03b1"))) << point.toStdString();
        EXPECT_TRUE(point.contains(QStringLiteral("P"))) << point.toStdString();
    }
}

TEST(LessonCatalog, EveryRecordNameHasWordsInEveryLanguage)
{
    static const QRegularExpression braces(QStringLiteral(R"(\{([A-Za-z0-9_.]+)\})"));
    const LessonCatalog c = loadLessonCatalog(kSource);
    for (const Lesson& l : c.lessons) {
        // The defaults, and each parameter at its least and greatest value: the runs reach the
        // rarer steps and decisions (a vertex behind the eye, a window with no width).
        std::vector<cg::Params> runs = {l.program->defaults()};
        for (const auto& p : l.program->params())
            for (double v : {p.min, p.max}) runs.push_back(l.program->withDefaults({{p.name, v}}));
        for (const cg::Params& params : runs) {
            cg::Recorder rec;
            l.program->run(params, l.program->defaultScene(), rec);
            for (const cg::Step& s : rec.steps()) {
                const QString kind = QString::fromStdString(s.kind);
                QStringList keys;
                for (const std::string& axis : {s.options.xAxis, s.options.yAxis})
                    if (!axis.empty()) keys << QString::fromStdString(axis);
                for (const cg::Record& r : s.records) {
                    std::visit(
                        [&](const auto& x) {
                            using T = std::decay_t<decltype(x)>;
                            if constexpr (std::is_same_v<T, cg::DecisionRecord>) {
                                keys << QStringLiteral("test.") + QString::fromStdString(x.test)
                                     << QStringLiteral("outcome.") + QString::fromStdString(x.outcome);
                            } else {
                                keys << QString::fromStdString(x.name);
                                if constexpr (std::is_same_v<T, cg::SegmentRecord>)
                                    if (!x.visible) keys << QStringLiteral("outcome.none");
                                // A record's texts may name labels in braces: "{display.cga} 640×200".
                                if constexpr (std::is_same_v<T, cg::PointsRecord>)
                                    for (const std::string& t : x.texts)
                                        for (auto m = braces.globalMatch(QString::fromStdString(t)); m.hasNext();)
                                            keys << m.next().captured(1);
                            }
                        },
                        r);
                }
                for (const QString& key : keys)
                    EXPECT_TRUE(l.hasLabel(kind, key))
                        << l.id.toStdString() << " step " << s.id << ": no label " << key.toStdString();
            }
        }
        for (const auto& p : l.program->params()) {
            EXPECT_TRUE(l.hasLabel({}, QStringLiteral("param.") + QString::fromStdString(p.name))) << p.name;
            for (const auto& choice : p.choices)
                EXPECT_TRUE(l.hasLabel(
                    {},
                    QStringLiteral("choice.%1.%2").arg(QString::fromStdString(p.name), QString::fromStdString(choice))))
                    << p.name << " " << choice;
        }
        for (const cg::Preset& pr : l.program->presets())
            EXPECT_TRUE(l.hasLabel({}, QStringLiteral("preset.") + QString::fromStdString(pr.id))) << pr.id;
    }
}

TEST(LessonCatalog, JsonSyntaxErrorNamesFileAndLine)
{
    QTemporaryDir dir;
    const QString good = copyL01(dir.path(), QStringLiteral("a-good"));
    const QString bad = copyL01(dir.path(), QStringLiteral("b-bad"));
    QString json = readAll(bad + QStringLiteral("/lesson.json"));
    json.replace(QStringLiteral("\"id\": \"L01\","), QStringLiteral("\"id\": \"L01\""));
    writeAll(bad + QStringLiteral("/lesson.json"), json);
    const LessonCatalog c = loadLessonCatalog(dir.path());
    ASSERT_EQ(c.problems.size(), 1) << all(c.problems);
    EXPECT_TRUE(c.problems[0].file.endsWith(QStringLiteral("b-bad/lesson.json")));
    // The missing comma after "id" is noticed where the next field starts, line 3.
    EXPECT_EQ(c.problems[0].line, 3);
    EXPECT_TRUE(c.problems[0].message.contains(QStringLiteral("JSON"))) << c.problems[0].message.toStdString();
    ASSERT_EQ(c.lessons.size(), 1u);
    EXPECT_EQ(c.lessons[0].folder, good);
}

TEST(LessonCatalog, UnknownStepIdInTextIsNamedWithItsLine)
{
    QTemporaryDir dir;
    const QString bad = copyL01(dir.path(), QStringLiteral("L01"));
    QString th = readAll(bad + QStringLiteral("/th.md"));
    th.replace(QStringLiteral("{#rotate}"), QStringLiteral("{#rotation}"));
    writeAll(bad + QStringLiteral("/th.md"), th);
    const LessonCatalog c = loadLessonCatalog(dir.path());
    EXPECT_TRUE(c.lessons.empty());
    bool named = false, missing = false;
    for (const LessonProblem& p : c.problems) {
        if (p.file.endsWith(QStringLiteral("th.md")) && p.line == lineOf(th, QStringLiteral("{#rotation}")) &&
            p.message.contains(QStringLiteral("rotation")))
            named = true;
        // …and the step it should have been is then missing in Thai, with where English has it.
        if (p.file.endsWith(QStringLiteral("th.md")) && p.message.contains(QStringLiteral("{#rotate}")) &&
            p.message.contains(QStringLiteral("en.md")))
            missing = true;
    }
    EXPECT_TRUE(named) << all(c.problems);
    EXPECT_TRUE(missing) << all(c.problems);
}

TEST(LessonCatalog, TextInOneLanguageOnly)
{
    QTemporaryDir dir;
    const QString bad = copyL01(dir.path(), QStringLiteral("L01"));
    QString en = readAll(bad + QStringLiteral("/en.md"));
    // Cut the English section of nest_many: it then exists in Thai only.
    const qsizetype at = en.indexOf(QStringLiteral("{#nest_many}"));
    ASSERT_GT(at, 0);
    en.truncate(en.lastIndexOf(u'\n', at));
    writeAll(bad + QStringLiteral("/en.md"), en);
    const LessonCatalog c = loadLessonCatalog(dir.path());
    ASSERT_EQ(c.problems.size(), 1) << all(c.problems);
    EXPECT_TRUE(c.problems[0].file.endsWith(QStringLiteral("en.md")));
    EXPECT_TRUE(c.problems[0].message.contains(QStringLiteral("nest_many")));
    EXPECT_TRUE(c.problems[0].message.contains(QStringLiteral("th.md")));
}

TEST(LessonCatalog, MissingLanguageFile)
{
    QTemporaryDir dir;
    const QString bad = copyL01(dir.path(), QStringLiteral("L01"));
    QFile::remove(bad + QStringLiteral("/th.md"));
    const LessonCatalog c = loadLessonCatalog(dir.path());
    EXPECT_TRUE(c.lessons.empty());
    ASSERT_EQ(c.problems.size(), 1) << all(c.problems);
    EXPECT_TRUE(c.problems[0].file.endsWith(QStringLiteral("th.md")));
}

TEST(LessonCatalog, UnknownKindParameterAndOneLanguageLabelInJson)
{
    QTemporaryDir dir;
    const QString bad = copyL01(dir.path(), QStringLiteral("L01"));
    QString json = readAll(bad + QStringLiteral("/lesson.json"));
    json.replace(QStringLiteral("\"reflect_x\":"), QStringLiteral("\"reflect_z\":"));
    json.replace(QStringLiteral("[\"sx\", \"sy\"]"), QStringLiteral("[\"sx\", \"sz\"]"));
    const qsizetype th = json.indexOf(QStringLiteral(", \"th\""), json.indexOf(QStringLiteral("\"the figure F\"")));
    json.remove(th, json.indexOf(u'}', th) - th);
    writeAll(bad + QStringLiteral("/lesson.json"), json);
    const LessonCatalog c = loadLessonCatalog(dir.path());
    EXPECT_TRUE(c.lessons.empty());
    auto has = [&](int line, const QString& word) {
        for (const LessonProblem& p : c.problems)
            if (p.line == line && p.message.contains(word)) return true;
        return false;
    };
    EXPECT_TRUE(has(lineOf(json, QStringLiteral("reflect_z")), QStringLiteral("reflect_z"))) << all(c.problems);
    EXPECT_TRUE(has(lineOf(json, QStringLiteral("\"sz\"")), QStringLiteral("sz"))) << all(c.problems);
    EXPECT_TRUE(has(lineOf(json, QStringLiteral("\"the figure F\"")), QStringLiteral("\"th\""))) << all(c.problems);
}

TEST(LessonCatalog, LessonTheEngineDoesNotHave)
{
    QTemporaryDir dir;
    const QString bad = copyL01(dir.path(), QStringLiteral("L77"));
    QString json = readAll(bad + QStringLiteral("/lesson.json"));
    json.replace(QStringLiteral("\"id\": \"L01\""), QStringLiteral("\"id\": \"L77\""));
    writeAll(bad + QStringLiteral("/lesson.json"), json);
    const LessonCatalog c = loadLessonCatalog(dir.path());
    ASSERT_EQ(c.problems.size(), 1) << all(c.problems);
    EXPECT_EQ(c.problems[0].line, lineOf(json, QStringLiteral("\"id\"")));
    EXPECT_TRUE(c.problems[0].message.contains(QStringLiteral("L77")));
}

TEST(LessonCatalog, FolderWithoutLessons)
{
    QTemporaryDir dir;
    const LessonCatalog c = loadLessonCatalog(dir.path());
    EXPECT_TRUE(c.lessons.empty());
    ASSERT_EQ(c.problems.size(), 1);
    EXPECT_EQ(c.problems[0].text(),
              dir.path() + QStringLiteral(": holds no lesson folder (a folder with a lesson.json)"));
    const LessonCatalog none = loadLessonCatalog(dir.path() + QStringLiteral("/nowhere"));
    ASSERT_EQ(none.problems.size(), 1);
    EXPECT_EQ(none.problems[0].text(), dir.path() + QStringLiteral("/nowhere: no such folder"));
    const LessonCatalog file = loadLessonCatalog(QStringLiteral(CGSTEP_SOURCE_DIR "/README.md"));
    ASSERT_EQ(file.problems.size(), 1);
    EXPECT_EQ(file.problems[0].text(), QStringLiteral(CGSTEP_SOURCE_DIR "/README.md: is not a folder"));
}

TEST(LessonCatalog, FolderWithoutLessonJsonIsAProblem)
{
    QTemporaryDir dir;
    copyL01(dir.path(), QStringLiteral("L01"));
    QDir().mkpath(dir.filePath(QStringLiteral("notes")));
    const LessonCatalog c = loadLessonCatalog(dir.path());
    ASSERT_EQ(c.lessons.size(), 1u);
    ASSERT_EQ(c.problems.size(), 1) << all(c.problems);
    EXPECT_EQ(c.problems[0].text(),
              dir.path() + QStringLiteral("/notes/lesson.json: is missing (every lesson folder needs one)"));
    ASSERT_EQ(c.refused.size(), 1u);
    EXPECT_EQ(c.refused[0].folder, dir.path() + QStringLiteral("/notes"));
    EXPECT_TRUE(c.refused[0].id.isEmpty());
}

TEST(LessonCatalog, RefusedLessonsAreRemembered)
{
    QTemporaryDir dir;
    // One whose id is read, with two problems: its folder's name does not matter then...
    const QString twice = copyL01(dir.path(), QStringLiteral("K01"));
    QString en = readAll(twice + QStringLiteral("/en.md"));
    writeAll(twice + QStringLiteral("/en.md"), en.replace(QStringLiteral("{#rotate}"), QStringLiteral("{#rotation}")));
    // ...and one whose id cannot be read (a JSON syntax error): it goes by its folder's name.
    const QString unread = copyL01(dir.path(), QStringLiteral("L01-transforms-2d"));
    QString json = readAll(unread + QStringLiteral("/lesson.json"));
    writeAll(unread + QStringLiteral("/lesson.json"),
             json.replace(QStringLiteral("\"id\": \"L01\","), QStringLiteral("\"id\": \"L01\"")));
    const LessonCatalog c = loadLessonCatalog(dir.path());
    EXPECT_TRUE(c.lessons.empty());
    ASSERT_EQ(c.refused.size(), 2u) << all(c.problems);
    ASSERT_EQ(c.problems.size(), 3) << all(c.problems);
    const RefusedLesson& read = c.refused[0];
    EXPECT_EQ(read.id, QStringLiteral("L01"));
    EXPECT_EQ(read.folder, twice);
    EXPECT_EQ(read.problemCount, 2); // {#rotation} is no step, and then en.md has no {#rotate}
    EXPECT_EQ(read.problem.text(), c.problems[0].text());
    const RefusedLesson& notRead = c.refused[1];
    EXPECT_TRUE(notRead.id.isEmpty());
    EXPECT_EQ(notRead.folder, unread);
    EXPECT_EQ(notRead.problemCount, 1);
    EXPECT_EQ(notRead.problem.text(), unread + QStringLiteral("/lesson.json:3: JSON syntax: unterminated object"));
    // By id when it was read, else by the folder's name: ID or ID-something.
    EXPECT_EQ(c.findRefused(QStringLiteral("l01")), &read);
    EXPECT_EQ(c.findRefused(QStringLiteral("K01")), nullptr);
    EXPECT_EQ(c.findRefused(QStringLiteral("L01-transforms-2d")), &notRead);
    EXPECT_EQ(c.findRefused(QStringLiteral("L01-trans")), nullptr);
}

} // namespace cgstep
