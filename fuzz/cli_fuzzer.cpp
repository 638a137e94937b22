// The command line without a window: the input, split at NUL bytes, is the argument list after
// `cgstep trace` (or `cgstep lessons` when its first part is "lessons"), run by runMain. Run with
// libFuzzer's -close_fd_mask=3: cgstep's stdout and stderr go away, libFuzzer's report stays.
#include "cli/cli.hpp"
#include "fuzz_common.hpp"
#include "session/scene_file.hpp"

#include <QByteArrayList>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cstddef>
#include <cstdint>
#include <unistd.h>
#include <vector>

namespace {

void writeFile(const QString& path, const QByteArray& text)
{
    QFile f(path);
    fuzz::check(f.open(QIODevice::WriteOnly) && f.write(text) == text.size(), "a scene file written");
}

// The working folder of each run: scene files the arguments may name (s2.json, s3.json, bad.json)
// and an empty folder (empty/), so that --scene and --lessons reach their checks with relative names.
QString workingFolder()
{
    static QTemporaryDir dir;
    fuzz::check(dir.isValid() && QDir(dir.path()).mkpath(QStringLiteral("empty")), "a working folder");
    writeFile(dir.filePath(QStringLiteral("s2.json")), cgstep::sceneToJson(fuzz::defaultScene("L02")));
    writeFile(dir.filePath(QStringLiteral("s3.json")), cgstep::sceneToJson(fuzz::defaultScene("L03")));
    writeFile(dir.filePath(QStringLiteral("bad.json")), "{\"window\": [0, 0, 1]}");
    qputenv("XDG_RUNTIME_DIR", dir.path().toLocal8Bit()); // runMain would make one in /tmp
    return dir.path();
}

// Paths stay in the working folder or the built-in lessons: /dev/zero or / would make a run unbounded.
bool safePath(const QByteArray& arg)
{
    if (arg.contains("..")) return false;
    return !arg.contains('/') || arg.startsWith(":/");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    QByteArrayList parts = QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)).split('\0');
    for (const QByteArray& p : parts)
        if (!safePath(p)) return -1; // not added to the corpus
    const QByteArray command = parts.first() == "lessons" || parts.first() == "trace" ? parts.takeFirst() : "trace";
    QByteArrayList args{"cgstep", command};
    args += parts;
    std::vector<char*> argv;
    for (QByteArray& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    // Only during the run: libFuzzer's corpus folders may be relative to where it started.
    static const QByteArray work = workingFolder().toLocal8Bit();
    static const QByteArray home = QDir::currentPath().toLocal8Bit();
    fuzz::check(chdir(work.constData()) == 0, "into the working folder");
    const int code = cgstep::runMain(static_cast<int>(args.size()), argv.data());
    fuzz::check(chdir(home.constData()) == 0, "back from the working folder");
    fuzz::check(code == 0 || code == 2, "exit code 0, or 2 for bad input");
    return 0;
}
