#include "cli/cli.hpp"

#include "cli/cli_checks.hpp"
#include "cli/frame.hpp"
#include "cli/lab_commands.hpp"
#include "cli/trace_json.hpp"
#include "cli/trace_text.hpp"
#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_session.hpp"
#include "session/number_format.hpp"
#include "session/practice.hpp"
#include "session/scene_file.hpp"
#include "session/thai_dictionary.hpp"
#include "window/animation.hpp"
#include "window/export.hpp"
#include "window/handout.hpp"
#include "window/main_window.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QFont>
#include <QImageWriter>
#include <QJsonDocument>
#include <QLocale>
#include <QRegularExpression>
#include <QSettings>
#include <QTimer>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <unistd.h>

namespace cgstep {

namespace {

constexpr int kBadInput = 2;

// Options that take a value, so that the command word can be found before Qt starts.
const QStringList kValueOptionNames = {"--lessons", "--lang",    "--lesson", "--step",
                                       "--set",     "--scene",   "--out",    "--size",
                                       "--scale",   "--method",  "--shading", "--max-coverage-error",
                                       "--max-level-error", "--animate"};
const QStringList kCommands = {"lessons", "trace", "export", "handout", "frame", "bench", "mesh"};

int outputError = 0; // errno of the first write to stdout that failed

void printOut(const QString& s)
{
    if (std::fputs(s.toUtf8().constData(), stdout) < 0 && outputError == 0) outputError = errno ? errno : EIO;
}

// One line on stderr; control characters in it are shown visibly.
void printLine(const char* prefix, const QString& message)
{
    std::fputs((QLatin1String(prefix) + visible(message) + u'\n').toUtf8().constData(), stderr);
}

int fail(const QString& message)
{
    printLine("cgstep: ", message);
    return kBadInput;
}

void warnAll(const QList<LessonProblem>& problems)
{
    for (const LessonProblem& p : problems) printLine("cgstep: warning: ", p.text());
}

// A run that printed its output succeeds only when all of it reached stdout (not a full disk).
int finishOutput(int code)
{
    if (std::fflush(stdout) != 0 && outputError == 0) outputError = errno ? errno : EIO;
    if (code != 0 || (outputError == 0 && !std::ferror(stdout))) return code;
    return fail(QStringLiteral("cannot write the output: %1")
                    .arg(QString::fromLocal8Bit(std::strerror(outputError ? outputError : EIO))));
}

// The first argument that is neither an option nor an option's value.
QString commandWord(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        const QString a = QString::fromLocal8Bit(argv[i]);
        if (a.startsWith(u'-')) {
            if (kValueOptionNames.contains(a)) ++i;
            continue;
        }
        return a;
    }
    return {};
}

bool hasFlag(int argc, char** argv, std::initializer_list<const char*> names)
{
    for (int i = 1; i < argc; ++i)
        for (const char* n : names)
            if (qstrcmp(argv[i], n) == 0) return true;
    return false;
}

QString usage()
{
    return QStringLiteral(
        "Usage:\n"
        "  cgstep [--lesson ID] [--step STEP] [--preset ID] [--set NAME=VALUE]... [--scene FILE] [--lang th|en]\n"
        "      Open the window (on the last lesson and step, or the ones given).\n"
        "  cgstep lessons [--lang th|en]\n"
        "      List the lessons: id and title.\n"
        "  cgstep trace LESSON [--preset ID] [--set NAME=VALUE]... [--scene FILE] [--step STEP] [--json]\n"
        "      Print the engine's records (matrices, points, decisions) for the parameters.\n"
        "  cgstep export LESSON|all --out DIR [--lang th|en] [--size WxH] [--scale N]\n"
        "                [--presentation] [--practice] [--preset ID] [--set NAME=VALUE]... [--scene FILE]\n"
        "      Write one PNG of the whole window per step, named in step order; a warning on\n"
        "      stderr for each step whose screenshot would cut something off. --size is the\n"
        "      window's, from 320x240 to 3840x2160 (1440x900 if not given); --scale from 0.5\n"
        "      to 4 multiplies its pixels; the image is at most 8192 pixels on each side.\n"
        "      --step STEP writes that step alone; --practice shows each exercise step asking\n"
        "      for its result, as a student in practice sees it.\n"
        "  cgstep export LESSON --out FILE.gif|FILE.mp4 [--step STEP --animate NAME=FROM:TO:FRAMES]\n"
        "      An animation: every step in order, one second each; or with --animate the step\n"
        "      STEP while the parameter NAME goes from FROM to TO in FRAMES frames (2 to 600),\n"
        "      ten a second, as in --step t2 --animate theta=0:360:73. A .gif is written by\n"
        "      giflib; an .mp4 needs the ffmpeg program. The other export options apply.\n"
        "  cgstep handout LESSON|all --out FILE.pdf [--lang th|en] [--size WxH] [--preset ID] [--set NAME=VALUE]...\n"
        "      A handout to print: a title page (the lesson, the thesis's sections, the date, the\n"
        "      steps), then a page per step with its text, its drawing as lines and text, and its\n"
        "      matrices and values, laid out as in a window of --size (1440x900 if not given).\n"
        "  cgstep frame LESSON [--method METHOD] [--size WxH] [--scene FILE]\n"
        "               [--out FILE.png] [--preset ID] [--set NAME=VALUE]...\n"
        "      Write the picture the lesson computes pixel by pixel, the image itself:\n"
        "      L08-L10 the polygon scene as the eye sees it, each pixel the colour of the face\n"
        "      it shows, black where none, by zbuffer (the default) or raycast; L11 the lit\n"
        "      sphere in colour, exact (the default), flat, gouraud or per_pixel; L12 the\n"
        "      DigiImage card's 256x256 grey frame memory, its levels by thesis (the\n"
        "      default), corrected or direct. --size from 16x16 to 4096x4096 (256x256 if not\n"
        "      given); --out LESSON-METHOD.png in this folder if not given.\n"
        "  cgstep bench [--json] [--quick]\n"
        "      Time every method of the Lab's stages (sphere, shading, hidden, intersection,\n"
        "      containment, depth, raster) with the recorder off, each against its exact\n"
        "      reference: a table, or with --json a list of {stage, method, params, median_ms,\n"
        "      p10_ms, p90_ms, error, error_unit}. --quick runs shorter series in under a minute.\n"
        "  cgstep bench --ui [--json] [--quick] [--lang th|en] [--lesson ID]\n"
        "      Time every step of every lesson (or of one) drawn as export draws it, offscreen at\n"
        "      1920x1080: the engine's run, the views' refill and the paint, 7 runs a step (3 with\n"
        "      --quick) after one to warm it. Per lesson the median and 95th percentile in ms and\n"
        "      the worst step; with --json rows of bench's shape, stage ui, method the lesson,\n"
        "      params {steps, runs, p95_ms, engine_ms, worst_step, worst_step_ms}.\n"
        "  cgstep mesh --size N --shading flat_centre|gouraud|per_pixel\n"
        "              --max-coverage-error E --max-level-error G [--json]\n"
        "      The coarsest sphere mesh (rings 6 to 180 by 3, segments 2/3 of the rings) whose\n"
        "      N x N picture (N from 16 to 1024) differs from the exact sphere's in at most a\n"
        "      fraction E of the pixels' coverage (0 to 1) and G grey levels on average (0 to\n"
        "      255): {rings, segments, facets, coverage_error, level_error}.\n"
        "\n"
        "Options:\n"
        "  --lessons DIR       read the lessons from DIR instead of the built-in ones\n"
        "  --measure-startup   open the window, print the time to its first frame, and quit\n"
        "  -h, --help          show this help\n"
        "  -v, --version       show the version\n"
        "\n"
        "A STEP is a step's number (from 1) or its id; a LESSON is an id such as L01.\n"
        "A preset ID sets the parameters of one of the thesis's figures (L12: fig3_5a to fig3_5d,\n"
        "fig3_13a to fig3_13d, backlit); --set NAME=VALUE goes over it.\n"
        "A scene FILE is JSON: for L02 {\"window\": [xmin, ymin, xmax, ymax], \"segments\": [[x1, y1, x2, y2], ...]},\n"
        "for L03 {\"zooms\": [[xmin, ymin, xmax, ymax], ...]}. A choice is given by its id (--set display=hercules).\n"
        "Errors in the input print one line and exit with code 2, as does output that cannot be\n"
        "written (a full disk).\n");
}

// The step index for STEP (a number from 1 or an id), or −1 with *error set.
int stepIndex(const LessonSession& s, const QString& step, QString* error)
{
    const int i = s.indexOfStep(step);
    if (i < 0) {
        std::vector<QString> ids;
        for (const cg::Step& st : s.steps()) ids.push_back(QString::fromStdString(st.id));
        *error = QStringLiteral("%1 has no step %2 (steps: %3)").arg(s.lesson()->id, quoted(step), describeSteps(ids));
    }
    return i;
}

// The scene of --scene FILE, or the lesson's own when the option is not given.
std::optional<cg::Scene> sceneOption(const Options& o, const Lesson& lesson, QString* error)
{
    const cg::Scene like = lesson.program->defaultScene();
    if (!o.parser.isSet(o.scene)) return like;
    if (!lesson.program->takesScene()) {
        *error = QStringLiteral("%1 takes no scene file (--scene)").arg(lesson.id);
        return std::nullopt;
    }
    return readSceneFile(o.parser.value(o.scene), like, error);
}

// --set over --preset over `under` (a scene's view) over the defaults.
std::optional<cg::Params> settingsOf(const Options& o, const Lesson& lesson, cg::Params under, QString* error)
{
    if (o.parser.isSet(o.preset)) {
        const QString id = o.parser.value(o.preset).trimmed();
        const auto preset = lesson.program->preset(id.toStdString());
        if (!preset) {
            QStringList ids;
            for (const cg::Preset& p : lesson.program->presets()) ids << QString::fromStdString(p.id);
            *error = refusal(QStringLiteral("--preset"), id, QStringLiteral("is not a preset of %1").arg(lesson.id),
                             ids.isEmpty() ? QStringLiteral("none") : ids.join(QStringLiteral(", ")));
            return std::nullopt;
        }
        for (const auto& [name, value] : preset->values) under[name] = value;
    }
    return parseSettings(lesson, o.parser.values(o.set), error, under);
}

// The frame a lesson computes itself, written as a PNG; its path on stdout.
int runFrame(const Options& o, const QStringList& args, const FrameOptions& f)
{
    if (args.size() < 2)
        return fail(QStringLiteral("frame needs a lesson id, as in: cgstep frame L10 --out frame.png"));
    if (args.size() > 2) return fail(QStringLiteral("frame takes one lesson; unexpected %1").arg(quoted(args[2])));
    const LessonCatalog catalog = loadLessonCatalog(o.lessonsRoot());
    QString error;
    const Lesson* lesson = findLessonOrExplain(catalog, args[1], o.lessonsRoot(), &error);
    if (!lesson) return fail(error);
    const cg::FrameMethods methods = lesson->program->frameMethods();
    if (methods.ids.empty())
        return fail(QStringLiteral("%1 has no frame (frame draws those of L08 to L12)").arg(lesson->id));
    QStringList ids;
    for (const std::string& m : methods.ids) ids << QString::fromStdString(m);
    const QString method = f.method.isEmpty() ? ids.front() : f.method;
    if (!ids.contains(method))
        return fail(refusal(QStringLiteral("--method"), f.method, QStringLiteral("is not a method of %1's frame").arg(lesson->id),
                            ids.join(QStringLiteral(", "))));
    QSize size = f.size;
    if (methods.fixedWidth > 0) {
        const QSize fixed(methods.fixedWidth, methods.fixedHeight);
        if (f.sizeGiven && f.size != fixed)
            return fail(refusal(QStringLiteral("--size"), QStringLiteral("%1x%2").arg(f.size.width()).arg(f.size.height()),
                                QStringLiteral("is not the size of %1's frame").arg(lesson->id),
                                QStringLiteral("%1x%2").arg(fixed.width()).arg(fixed.height())));
        size = fixed;
    }
    const auto scene = sceneOption(o, *lesson, &error);
    if (!scene) return fail(error);
    const auto params = settingsOf(o, *lesson, lesson->program->sceneParams(*scene), &error);
    if (!params) return fail(error);
    const QImage image =
        frameImage(lesson->program->frame(*params, *scene, method.toStdString(), size.width(), size.height()));
    const QString path = f.out.isEmpty() ? QStringLiteral("%1-%2.png").arg(lesson->id, method) : f.out;
    QImageWriter writer(path, "png");
    if (!writer.write(image))
        return fail(QStringLiteral("cannot write --out %1: %2").arg(quoted(path), writer.errorString()));
    printOut(QStringLiteral("%1: %2x%3 %4 frame in %5\n")
                 .arg(lesson->id)
                 .arg(size.width())
                 .arg(size.height())
                 .arg(method, QDir::toNativeSeparators(path)));
    return 0;
}

// Listing is the command that reports a lesson folder's state: each refused lesson's problems
// are warnings, and only a folder with no lesson at all is refused.
int runLessons(const Options& o)
{
    const LessonCatalog catalog = loadLessonCatalog(o.lessonsRoot());
    if (catalog.lessons.empty()) return fail(noLessonText(catalog, o.lessonsRoot()));
    warnAll(catalog.problems);
    const QString lang = o.parser.isSet(o.lang) ? o.parser.value(o.lang) : QStringLiteral("en");
    for (const Lesson& l : catalog.lessons) printOut(QStringLiteral("%1  %2\n").arg(l.id, l.title(lang)));
    return 0;
}

// A run about one lesson fails on that lesson's problems and says nothing of the others'.
int runTrace(const Options& o, const QStringList& args)
{
    if (args.size() < 2) return fail(QStringLiteral("trace needs a lesson id, as in: cgstep trace L01 --json"));
    if (args.size() > 2) return fail(QStringLiteral("trace takes one lesson; unexpected %1").arg(quoted(args[2])));
    const LessonCatalog catalog = loadLessonCatalog(o.lessonsRoot());
    QString error;
    const Lesson* lesson = findLessonOrExplain(catalog, args[1], o.lessonsRoot(), &error);
    if (!lesson) return fail(error);
    const auto scene = sceneOption(o, *lesson, &error);
    if (!scene) return fail(error);
    const auto params = settingsOf(o, *lesson, lesson->program->sceneParams(*scene), &error);
    if (!params) return fail(error);
    LessonSession session;
    session.open(lesson, *params, *scene);
    int only = -1;
    if (o.parser.isSet(o.step) && (only = stepIndex(session, o.parser.value(o.step), &error)) < 0) return fail(error);
    if (o.parser.isSet(o.json)) {
        const QJsonObject j = traceToJson(lesson->id, session.params(), session.steps(), only);
        printOut(QString::fromUtf8(QJsonDocument(j).toJson(QJsonDocument::Indented)));
    } else {
        printOut(traceToText(lesson->id, session.params(), session.steps(), only));
    }
    return 0;
}

// export --out FILE.gif|FILE.mp4: the steps in order, or with --animate one step swept.
int runAnimation(MainWindow& window, const Options& o, const Lesson& lesson, const ExportOptions& opt)
{
    QString error;
    AnimationOptions a;
    a.file = opt.animationFile;
    a.step = opt.onlyStep;
    if (o.parser.isSet(o.animate)) {
        if (a.step < 0) return fail(QStringLiteral("--animate needs --step STEP, the step that stays on screen"));
        if (!(a.sweep = parseSweep(*lesson.program, lesson.id, o.parser.value(o.animate), &error))) return fail(error);
    } else if (a.step >= 0) {
        return fail(QStringLiteral("--step with --out %1 needs --animate NAME=FROM:TO:FRAMES, the parameter to sweep")
                        .arg(quoted(a.file)));
    }
    const int frames = exportAnimation(window, lesson, opt, a, &error);
    if (frames < 0) return fail(error);
    printOut(QStringLiteral("%1: %2 frames in %3\n").arg(lesson.id).arg(frames).arg(QDir::toNativeSeparators(a.file)));
    return 0;
}

// `opt` holds the checked --out, --lang, --size, --scale and --presentation.
int runExport(QApplication& app, const Options& o, const QStringList& args, const ExportOptions& opt)
{
    setUpApplicationLook(app);
    if (args.size() < 2)
        return fail(QStringLiteral("export needs a lesson id or 'all', as in: cgstep export L01 --out DIR"));
    if (args.size() > 2)
        return fail(QStringLiteral("export takes one lesson or 'all'; unexpected %1").arg(quoted(args[2])));
    if (!o.parser.isSet(o.out))
        return fail(QStringLiteral("export needs --out DIR, the folder for the PNG files (or --out FILE.gif for an animation)"));
    const LessonCatalog catalog = loadLessonCatalog(o.lessonsRoot());
    QString error;
    const auto lessons = chosenLessons(catalog, o, args[1], QStringLiteral("export all"), &error);
    if (!lessons) return fail(error);
    std::optional<cg::Params> params;
    std::optional<cg::Scene> scene;
    if (lessons->size() == 1) {
        // Only what is given: the lesson opens at its defaults, and each change runs it again.
        if (o.parser.isSet(o.scene) && !(scene = sceneOption(o, *lessons->front(), &error))) return fail(error);
        const cg::Params view = scene ? lessons->front()->program->sceneParams(*scene) : cg::Params{};
        if ((o.parser.isSet(o.set) || o.parser.isSet(o.preset) || !view.empty()) &&
            !(params = settingsOf(o, *lessons->front(), view, &error)))
            return fail(error);
    } else if (o.parser.isSet(o.set) || o.parser.isSet(o.scene) || o.parser.isSet(o.preset) ||
               o.parser.isSet(o.step) || !opt.animationFile.isEmpty()) {
        return fail(QStringLiteral("--set, --preset, --scene, --step and an animation need one lesson, not 'all'"));
    }

    // Batch mode: the language is set before any widget exists.
    Language::instance().set(opt.lang);
    MainWindow window(&catalog, nullptr);
    window.setAttribute(Qt::WA_DontShowOnScreen);
    window.resize(opt.size);
    window.show();
    int total = 0;
    for (const Lesson* l : *lessons) {
        window.openLesson(l->id);
        if (params) window.session()->setParams(*params);
        if (scene) window.session()->setScene(*scene);
        if (opt.practice) window.practice()->setEnabled(true);
        ExportOptions one = opt;
        if (o.parser.isSet(o.step) && (one.onlyStep = stepIndex(*window.session(), o.parser.value(o.step), &error)) < 0)
            return fail(error);
        if (!opt.animationFile.isEmpty()) return runAnimation(window, o, *l, one);
        QStringList warnings;
        const QStringList files = exportLessonSteps(window, *l, one, &error, &warnings);
        for (const QString& w : warnings) printLine("cgstep: warning: ", w);
        total += static_cast<int>(files.size());
        if (!error.isEmpty()) return fail(error);
        printOut(QStringLiteral("%1: %2 screenshots in %3\n")
                     .arg(l->id)
                     .arg(files.size())
                     .arg(QDir::toNativeSeparators(opt.outDir)));
    }
    return total > 0 ? 0 : fail(QStringLiteral("no lesson to export"));
}

// handout LESSON|all --out FILE.pdf: a title page and a page per step, in one PDF.
int runHandout(QApplication& app, const Options& o, const QStringList& args, const ExportOptions& opt)
{
    setUpApplicationLook(app);
    if (args.size() < 2)
        return fail(QStringLiteral("handout needs a lesson id or 'all', as in: cgstep handout L01 --out L01.pdf"));
    if (args.size() > 2)
        return fail(QStringLiteral("handout takes one lesson or 'all'; unexpected %1").arg(quoted(args[2])));
    if (opt.handoutFile.isEmpty()) return fail(QStringLiteral("handout needs --out FILE.pdf"));
    const LessonCatalog catalog = loadLessonCatalog(o.lessonsRoot());
    QString error;
    const auto lessons = chosenLessons(catalog, o, args[1], QStringLiteral("handout all"), &error);
    if (!lessons) return fail(error);
    std::optional<cg::Params> params;
    if (lessons->size() == 1 && (o.parser.isSet(o.set) || o.parser.isSet(o.preset)) &&
        !(params = settingsOf(o, *lessons->front(), {}, &error)))
        return fail(error);
    if (lessons->size() > 1 && (o.parser.isSet(o.set) || o.parser.isSet(o.preset)))
        return fail(QStringLiteral("--set and --preset need one lesson, not 'all'"));
    Language::instance().set(opt.lang);
    MainWindow window(&catalog, nullptr);
    window.setAttribute(Qt::WA_DontShowOnScreen);
    window.resize(o.parser.isSet(o.size) ? opt.size : HandoutOptions{}.window);
    window.show();
    if (params) {
        window.openLesson(lessons->front()->id);
        window.session()->setParams(*params);
    }
    HandoutOptions h;
    h.file = opt.handoutFile;
    h.lang = opt.lang;
    if (o.parser.isSet(o.size)) h.window = opt.size;
    const int pages = writeHandout(window, *lessons, h, &error);
    if (pages < 0) return fail(error);
    printOut(QStringLiteral("%1: %2 pages in %3\n")
                 .arg(lessons->size() == 1 ? lessons->front()->id : QStringLiteral("all"))
                 .arg(pages)
                 .arg(QDir::toNativeSeparators(h.file)));
    return 0;
}

QString initialLanguage(const Options& o, QSettings* settings)
{
    if (o.parser.isSet(o.lang)) return o.parser.value(o.lang);
    if (settings && settings->contains(QStringLiteral("language")))
        return settings->value(QStringLiteral("language")).toString();
    return QLocale::system().language() == QLocale::Thai ? QStringLiteral("th") : QStringLiteral("en");
}

// What the window opens on: the lesson of --lesson, with --set and --scene checked against it.
struct WindowStart {
    const Lesson* lesson = nullptr;
    std::optional<cg::Params> params;
    std::optional<cg::Scene> scene;
};

std::optional<WindowStart> windowStart(const Options& o, const LessonCatalog& catalog, QString* error)
{
    WindowStart w;
    if (catalog.lessons.empty())
        *error = noLessonText(catalog, o.lessonsRoot());
    else if (o.parser.isSet(o.lesson))
        w.lesson = findLessonOrExplain(catalog, o.parser.value(o.lesson), o.lessonsRoot(), error);
    else if (o.parser.isSet(o.set))
        *error = QStringLiteral("--set needs --lesson ID to say whose parameters they are");
    else if (o.parser.isSet(o.scene))
        *error = QStringLiteral("--scene needs --lesson ID to say whose scene it is");
    else if (o.parser.isSet(o.step))
        *error = QStringLiteral("--step needs --lesson ID");
    if (!error->isEmpty()) return std::nullopt;
    if (w.lesson && o.parser.isSet(o.scene) && !(w.scene = sceneOption(o, *w.lesson, error))) return std::nullopt;
    const cg::Params view = w.scene ? w.lesson->program->sceneParams(*w.scene) : cg::Params{};
    if (w.lesson && (o.parser.isSet(o.set) || o.parser.isSet(o.preset) || !view.empty()) &&
        !(w.params = settingsOf(o, *w.lesson, view, error)))
        return std::nullopt;
    return w;
}

// The window shows every lesson problem above the canvas; stderr has them as warnings.
int runWindow(QApplication& app, const Options& o, const QElapsedTimer& clock)
{
    setUpApplicationLook(app);
    const LessonCatalog catalog = loadLessonCatalog(o.lessonsRoot());
    // Tests and lesson recorders point CGSTEP_SETTINGS at a file of their own.
    std::unique_ptr<QSettings> settings;
    if (const QString path = qEnvironmentVariable("CGSTEP_SETTINGS"); !path.isEmpty())
        settings = std::make_unique<QSettings>(path, QSettings::IniFormat);
    else
        settings = std::make_unique<QSettings>();
    const QString lang = initialLanguage(o, settings.get());
    if (!Language::isKnown(lang))
        return fail(
            QStringLiteral("the settings' language %1 is not one of cgstep's (accepted: th, en)").arg(quoted(lang)));
    QString error;
    const auto start = windowStart(o, catalog, &error);
    if (!start) return fail(error);

    Language::instance().set(lang);
    MainWindow window(&catalog, settings.get());
    if (start->lesson) window.openLesson(start->lesson->id);
    if (start->params) window.session()->setParams(*start->params);
    if (start->scene) window.session()->setScene(*start->scene);
    if (o.parser.isSet(o.step)) {
        const int i = stepIndex(*window.session(), o.parser.value(o.step), &error);
        if (i < 0) return fail(error);
        window.session()->setStepIndex(i);
    }
    warnAll(catalog.problems);
    window.showProblems(catalog.problems);
    if (o.parser.isSet(o.measure)) {
        QObject::connect(&window, &MainWindow::firstFramePainted, &app, [&clock] {
            printOut(QStringLiteral("first frame after %1 ms\n").arg(clock.elapsed()));
            QTimer::singleShot(0, qApp, &QCoreApplication::quit);
        });
    }
    window.show();
    return app.exec();
}

// The offscreen platform says, at every window resize, that it "does not support
// propagateSizeHints()": true and harmless, and it would bury cgstep's own messages.
QtMessageHandler previousHandler = nullptr;

void quietOffscreenNoise(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (message.contains(QLatin1String("propagateSizeHints"))) return;
    if (previousHandler)
        previousHandler(type, context, message);
    else
        std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
}

// Qt warns on every start without XDG_RUNTIME_DIR (CI, ssh, cron); give it the folder it
// would pick itself, so that stderr carries only what cgstep says.
void giveQtARuntimeDir()
{
    if (!qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) return;
    const QByteArray dir = QDir::tempPath().toLocal8Bit() + "/runtime-" + QByteArray::number(getuid());
    if (QDir().mkpath(QString::fromLocal8Bit(dir)) &&
        QFile::setPermissions(QString::fromLocal8Bit(dir), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner))
        qputenv("XDG_RUNTIME_DIR", dir);
}

} // namespace

void setUpApplicationLook(QApplication& app)
{
    // A Latin family first and Thai ones after it, so that both scripts look the same everywhere.
    QFont f = app.font();
    f.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("Waree"), QStringLiteral("Loma"),
                   QStringLiteral("Garuda"), QStringLiteral("Noto Sans Thai")});
    f.setPointSizeF(std::max(10.5, f.pointSizeF()));
    app.setFont(f);
}

std::optional<std::vector<const Lesson*>> chosenLessons(const LessonCatalog& catalog, const Options& o,
                                                        const QString& which, const QString& command, QString* error)
{
    std::vector<const Lesson*> lessons;
    if (which != QLatin1String("all")) {
        if (const Lesson* l = findLessonOrExplain(catalog, which, o.lessonsRoot(), error)) return {{l}};
        return std::nullopt;
    }
    if (catalog.lessons.empty()) {
        *error = noLessonText(catalog, o.lessonsRoot());
        return std::nullopt;
    }
    if (!catalog.refused.empty()) {
        const RefusedLesson& r = catalog.refused.front();
        const QString id = r.id.isEmpty() ? QFileInfo(r.folder).fileName() : r.id;
        *error = command + QStringLiteral(": ") + refusedLessonText(r, id, o.lessonsRoot());
        return std::nullopt;
    }
    for (const Lesson& l : catalog.lessons) lessons.push_back(&l);
    return lessons;
}

int runMain(int argc, char** argv)
{
    QElapsedTimer clock;
    clock.start();
    const QString command = commandWord(argc, argv);
    const bool info = hasFlag(argc, argv, {"-h", "--help", "-v", "--version"});
    const bool windowed = command.isEmpty() && !info;

    // The arguments are checked before Qt starts, so that a typo never needs a display.
    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
    Options o;
    if (!o.parser.parse(arguments)) return fail(o.parser.errorText() + QStringLiteral(" (see cgstep --help)"));
    if (o.parser.isSet(o.help)) {
        printOut(usage());
        return finishOutput(0);
    }
    if (o.parser.isSet(o.version)) {
        printOut(QStringLiteral("cgstep %1\n").arg(QStringLiteral(CGSTEP_VERSION)));
        return finishOutput(0);
    }
    if (!command.isEmpty() && !kCommands.contains(command))
        return fail(QStringLiteral("unknown command %1 (commands: lessons, trace, export, handout, frame, bench, mesh; see cgstep --help)")
                        .arg(quoted(command)));
    ExportOptions exportOptions;
    FrameOptions frameOptions;
    if (const QString refused = checkOptions(o, command, &exportOptions, &frameOptions); !refused.isEmpty())
        return fail(refused);
    MeshOptions meshOptions;
    if (command == QLatin1String("mesh"))
        if (const QString refused = checkMeshOptions(o, &meshOptions); !refused.isEmpty()) return fail(refused);
    if (command == QLatin1String("bench"))
        if (const QString refused = checkBenchOptions(o); !refused.isEmpty()) return fail(refused);

    // Without a window Qt must not look for a display: set before the application object exists.
    if (!windowed && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    if (windowed && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        return fail(QStringLiteral("no display to open a window on (DISPLAY is not set); "
                                   "to write the screenshots instead: cgstep export L01 --out DIR"));

    // Once per process: a second install would chain the handler to itself (in-process callers).
    static const bool quiet = (previousHandler = qInstallMessageHandler(quietOffscreenNoise), true);
    (void)quiet;
    giveQtARuntimeDir();

    // bench --ui draws the window as export does, so it needs widgets and Thai line breaks too.
    const bool drawsWindows = windowed || command == QLatin1String("export") || command == QLatin1String("handout") ||
                              (command == QLatin1String("bench") && o.parser.isSet(o.ui));
    std::unique_ptr<QCoreApplication> app;
    if (drawsWindows) {
        useLessonThaiDictionary(); // before Qt's first Thai line is broken; the other commands lay out none
        app = std::make_unique<QApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName(QStringLiteral("cgstep"));
    QCoreApplication::setOrganizationName(QStringLiteral("cgstep"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CGSTEP_VERSION));

    const QStringList args = o.parser.positionalArguments();
    if (command == QLatin1String("lessons")) return finishOutput(runLessons(o));
    if (command == QLatin1String("trace")) return finishOutput(runTrace(o, args));
    if (command == QLatin1String("frame")) return finishOutput(runFrame(o, args, frameOptions));
    if (command == QLatin1String("bench") || command == QLatin1String("mesh")) {
        QString error;
        const int code = command == QLatin1String("bench") ? runBench(o, args, printOut, &error)
                                                           : runMesh(o, args, meshOptions, printOut, &error);
        if (!error.isEmpty()) printLine("cgstep: ", error);
        return finishOutput(code);
    }
    if (command == QLatin1String("export"))
        return finishOutput(runExport(static_cast<QApplication&>(*app), o, args, exportOptions));
    if (command == QLatin1String("handout"))
        return finishOutput(runHandout(static_cast<QApplication&>(*app), o, args, exportOptions));
    return finishOutput(runWindow(static_cast<QApplication&>(*app), o, clock));
}

} // namespace cgstep
