// Where a value sits in a JSON text. QJsonDocument keeps no positions, so a problem found after
// parsing is placed by walking the text again along the value's path.
#pragma once

#include <QByteArray>
#include <QList>
#include <QString>

#include <variant>

namespace cgstep {

using JsonPath = QList<std::variant<QString, int>>; // object keys and array indices

// The offset of the value at `path` (for an object member, of its key), or −1.
qsizetype jsonOffset(const QByteArray& text, const JsonPath& path);
// The line (from 1) of `path`'s value; of the deepest part of the path that exists if not all does.
int jsonLine(const QByteArray& text, const JsonPath& path);
// The line (from 1) of a byte offset.
int lineAtOffset(const QByteArray& text, qsizetype offset);
// "segments[2][1]", "steps.scale.params".
QString jsonPathText(const JsonPath& path);

} // namespace cgstep
