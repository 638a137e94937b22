// The lesson recorder: one PNG of the whole window per step, named so that they sort in step
// order (L01-01-figure.png, L01-02-scale.png, …).
#pragma once

#include "session/lesson_catalog.hpp"

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

namespace cgstep {

class MainWindow;

struct ExportOptions {
    QString lang = QStringLiteral("en");
    QString outDir;
    QString animationFile; // --out FILE.gif or FILE.mp4: an animation instead of PNGs
    QString handoutFile;   // handout --out FILE.pdf
    QSize size{1440, 900};
    qreal scale = 1;
    bool presentation = false; // the presentation layout (F5): drawing large, text and values beside
    bool practice = false;     // with --practice: exercise steps ask instead of showing their result
    int onlyStep = -1;         // with --step: that step alone (0-based)
};

// The window dressed for an export (language, size, layout, lesson) while it lives; the
// window's lesson, step, language, size and layout are put back when it goes.
class WindowForExport {
public:
    WindowForExport(MainWindow& window, const Lesson& lesson, const ExportOptions& options);
    ~WindowForExport();
    WindowForExport(const WindowForExport&) = delete;
    WindowForExport& operator=(const WindowForExport&) = delete;
    // Step `index` on screen, laid out and painted as a viewer would see it, as an image.
    QImage grabStep(int index);
    // Step `index` on screen, laid out and painted.
    void showStep(int index);
    // The current step laid out again after a change of parameters, as an image.
    QImage grabCurrent();

private:
    MainWindow& window_;
    const Lesson& lesson_;
    const ExportOptions& options_;
    const Lesson* before_;
    int beforeStep_;
    QString beforeLang_;
    QSize beforeSize_;
    bool beforeLayout_;
};

// The file name of step `index` (0-based) of `count`.
QString exportFileName(const QString& lessonId, int index, int count, const QString& stepId);

// Walks every step of `lesson` in `window` and writes its PNG; the window's lesson, step and
// language are put back afterwards. On failure returns what was written and sets *error. Each
// step whose screenshot would cut something off (MainWindow::layoutProblems) adds a line to
// *warnings: "L01 step 3 (rotate): the text needs a scroll".
QStringList exportLessonSteps(MainWindow& window, const Lesson& lesson, const ExportOptions& options, QString* error,
                              QStringList* warnings = nullptr);

} // namespace cgstep
