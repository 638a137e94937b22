#include "session/thai_dictionary.hpp"

#include <QDir>
#include <QFile>
#include <QSaveFile>

namespace cgstep {

void useLessonThaiDictionary()
{
    if (!qEnvironmentVariableIsEmpty("LIBTHAI_DICTDIR")) return;
    QFile dict(QStringLiteral(":/thai/thbrk.tri"));
    if (!dict.open(QIODevice::ReadOnly)) return; // libthai's own dictionary then
    const QByteArray data = dict.readAll();
    // One folder per dictionary, so that a newer build never reads an older copy.
    const QString dir = QDir::temp().filePath(QStringLiteral("cgstep-thai-%1").arg(qChecksum(data), 4, 16, QLatin1Char('0')));
    const QString path = QDir(dir).filePath(QStringLiteral("thbrk.tri"));
    if (QFileInfo(path).size() != data.size()) {
        QDir().mkpath(dir);
        QSaveFile out(path);
        if (!out.open(QIODevice::WriteOnly) || out.write(data) != data.size() || !out.commit()) return;
    }
    qputenv("LIBTHAI_DICTDIR", QFile::encodeName(dir));
}

} // namespace cgstep
