// The Markdown side of a lesson: titles, step sections and their lines, placeholders.
#include "session/lesson_text.hpp"

#include <QFile>
#include <QTextBoundaryFinder>
#include <gtest/gtest.h>

namespace cgstep {

TEST(LessonText, SectionsWithTheirLines)
{
    const ParsedText p = parseLessonMarkdown(QStringLiteral(
        "# Title\n\nintro\n\n## First step {#one}\nbody one\n\n## Second {#two}\n\nbody two\n### sub\nmore\n"));
    EXPECT_EQ(p.title, QStringLiteral("Title"));
    EXPECT_TRUE(p.problems.isEmpty());
    ASSERT_EQ(p.sections.size(), 2);
    EXPECT_EQ(p.sections[0].first, QStringLiteral("one"));
    EXPECT_EQ(p.sections[0].second.title, QStringLiteral("First step"));
    EXPECT_EQ(p.sections[0].second.line, 5);
    EXPECT_EQ(p.sections[0].second.body, QStringLiteral("body one"));
    EXPECT_EQ(p.sections[1].second.line, 8);
    EXPECT_EQ(p.sections[1].second.body, QStringLiteral("body two\n### sub\nmore"));
}

TEST(LessonText, HeadingWithoutKindIsAProblemAtItsLine)
{
    const ParsedText p = parseLessonMarkdown(QStringLiteral("# T\n## Fine {#a}\nx\n## Not fine\ny\n"));
    ASSERT_EQ(p.problems.size(), 1);
    EXPECT_EQ(p.problems[0].first, 4);
}

TEST(LessonText, MissingTitle)
{
    const ParsedText p = parseLessonMarkdown(QStringLiteral("## Fine {#a}\nx\n"));
    ASSERT_EQ(p.problems.size(), 1);
    EXPECT_EQ(p.problems[0].first, 1);
}

TEST(LessonText, PlaceholdersFilledOnlyWhenKnown)
{
    const QHash<QString, QString> v{{QStringLiteral("theta"), QStringLiteral("30")},
                                    {QStringLiteral("L"), QStringLiteral("\u22123")}};
    EXPECT_EQ(fillPlaceholders(QStringLiteral("θ = {theta}°, L = {L}, {unknown}, {#kind}"), v),
              QStringLiteral("θ = 30°, L = \u22123, {unknown}, {#kind}"));
}

} // namespace cgstep

// No visible UI string is left untranslated in Thai: every entry of the catalogue is finished.
#include <QFile>
#include <QXmlStreamReader>

TEST(Translations, ThaiCatalogueIsComplete)
{
    QFile f(QStringLiteral(CGSTEP_SOURCE_DIR "/translations/cgstep_th.ts"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&f);
    int messages = 0;
    QString source;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement) continue;
        if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
            ++messages;
        } else if (xml.name() == QLatin1String("translation")) {
            const QString type = xml.attributes().value(QLatin1String("type")).toString();
            EXPECT_NE(type, QStringLiteral("unfinished")) << source.toStdString();
            EXPECT_NE(type, QStringLiteral("vanished")) << source.toStdString();
            const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            EXPECT_FALSE(text.trimmed().isEmpty()) << source.toStdString();
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString() << " at line " << xml.lineNumber();
    EXPECT_GT(messages, 40);
}

namespace cgstep {

// Every word of lessons/thai-words.txt is one unit for Qt's line breaking (libthai with the
// build's dictionary): a line may end before it or after it, never inside it.
TEST(ThaiLineBreaking, TheLessonsWordsAreNeverBrokenInside)
{
    QFile f(QStringLiteral(CGSTEP_SOURCE_DIR "/lessons/thai-words.txt"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    int words = 0;
    for (const QString& line : QString::fromUtf8(f.readAll()).split(u'\n')) {
        const QString w = line.trimmed();
        if (w.isEmpty() || w.startsWith(u'#') || w.startsWith(u'-')) continue; // "-word": taken out
        ++words;
        // Between spaces, so that no neighbour joins it ("ดูเหมือน" would take part of "เหมือนกัน").
        const QString text = QStringLiteral("ดู ") + w + QStringLiteral(" แล้ว");
        QTextBoundaryFinder b(QTextBoundaryFinder::Line, text);
        const qsizetype from = 3, to = 3 + w.size();
        for (qsizetype at = b.toNextBoundary(); at != -1; at = b.toNextBoundary())
            EXPECT_FALSE(at > from && at < to) << w.toStdString() << " may break after " << w.left(at - from).toStdString();
    }
    EXPECT_GT(words, 0);
}

} // namespace cgstep

namespace cgstep {

TEST(LessonText, PlaceholdersIntoRecordsAskTheLookup)
{
    const QHash<QString, QString> params = {{QStringLiteral("theta"), QStringLiteral("30")}};
    const Lookup lookup = [](const QString& n) -> std::optional<QString> {
        if (n == QLatin1String("T[3,1]")) return QStringLiteral("−1.4019");
        if (n == QLatin1String("screen[9].x")) return QStringLiteral("0.25");
        return std::nullopt;
    };
    EXPECT_EQ(fillPlaceholders(QStringLiteral("θ = {theta}, T31 = {T[3,1]}, x = {screen[9].x}, {nothing[2]}"), params, lookup),
              QStringLiteral("θ = 30, T31 = −1.4019, x = 0.25, {nothing[2]}"));
}

} // namespace cgstep
