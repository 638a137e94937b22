// A scene of the user's own, from a JSON file (--scene FILE, File → Open scene…):
//   L02: {"window": [xmin, ymin, xmax, ymax], "segments": [[x1, y1, x2, y2], ...]}
//   L03: {"zooms": [[xmin, ymin, xmax, ymax], ...]}
// A bad file is refused with one message naming the file, the line and the field.
#pragma once

#include "core/scene.hpp"

#include <QByteArray>
#include <QString>

#include <optional>

namespace cgstep {

// Reads `text` as a scene of the same kind as `like` (the lesson's default scene); `file`
// names it in the message. Returns nothing, with *error set, when the scene is refused.
std::optional<cg::Scene> parseScene(const QByteArray& text, const cg::Scene& like, const QString& file, QString* error);
std::optional<cg::Scene> readSceneFile(const QString& path, const cg::Scene& like, QString* error);

// The scene as a file would hold it (what File → Save scene… writes).
QByteArray sceneToJson(const cg::Scene& scene);

} // namespace cgstep
