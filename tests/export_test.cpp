// `cgstep export`: one PNG of the whole window per step, sorted in step order, not blank.
#include <QDir>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace {

// Runs the export; stderr may hold warnings of what a screenshot cuts off, but no error.
int runExport(const QString& lang, const QString& out, const QStringList& extra = {}, QString* warnings = nullptr)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(CGSTEP_BINARY), QStringList{QStringLiteral("export"), QStringLiteral("L01"),
                                                       QStringLiteral("--lang"), lang, QStringLiteral("--out"), out} +
                                               extra);
    EXPECT_TRUE(p.waitForFinished(120000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    for (const QString& line : err.split(u'\n', Qt::SkipEmptyParts))
        EXPECT_TRUE(line.startsWith(QLatin1String("cgstep: warning: "))) << line.toStdString();
    if (warnings) *warnings = err;
    return p.exitCode();
}

// Distinct colours in a sample of the image: a blank or one-colour PNG has one or two.
int distinctColours(const QImage& img)
{
    QSet<QRgb> seen;
    for (int y = 0; y < img.height(); y += 7)
        for (int x = 0; x < img.width(); x += 7) seen.insert(img.pixel(x, y));
    return static_cast<int>(seen.size());
}

} // namespace

TEST(Export, EveryStepInBothLanguages)
{
    for (const QString& lang : {QStringLiteral("en"), QStringLiteral("th")}) {
        QTemporaryDir dir;
        QString warnings;
        ASSERT_EQ(runExport(lang, dir.path(), {QStringLiteral("--size"), QStringLiteral("1440x900")}, &warnings), 0);
        // At the size the lessons are written for, nothing is cut off.
        EXPECT_EQ(warnings.toStdString(), "");
        const QStringList files = QDir(dir.path()).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
        ASSERT_EQ(files.size(), 16) << lang.toStdString();
        EXPECT_EQ(files.first(), QStringLiteral("L01-01-figure.png"));
        EXPECT_EQ(files[2], QStringLiteral("L01-03-reflect_y.png"));
        EXPECT_EQ(files.last(), QStringLiteral("L01-16-nest_many.png"));
        for (const QString& f : files) {
            const QImage img(dir.filePath(f));
            ASSERT_FALSE(img.isNull()) << f.toStdString();
            EXPECT_EQ(img.size(), QSize(1440, 900));
            EXPECT_GT(distinctColours(img), 20) << f.toStdString();
        }
    }
}

TEST(Export, ScaleTwoDoublesThePixels)
{
    QTemporaryDir dir;
    ASSERT_EQ(runExport(QStringLiteral("en"), dir.path(),
                        {QStringLiteral("--size"), QStringLiteral("800x600"), QStringLiteral("--scale"),
                         QStringLiteral("2")}),
              0);
    const QImage img(dir.filePath(QStringLiteral("L01-05-rotate.png")));
    EXPECT_EQ(img.size(), QSize(1600, 1200));
}

TEST(Export, AWindowTooSmallSaysWhatItCutsOff)
{
    QTemporaryDir dir;
    QString warnings;
    ASSERT_EQ(runExport(QStringLiteral("th"), dir.path(), {QStringLiteral("--size"), QStringLiteral("640x480")}, &warnings), 0);
    EXPECT_TRUE(warnings.contains(QLatin1String("L01 step 1 (figure): "))) << warnings.toStdString();
    EXPECT_TRUE(warnings.contains(QLatin1String("needs a scroll"))) << warnings.toStdString();
}

TEST(Export, AllLessonsInOneFolderSortInLessonAndStepOrder)
{
    QTemporaryDir dir;
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(CGSTEP_BINARY),
            {QStringLiteral("export"), QStringLiteral("all"), QStringLiteral("--lang"), QStringLiteral("th"),
             QStringLiteral("--size"), QStringLiteral("800x600"), QStringLiteral("--out"), dir.path()});
    ASSERT_TRUE(p.waitForFinished(180000));
    ASSERT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    const QStringList files = QDir(dir.path()).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
    // Every lesson's steps, each lesson's first step right after the previous lesson's last.
    EXPECT_GT(files.size(), 40);
    EXPECT_TRUE(files.contains(QStringLiteral("L02-01-window.png")));
    EXPECT_TRUE(files.contains(QStringLiteral("L03-01-picture.png")));
    EXPECT_LT(files.indexOf(QStringLiteral("L01-16-nest_many.png")),
              files.indexOf(QStringLiteral("L02-01-window.png")));
    for (const QString& f : files) EXPECT_GT(distinctColours(QImage(dir.filePath(f))), 20) << f.toStdString();
}

namespace {

// An export refused before it starts: exit code 2, stderr exactly `line`, nothing written.
void expectExportRefused(const QStringList& extra, const QString& line)
{
    QTemporaryDir dir;
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(CGSTEP_BINARY),
            QStringList{QStringLiteral("export"), QStringLiteral("L01"), QStringLiteral("--out"), dir.filePath("out")} +
                extra);
    ASSERT_TRUE(p.waitForFinished(60000));
    EXPECT_EQ(p.exitCode(), 2) << extra.join(u' ').toStdString();
    EXPECT_EQ(p.readAllStandardError().toStdString(), line.toStdString());
    EXPECT_TRUE(p.readAllStandardOutput().isEmpty());
    EXPECT_FALSE(QDir(dir.filePath("out")).exists());
}

} // namespace

// The window from 320x240 to 3840x2160, the scale from 0.5 to 4, the image at most 8192 a side.
TEST(Export, ImageLimits)
{
    const QString sizes = QStringLiteral("(accepted: WIDTHxHEIGHT from 320x240 to 3840x2160)\n");
    expectExportRefused({"--size", "8000x8000", "--scale", "4"}, "cgstep: --size '8000x8000' is out of range " + sizes);
    expectExportRefused({"--size", "3841x2160"}, "cgstep: --size '3841x2160' is out of range " + sizes);
    expectExportRefused({"--size", "1920x2161"}, "cgstep: --size '1920x2161' is out of range " + sizes);
    expectExportRefused({"--size", "319x240"}, "cgstep: --size '319x240' is out of range " + sizes);
    expectExportRefused({"--size", "99999999999x99999999999"},
                        "cgstep: --size '99999999999x99999999999' is out of range " + sizes);
    expectExportRefused({"--size", "big"}, "cgstep: --size 'big' is not WIDTHxHEIGHT in pixels " + sizes);
    expectExportRefused({"--scale", "0.25"}, "cgstep: --scale '0.25' is out of range (accepted: 0.5 to 4)\n");
    expectExportRefused({"--scale", "4.5"}, "cgstep: --scale '4.5' is out of range (accepted: 0.5 to 4)\n");
    expectExportRefused({"--size", "3840x2160", "--scale", "4"},
                        "cgstep: --size 3840x2160 at --scale 4: the image would be 15360×8640 pixels; at most 8192 on "
                        "each side\n");
    expectExportRefused({"--size", "2049x1000", "--scale", "4"},
                        "cgstep: --size 2049x1000 at --scale 4: the image would be 8196×4000 pixels; at most 8192 on "
                        "each side\n");
    expectExportRefused({"--size", "1000x2160", "--scale", "3.8"},
                        "cgstep: --size 1000x2160 at --scale 3.8: the image would be 3800×8208 pixels; at most 8192 on "
                        "each side\n");
}
