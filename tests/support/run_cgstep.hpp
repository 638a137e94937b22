// The `cgstep` binary run as a user runs it, for the command-line tests: its exit code, stdout
// and stderr; and the one shape of a refusal (exit code 2, one line on stderr, nothing on stdout).
#pragma once

#include <QProcess>
#include <QStringList>
#include <gtest/gtest.h>

namespace cgstep::test {

struct Result {
    int code = -1;
    QString out, err;
};

// How to run it: for the window, on the offscreen platform; stdout into a file (/dev/full).
struct How {
    bool offscreen = false;
    QString stdoutFile;
};

inline Result runCgstep(const QStringList& args, const How& how = {})
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY")); // the commands must never need one
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    if (how.offscreen) env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    if (!how.stdoutFile.isEmpty()) p.setStandardOutputFile(how.stdoutFile);
    p.start(QStringLiteral(CGSTEP_BINARY), args);
    EXPECT_TRUE(p.waitForFinished(120000)) << args.join(u' ').toStdString();
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

// Bad input: exit code 2 and exactly one line on stderr that contains every word in `mentions`.
inline void expectRefused(const QStringList& args, const QStringList& mentions)
{
    const Result r = runCgstep(args);
    const std::string what = args.join(u' ').toStdString();
    EXPECT_EQ(r.code, 2) << what;
    EXPECT_EQ(r.err.count(u'\n'), 1) << what << "\n" << r.err.toStdString();
    for (const QString& m : mentions) EXPECT_TRUE(r.err.contains(m)) << what << ": " << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty()) << what;
}

} // namespace cgstep::test
