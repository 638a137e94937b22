// The Markdown side of a lesson: a file's title and its `## Title {#kind}` sections, with the
// line of each so that a problem names its place; and the filling of {placeholders}.
#pragma once

#include <QHash>
#include <QList>
#include <QString>

#include <functional>
#include <optional>

namespace cgstep {

struct StepText {
    QString title;
    QString body; // Markdown
    int line = 0; // of the `##` heading
};

struct ParsedText {
    QString title; // from the first `# ` line
    int titleLine = 0;
    QList<std::pair<QString, StepText>> sections; // kind → text, in file order
    QList<std::pair<int, QString>> problems;      // line → what is wrong
};

ParsedText parseLessonMarkdown(const QString& text);

// Replaces each {name} that `values` knows; any other brace text stays as typed. A name may
// point into a record: {S1} (a scalar), {T[3,1]} (row 3, column 1 of a matrix), {screen[9]} (a
// point, as "(x, y)"), {screen[9].x}; `lookup` answers those, or nothing.
using Lookup = std::function<std::optional<QString>(const QString& name)>;
QString fillPlaceholders(const QString& text, const QHash<QString, QString>& values, const Lookup& lookup = {});

} // namespace cgstep
