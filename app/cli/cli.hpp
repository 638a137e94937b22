// The `cgstep` binary's entry: the window, or with a command word the same engine with no
// window (lessons, trace, export). Bad input: one line on stderr naming it, exit code 2.
#pragma once

#include "core/program.hpp"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QApplication;

namespace cgstep {

int runMain(int argc, char** argv);

struct LessonCatalog;
struct Lesson;

// Parses "NAME=VALUE" settings against a lesson's parameters, over `under` (a scene's own view)
// and the defaults. Returns the parameters, or nothing with *error set to one line naming the
// bad one and what is accepted.
std::optional<cg::Params> parseSettings(const Lesson& lesson, const QStringList& settings, QString* error,
                                        const cg::Params& under = {});

// The lesson with this id, or nothing with *error set: the lesson's first problem when it was
// refused, else the ids there are. `root` is the folder the catalog was read from.
const Lesson* findLessonOrExplain(const LessonCatalog& catalog, const QString& id, const QString& root, QString* error);

struct Options;

// The lessons a command walks: the one of id `which`, or with "all" every lesson, which needs
// every lesson folder to load (else *error names the first refused, after `command`).
std::optional<std::vector<const Lesson*>> chosenLessons(const LessonCatalog& catalog, const Options& o,
                                                        const QString& which, const QString& command, QString* error);

// The fonts of every window cgstep draws (the window, export, bench --ui): Latin, then Thai.
void setUpApplicationLook(QApplication& app);

} // namespace cgstep
