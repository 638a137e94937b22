#include "window/export.hpp"

#include "session/language.hpp"
#include "session/lesson_session.hpp"
#include "window/main_window.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QImage>
#include <QRegularExpression>

namespace cgstep {

QString exportFileName(const QString& lessonId, int index, int count, const QString& stepId)
{
    const int digits = count >= 100 ? 3 : 2;
    QString safe = stepId;
    safe.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_\\-]+")), QStringLiteral("_"));
    return QStringLiteral("%1-%2-%3.png").arg(lessonId).arg(index + 1, digits, 10, QLatin1Char('0')).arg(safe);
}

WindowForExport::WindowForExport(MainWindow& window, const Lesson& lesson, const ExportOptions& options)
    : window_(window), lesson_(lesson), options_(options), before_(window.session()->lesson()),
      beforeStep_(window.session()->stepIndex()), beforeLang_(Language::instance().current()),
      beforeSize_(window.size()), beforeLayout_(window.presentation())
{
    Language::instance().set(options.lang);
    window.resize(options.size);
    window.setPresentation(options.presentation);
    if (window.session()->lesson() != &lesson) window.openLesson(lesson.id);
}

WindowForExport::~WindowForExport()
{
    Language::instance().set(beforeLang_);
    window_.setPresentation(beforeLayout_);
    window_.resize(beforeSize_);
    if (before_ && before_ != &lesson_) window_.openLesson(before_->id);
    window_.session()->setStepIndex(beforeStep_);
}

void WindowForExport::showStep(int index)
{
    window_.session()->setStepIndex(index);
    // LanguageChange and layout requests are posted events, and a layout may ask for another.
    for (int pass = 0; pass < 3; ++pass) QCoreApplication::processEvents();
}

QImage WindowForExport::grabStep(int index)
{
    showStep(index);
    return window_.grabImage(options_.scale);
}

QImage WindowForExport::grabCurrent()
{
    showStep(window_.session()->stepIndex());
    return window_.grabImage(options_.scale);
}

QStringList exportLessonSteps(MainWindow& window, const Lesson& lesson, const ExportOptions& options, QString* error,
                              QStringList* warnings)
{
    QStringList written;
    if (!QDir().mkpath(options.outDir)) {
        *error = QCoreApplication::translate("Export", "cannot create the folder %1").arg(options.outDir);
        return written;
    }
    WindowForExport dressed(window, lesson, options);
    LessonSession* s = window.session();
    for (int i = 0; i < s->stepCount(); ++i) {
        if (options.onlyStep >= 0 && i != options.onlyStep) continue;
        const QImage img = dressed.grabStep(i);
        if (warnings)
            for (const QString& w : window.layoutProblems())
                *warnings << QStringLiteral("%1 step %2 (%3): %4").arg(lesson.id).arg(i + 1).arg(QString::fromStdString(s->step()->id), w);
        const QString file =
            QDir(options.outDir)
                .filePath(exportFileName(lesson.id, i, s->stepCount(), QString::fromStdString(s->step()->id)));
        if (!img.save(file, "PNG")) {
            *error = QCoreApplication::translate("Export", "cannot write %1").arg(file);
            break;
        }
        written << file;
    }
    return written;
}

} // namespace cgstep
