// The command line's options and the checks of their values: those that need no lesson before
// Qt starts, --set against the lesson's parameters. A refusal is one line that names the value
// and what is accepted; the same fault reads the same for every option ("--scale 'nan' is not
// a finite number (accepted: 0.5 to 4)").
#pragma once

#include "cli/frame.hpp"
#include "session/lesson_catalog.hpp"
#include "window/export.hpp"

#include <QCommandLineParser>
#include <QSize>
#include <QString>
#include <QStringList>

#include <vector>

namespace cgstep {

struct Options {
    QCommandLineParser parser;
    QCommandLineOption lessons{QStringLiteral("lessons"), {}, QStringLiteral("DIR")};
    QCommandLineOption lang{QStringLiteral("lang"), {}, QStringLiteral("LANG")};
    QCommandLineOption lesson{QStringLiteral("lesson"), {}, QStringLiteral("ID")};
    QCommandLineOption step{QStringLiteral("step"), {}, QStringLiteral("STEP")};
    QCommandLineOption set{QStringLiteral("set"), {}, QStringLiteral("NAME=VALUE")};
    QCommandLineOption preset{QStringLiteral("preset"), {}, QStringLiteral("ID")};
    QCommandLineOption scene{QStringLiteral("scene"), {}, QStringLiteral("FILE")};
    QCommandLineOption out{QStringLiteral("out"), {}, QStringLiteral("DIR")};
    QCommandLineOption size{QStringLiteral("size"), {}, QStringLiteral("WxH")};
    QCommandLineOption scale{QStringLiteral("scale"), {}, QStringLiteral("N")};
    QCommandLineOption method{QStringLiteral("method"), {}, QStringLiteral("METHOD")};
    QCommandLineOption json{QStringLiteral("json")};
    QCommandLineOption quick{QStringLiteral("quick")};
    QCommandLineOption ui{QStringLiteral("ui")};
    QCommandLineOption shading{QStringLiteral("shading"), {}, QStringLiteral("SHADING")};
    QCommandLineOption maxCoverage{QStringLiteral("max-coverage-error"), {}, QStringLiteral("E")};
    QCommandLineOption maxLevel{QStringLiteral("max-level-error"), {}, QStringLiteral("G")};
    QCommandLineOption animate{QStringLiteral("animate"), {}, QStringLiteral("NAME=FROM:TO:FRAMES")};
    QCommandLineOption presentation{QStringLiteral("presentation")};
    QCommandLineOption practice{QStringLiteral("practice")};
    QCommandLineOption measure{QStringLiteral("measure-startup")};
    QCommandLineOption help{{QStringLiteral("h"), QStringLiteral("help")}};
    QCommandLineOption version{{QStringLiteral("v"), QStringLiteral("version")}};

    Options();
    QString lessonsRoot() const; // --lessons DIR, or the built-in :/lessons
};

// Limits of `export`: the window's size, the scale, and the image written (size × scale).
namespace limits {
constexpr QSize kMinSize{320, 240}, kMaxSize{3840, 2160};
constexpr double kMinScale = 0.5, kMaxScale = 4;
constexpr int kMaxImageSide = 8192;
constexpr QSize kMinFrame{16, 16}, kMaxFrame{4096, 4096}; // `frame`'s image
} // namespace limits

// What `frame` writes: the file (empty: LESSON-METHOD.png here), its pixels, the algorithm
// (empty: the lesson's first).
struct FrameOptions {
    QString out;
    QSize size{256, 256};
    bool sizeGiven = false; // a lesson whose frame has one size refuses another
    QString method;
};

// Text shown with its control characters visible (\n, \t, \x1b, \u2028), so that a message
// stays one line and sends no terminal escape.
QString visible(const QString& text);
// User text in a message: 'text', visible, and cut to its first 120 characters.
QString quoted(const QString& text);
// The one shape of a refused value: "WHAT 'VALUE' FAULT (accepted: ACCEPTED)".
QString refusal(const QString& what, const QString& value, const QString& fault, const QString& accepted);

enum class NumberText { Finite, NotFinite, NotANumber };
// A C-locale number ("2.5", "-1e3"); nan, inf and what overflows a double are NotFinite.
NumberText readNumber(const QString& text, double* value);
// The fault of a number that is not Finite: "is not a number" or "is not a finite number".
QString numberFault(NumberText t);

// Checks every option's value that can be checked without a lesson (none empty, --lang,
// --lessons, --out, --size and --scale with the image they make) and fills *exportOptions, or
// for `frame` (whose --out is a file and --size the image's) *frameOptions with --method too.
// Returns the refusal, or an empty string.
QString checkOptions(const Options& o, const QString& command, ExportOptions* exportOptions,
                     FrameOptions* frameOptions);

// Refusals about the lesson folder: lesson `id` was refused (its first problem and how many
// more), or the catalog has no lesson at all (see findLessonOrExplain in cli.hpp).
QString refusedLessonText(const RefusedLesson& r, const QString& id, const QString& root);
QString noLessonText(const LessonCatalog& catalog, const QString& root);

// The steps in a message: all ids when eight or fewer, else the count, the first five and the
// last ("1 to 16, or one of their 16 ids: figure, scale, reflect_y, reflect_x, rotate, …,
// nest_many").
QString describeSteps(const std::vector<QString>& ids);

} // namespace cgstep
