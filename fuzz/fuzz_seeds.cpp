// Writes the seed corpora of the fuzz targets into DIR/scene, DIR/lesson and DIR/cli: the
// built-in scenes and lessons in the form each target reads, and a few command lines.
#include "fuzz_common.hpp"
#include "session/scene_file.hpp"

#include <QByteArrayList>
#include <QDir>
#include <QFile>

namespace {

void write(const QString& path, const QByteArray& data)
{
    QFile f(path);
    fuzz::check(f.open(QIODevice::WriteOnly) && f.write(data) == data.size(), qPrintable(path));
}

// A literal with NUL bytes in it, whole.
template <qsizetype N>
QByteArray bytes(const char (&s)[N])
{
    return QByteArray(s, N - 1);
}

QByteArray read(const QString& path)
{
    QFile f(path);
    fuzz::check(f.open(QIODevice::ReadOnly), qPrintable(path));
    return f.readAll();
}

} // namespace

int main(int argc, char** argv)
{
    fuzz::check(argc == 2, "usage: fuzz_seeds DIR");
    const QDir out(QString::fromLocal8Bit(argv[1]));
    for (const char* sub : {"scene", "lesson", "cli"}) fuzz::check(out.mkpath(QString::fromLatin1(sub)), sub);

    for (const char* lesson : {"L02", "L03"})
        write(out.filePath(QStringLiteral("scene/%1-default.json").arg(QLatin1String(lesson))),
              cgstep::sceneToJson(fuzz::defaultScene(lesson)));

    // lesson.json, en.md and th.md of each built-in lesson, separated by NUL bytes.
    const QDir lessons(QStringLiteral(":/lessons"));
    for (const QString& name : lessons.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QDir l(lessons.filePath(name));
        const QByteArrayList parts = {read(l.filePath(QStringLiteral("lesson.json"))),
                                      read(l.filePath(QStringLiteral("en.md"))),
                                      read(l.filePath(QStringLiteral("th.md")))};
        write(out.filePath(QStringLiteral("lesson/%1").arg(name)), parts.join('\0'));
    }

    // Arguments after `cgstep`, NUL-separated; s2.json and s3.json are cli_fuzzer's default scenes.
    const QByteArrayList commands = {
        bytes("lessons"),
        bytes("lessons\0--lang\0th"),
        bytes("lessons\0--lessons\0empty"),
        bytes("trace\0L01\0--set\0theta=90\0--json"),
        bytes("trace\0L01\0--step\0fixed_point"),
        bytes("trace\0L02\0--scene\0s2.json\0--json"),
        bytes("trace\0L02\0--scene\0bad.json"),
        bytes("trace\0L03\0--scene\0s3.json\0--set\0display=hercules"),
        bytes("trace\0L03\0--set\0xwmax=4.5\0--set\0xvmin=100\0--step\0zoom1"),
        bytes("trace\0L04\0--json"),
        bytes("trace\0L05\0--step\0002"),
        bytes("trace\0L06\0--set\0theta=35\0--set\0phi=65\0--set\0D=20\0--set\0d=6\0--json"),
        bytes("trace\0L07\0--lessons\0:/lessons"),
        bytes("trace\0L01\0--set\0nope=1"),
    };
    int i = 0;
    for (const QByteArray& c : commands)
        write(out.filePath(QStringLiteral("cli/%1").arg(++i, 2, 10, QLatin1Char('0'))), c);
    return 0;
}
