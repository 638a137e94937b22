// `cgstep handout`: a PDF of a title page and a page per step, read back by poppler's pdfinfo
// and pdftotext (the Thai comes back with its tone marks); the ToUnicode repair on bytes.
#include "run_cgstep.hpp"

#include "window/handout.hpp"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace cgstep {
namespace {

using test::expectRefused;
using test::Result;
using test::runCgstep;

// A poppler tool's stdout, or empty when it is not installed (the test is then skipped).
QString poppler(const QString& tool, const QStringList& args)
{
    QProcess p;
    p.start(tool, args);
    if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

bool havePoppler()
{
    return !QStandardPaths::findExecutable(QStringLiteral("pdfinfo")).isEmpty() &&
           !QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty();
}

int pageCount(const QString& pdf)
{
    const auto m = QRegularExpression(QStringLiteral("^Pages:\\s+(\\d+)$"), QRegularExpression::MultilineOption)
                       .match(poppler(QStringLiteral("pdfinfo"), {pdf}));
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

// The `## Title {#kind}` of `kind` in a lesson file, as its author wrote it.
QString titleIn(const QString& file, const QString& kind)
{
    QFile f(file);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << file.toStdString();
    const auto m = QRegularExpression(QStringLiteral("^## (.+) \\{#%1\\}$").arg(kind), QRegularExpression::MultilineOption)
                       .match(QString::fromUtf8(f.readAll()));
    EXPECT_TRUE(m.hasMatch()) << kind.toStdString();
    return m.captured(1);
}

QString lessonFile(const QString& lang)
{
    const QDir lessons(QStringLiteral(CGSTEP_SOURCE_DIR "/lessons"));
    const QStringList l01 = lessons.entryList({QStringLiteral("L01-*")}, QDir::Dirs);
    EXPECT_EQ(l01.size(), 1);
    return lessons.filePath(l01.value(0) + QStringLiteral("/") + lang + QStringLiteral(".md"));
}

} // namespace

TEST(Handout, ThaiPdfHasATitlePageAndAPagePerStepAndGivesTheThaiBack)
{
    if (!havePoppler()) GTEST_SKIP() << "poppler-utils (pdfinfo, pdftotext) are not installed";
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("L01-th.pdf"));
    const Result r = runCgstep({"handout", "L01", "--lang", "th", "--out", pdf});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    EXPECT_EQ(r.out.toStdString(), "L01: 17 pages in " + pdf.toStdString() + "\n");
    EXPECT_EQ(pageCount(pdf), 16 + 1); // L01's 16 steps and the title page
    const QString info = poppler(QStringLiteral("pdfinfo"), {pdf});
    EXPECT_TRUE(info.contains(QStringLiteral("Page size:       842 x 595 pts (A4)"))) << info.toStdString(); // landscape

    const QString raw = poppler(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    // A tone mark over a vowel below (อยู่) comes back before the vowel: the same text in
    // Unicode's canonical order, so it is compared in that form (NFC).
    const QString text = raw.normalized(QString::NormalizationForm_C);
    // The lesson's title (the file's first line) and step titles with tone marks, as th.md writes them.
    QFile th(lessonFile(QStringLiteral("th")));
    ASSERT_TRUE(th.open(QIODevice::ReadOnly));
    const QString lessonTitle = QString::fromUtf8(th.readLine()).remove(QStringLiteral("# ")).trimmed();
    EXPECT_EQ(lessonTitle, QStringLiteral("การแปลงรูปใน 2 มิติ"));
    EXPECT_TRUE(text.contains(QStringLiteral("L01 · ") + lessonTitle)) << text.left(400).toStdString();
    for (const QString& kind : {QStringLiteral("reflect_y"), QStringLiteral("fixed_point")}) {
        const QString title = titleIn(th.fileName(), kind);
        EXPECT_TRUE(title.contains(QChar(0x0E49)) || title.contains(QChar(0x0E48))) << title.toStdString();
        EXPECT_TRUE(text.contains(title)) << title.toStdString();
    }
    EXPECT_TRUE(raw.contains(QStringLiteral("การสะท้อนกับแกน y"))); // ◌้ on ท, byte for byte
    EXPECT_TRUE(text.contains(QStringLiteral("จุดไหนอยู่กับที่")));    // ◌่ over ◌ู of ย and over ◌ี of ท
    // No tone mark is left in the Private Use Area.
    for (QChar c : text) EXPECT_FALSE(c.unicode() >= 0xF700 && c.unicode() <= 0xF71A) << std::hex << int(c.unicode());
    // The title page's own words are Thai on a Thai handout.
    EXPECT_TRUE(text.contains(QStringLiteral("หน้า 17"))) << text.right(300).toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("The thesis"))) << text.left(600).toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("page 1"))) << text.left(600).toStdString();
}

TEST(Handout, EnglishPdfOfOneLesson)
{
    if (!havePoppler()) GTEST_SKIP() << "poppler-utils (pdfinfo, pdftotext) are not installed";
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("L02.pdf"));
    const Result r = runCgstep({"handout", "L02", "--lang", "en", "--size", "1440x900", "--out", pdf});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const int count = pageCount(pdf);
    EXPECT_GT(count, 2);
    EXPECT_TRUE(r.out.endsWith(QStringLiteral(" pages in ") + pdf + QStringLiteral("\n"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.startsWith(QStringLiteral("L02: %1 pages").arg(count))) << r.out.toStdString();
    const QString info = poppler(QStringLiteral("pdfinfo"), {pdf});
    EXPECT_TRUE(info.contains(QRegularExpression(QStringLiteral("Title:\\s+L02 · \\S")))) << info.toStdString();
    const QString text = poppler(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    EXPECT_TRUE(text.contains(QStringLiteral("The thesis: §"))) << text.left(400).toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("page %1").arg(count)));
}

TEST(Handout, Refusals)
{
    QTemporaryDir dir;
    const QString txt = dir.filePath(QStringLiteral("x.txt"));
    expectRefused({"handout", "L01", "--out", txt}, {"--out", "is not a PDF file's name", "FILE.pdf"});
    EXPECT_FALSE(QFile::exists(txt));
    expectRefused({"handout", "L01"}, {"handout needs --out FILE.pdf"});
    expectRefused({"handout", "--out", dir.filePath("x.pdf")}, {"handout needs a lesson id or 'all'"});
    expectRefused({"handout", "L01", "L02", "--out", dir.filePath("x.pdf")}, {"one lesson or 'all'", "L02"});
    expectRefused({"handout", "L99", "--out", dir.filePath("x.pdf")}, {"L99"});
    expectRefused({"handout", "all", "--set", "theta=3", "--out", dir.filePath("x.pdf")}, {"one lesson, not 'all'"});
    EXPECT_FALSE(QFile::exists(dir.filePath("x.pdf")));
}

TEST(Handout, ThaiMarksComeBackFromThePrivateUseArea)
{
    // A ToUnicode map as Qt writes one: glyph → character, lowered and shifted marks in U+F7xx.
    const QByteArray map = "/CIDInit /ProcSet findresource begin\n12 dict begin\nbegincmap\n"
                           "3 beginbfchar\n<0012> <F70B>\n<0013> <F705>\n<0014> <F71A>\nendbfchar\n"
                           "1 beginbfrange\n<0020> <0021> [<0E01> <F700>]\nendbfrange\nendcmap\n";
    const QByteArray fixed = restoreThaiMarks(map);
    EXPECT_EQ(fixed.size(), map.size()); // offsets in the file stay right
    EXPECT_TRUE(fixed.contains("<0012> <0E49>")) << fixed.toStdString(); // ◌้
    EXPECT_TRUE(fixed.contains("<0013> <0E48>")) << fixed.toStdString(); // ◌่
    EXPECT_TRUE(fixed.contains("<0014> <0E3A>")) << fixed.toStdString(); // ◌ฺ
    EXPECT_TRUE(fixed.contains("[<0E01> <0E10>]")) << fixed.toStdString(); // ฐ without its tail
    EXPECT_FALSE(fixed.contains("<F7"));
    // Outside a map, and past the Thai block of the Private Use Area, nothing changes.
    const QByteArray content = "BT <F70B> Tj ET\nbegincmap\n<0001> <F71B>\n<0002> <F6FF>\nendcmap\n<F70B>";
    EXPECT_EQ(restoreThaiMarks(content), content);
}

} // namespace cgstep
