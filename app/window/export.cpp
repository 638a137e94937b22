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

QStringList exportLessonSteps(MainWindow& window, const Lesson& lesson, const ExportOptions& options, QString* error,
                              QStringList* warnings)
{
    QStringList written;
    if (!QDir().mkpath(options.outDir)) {
        *error = QCoreApplication::translate("Export", "cannot create the folder %1").arg(options.outDir);
        return written;
    }
    LessonSession* s = window.session();
    const Lesson* before = s->lesson();
    const int beforeStep = s->stepIndex();
    const QString beforeLang = Language::instance().current();
    const QSize beforeSize = window.size();

    const bool beforeLayout = window.presentation();
    Language::instance().set(options.lang);
    window.resize(options.size);
    window.setPresentation(options.presentation);
    if (s->lesson() != &lesson) window.openLesson(lesson.id);
    for (int i = 0; i < s->stepCount(); ++i) {
        s->setStepIndex(i);
        // LanguageChange and layout requests are posted events, and a layout may ask for another.
        for (int pass = 0; pass < 3; ++pass) QCoreApplication::processEvents();
        const QImage img = window.grabImage(options.scale);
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

    Language::instance().set(beforeLang);
    window.setPresentation(beforeLayout);
    window.resize(beforeSize);
    if (before && before != &lesson) window.openLesson(before->id);
    s->setStepIndex(beforeStep);
    return written;
}

} // namespace cgstep
