// The lesson reader, through loadLessonCatalog: the input is one lesson folder's lesson.json,
// en.md and th.md, separated by NUL bytes (a file the input does not reach is absent).
#include "fuzz_common.hpp"
#include "session/language.hpp"
#include "session/lesson_catalog.hpp"
#include "session/lesson_text.hpp"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cstddef>
#include <cstdint>

namespace {

const QString kFiles[] = {QStringLiteral("lesson.json"), QStringLiteral("en.md"), QStringLiteral("th.md")};

// In memory when the machine has /dev/shm: a run writes three files.
QString makeRoot()
{
    static QTemporaryDir dir(QDir("/dev/shm").exists()
                                 ? QStringLiteral("/dev/shm/cgstep-lesson-fuzz-XXXXXX")
                                 : QDir::tempPath() + QStringLiteral("/cgstep-lesson-fuzz-XXXXXX"));
    fuzz::check(dir.isValid() && QDir(dir.path()).mkpath(QStringLiteral("L99")), "a temporary lesson folder");
    return dir.path();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static const QString root = makeRoot();
    const QDir folder(root + QStringLiteral("/L99"));
    const QByteArray input(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const QList<QByteArray> parts = input.split('\0');
    for (int i = 0; i < 3; ++i) {
        const QString path = folder.filePath(kFiles[i]);
        QFile::remove(path);
        if (i >= parts.size()) continue;
        QFile f(path);
        fuzz::check(f.open(QIODevice::WriteOnly) && f.write(parts[i]) == parts[i].size(), "a lesson file written");
    }

    const cgstep::LessonCatalog catalog = cgstep::loadLessonCatalog(root);
    for (const cgstep::LessonProblem& p : catalog.problems)
        fuzz::check(!p.file.isEmpty() && !p.message.isEmpty() && p.line >= 0, "a problem names file and message");
    fuzz::check(!catalog.lessons.empty() || !catalog.problems.isEmpty(), "a lesson or a problem");
    for (const cgstep::Lesson& l : catalog.lessons) {
        fuzz::check(l.program != nullptr, "a loaded lesson has its program");
        // What the window asks of a loaded lesson: titles, step texts filled in, labels.
        for (const std::string& k : l.program->stepKinds()) {
            const QString kind = QString::fromStdString(k);
            for (const QString& lang : cgstep::Language::codes()) {
                (void)l.title(lang);
                const cgstep::StepText t = l.stepText(kind, lang);
                fuzz::check(!t.body.isEmpty(), "a loaded lesson has every step's text");
                (void)cgstep::fillPlaceholders(t.body, {{QStringLiteral("theta"), QStringLiteral("90")}},
                                               [](const QString& name) -> std::optional<QString> {
                                                   if (name.contains(u'[')) return QStringLiteral("(1, 2)");
                                                   return std::nullopt;
                                               });
                for (auto it = l.labels.begin(); it != l.labels.end(); ++it) (void)l.label(kind, it.key(), lang);
            }
        }
    }
    return 0;
}
