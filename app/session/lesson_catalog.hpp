// The lessons found under a folder (the built-in :/lessons, or --lessons DIR): each one's
// engine program, its words in every language and the parameters each step shows. A broken
// lesson is left out with problems that name file and line, and remembered as refused (so that
// asking for it can say why); the others still load.
#pragma once

#include "core/program.hpp"
#include "session/lesson_text.hpp"

#include <QHash>
#include <QList>
#include <QString>
#include <QStringList>

#include <vector>

#include "session/exercise.hpp"

namespace cgstep {

struct Lesson {
    QString id;
    QString folder; // where it was read from, for messages
    const cg::LessonProgram* program = nullptr;
    QHash<QString, QString> thesis;                 // language → the thesis sections it covers
    QStringList latin; // words a Thai screen may show in Latin letters: symbols, units, names
    QHash<QString, QString> titles;                 // language → lesson title
    QHash<QString, QHash<QString, StepText>> steps; // language → kind → text
    QHash<QString, QStringList> stepParams;         // kind → parameters shown
    QHash<QString, QHash<QString, QString>> labels; // key → language → words
    QHash<QString, Exercise> exercises;             // step kind → its exercise (practice)
    QHash<QString, QList<double>> practiceRanges;   // parameter → [from, to] that "another one" draws in
    int practiceSegments = 0;                       // L02: segments "another one" draws afresh

    QString title(const QString& lang) const { return titles.value(lang, id); }
    StepText stepText(const QString& kind, const QString& lang) const;
    // The words for a record's name on a step of `kind`: KIND/NAME, then NAME, then the name itself.
    QString label(const QString& kind, const QString& name, const QString& lang) const;
    bool hasLabel(const QString& kind, const QString& name) const;
};

struct LessonProblem {
    QString file;
    int line = 0;
    QString message;
    QString text() const; // "file:line: message"
};

// A lesson folder that was left out: the id its lesson.json gives (empty when none could be
// read), the folder, and its first problem of `problemCount`.
struct RefusedLesson {
    QString id;
    QString folder;
    LessonProblem problem;
    int problemCount = 0;
};

struct LessonCatalog {
    std::vector<Lesson> lessons; // in lesson-id order
    QList<LessonProblem> problems;
    std::vector<RefusedLesson> refused; // in folder-name order
    const Lesson* find(const QString& id) const;
    // The refused lesson with this id; for one whose id could not be read, the folder named
    // ID or ID-something ("L01-transforms-2d").
    const RefusedLesson* findRefused(const QString& id) const;
    QStringList ids() const;
};

// Reads every folder of `root`; a folder without a lesson.json is a problem.
LessonCatalog loadLessonCatalog(const QString& root = QStringLiteral(":/lessons"));

} // namespace cgstep
