#include "session/lesson_text.hpp"

#include "session/loader_text.hpp"

#include <QCoreApplication>
#include <QRegularExpression>

namespace cgstep {

ParsedText parseLessonMarkdown(const QString& text)
{
    static const QRegularExpression stepHeading(QStringLiteral(R"(^##\s+(.*?)\s*\{#([A-Za-z0-9_\-]+)\}\s*$)"));
    ParsedText out;
    const QStringList lines = text.split(u'\n');
    StepText* open = nullptr;
    QStringList body;
    auto close = [&] {
        if (open) open->body = body.join(u'\n').trimmed();
        body.clear();
    };
    for (int i = 0; i < lines.size(); ++i) {
        QString line = lines[i];
        if (line.endsWith(u'\r')) line.chop(1);
        const int lineNo = i + 1;
        if (line.startsWith(QLatin1String("# ")) && out.titleLine == 0 && !open) {
            out.title = line.mid(2).trimmed();
            out.titleLine = lineNo;
            continue;
        }
        if (line.startsWith(QLatin1String("## "))) {
            const auto m = stepHeading.match(line);
            if (!m.hasMatch()) {
                out.problems.append(
                    {lineNo, LoaderText::tr("a step heading must end with its kind, as in \"## Title {#kind}\"")});
                continue;
            }
            close();
            out.sections.append({m.captured(2), StepText{m.captured(1), {}, lineNo}});
            open = &out.sections.last().second;
            continue;
        }
        if (open) body.append(line);
    }
    close();
    if (out.titleLine == 0)
        out.problems.append({1, LoaderText::tr("the first line must be the lesson's title, \"# Title\"")});
    return out;
}

QString fillPlaceholders(const QString& text, const QHash<QString, QString>& values, const Lookup& lookup)
{
    static const QRegularExpression placeholder(
        QStringLiteral(R"(\{([A-Za-z_][A-Za-z0-9_\x{00b7}\x{2032}]*(?:\[[0-9]+(?:,[0-9]+)?\])?(?:\.[xyz])?)\})"));
    QString out;
    qsizetype last = 0;
    auto it = placeholder.globalMatch(text);
    while (it.hasNext()) {
        const auto m = it.next();
        std::optional<QString> value;
        if (const auto found = values.constFind(m.captured(1)); found != values.constEnd()) value = *found;
        else if (lookup) value = lookup(m.captured(1));
        if (!value) continue;
        out += QStringView(text).mid(last, m.capturedStart() - last);
        out += *value;
        last = m.capturedEnd();
    }
    out += QStringView(text).mid(last);
    return out;
}

} // namespace cgstep
