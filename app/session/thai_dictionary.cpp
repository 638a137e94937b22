#include "session/thai_dictionary.hpp"

#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <QStandardPaths>

namespace cgstep {

void useLessonThaiDictionary()
{
    if (!qEnvironmentVariableIsEmpty("LIBTHAI_DICTDIR")) return;
    QFile dict(QStringLiteral(":/thai/thbrk.tri"));
    if (!dict.open(QIODevice::ReadOnly)) return; // libthai's own dictionary then
    const QByteArray data = dict.readAll();
    // In the user's own cache (not a shared /tmp that another user could fill first), one folder
    // per dictionary, so that a newer build never reads an older copy; written when it differs.
    const QString cache = QStandardPaths::writableLocation(QStandardPaths::GenericCacheLocation);
    const QString base = cache.isEmpty() ? QDir::tempPath() : cache;
    const QString dir = QDir(base).filePath(QStringLiteral("cgstep/thai-%1").arg(qChecksum(data), 4, 16, QLatin1Char('0')));
    const QString path = QDir(dir).filePath(QStringLiteral("thbrk.tri"));
    QFile existing(path);
    if (!existing.open(QIODevice::ReadOnly) || existing.readAll() != data) {
        QDir().mkpath(dir);
        QSaveFile out(path);
        if (!out.open(QIODevice::WriteOnly) || out.write(data) != data.size() || !out.commit()) return;
    }
    qputenv("LIBTHAI_DICTDIR", QFile::encodeName(dir));
}

} // namespace cgstep
