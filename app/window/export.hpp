// The lesson recorder: one PNG of the whole window per step, named so that they sort in step
// order (L01-01-figure.png, L01-02-scale.png, …).
#pragma once

#include "session/lesson_catalog.hpp"

#include <QSize>
#include <QString>
#include <QStringList>

namespace cgstep {

class MainWindow;

struct ExportOptions {
    QString lang = QStringLiteral("en");
    QString outDir;
    QSize size{1440, 900};
    qreal scale = 1;
    bool presentation = false; // the presentation layout (F5): drawing large, text and values beside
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
