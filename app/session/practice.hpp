// Self-study on top of the walk: with practice on for a lesson, a step that is an exercise
// hides its answer until the student has given one; a wrong first answer brings the lesson's
// hint and a second try; then the step is revealed as usual. "Another one" draws fresh
// parameters (or, in L02, fresh segments) from a numbered set, so that a teacher can hand out
// the same set. What was tried, and what was right first time, is kept per lesson.
#pragma once

#include "core/program.hpp"
#include "core/scene.hpp"
#include "session/exercise.hpp"

#include <QHash>
#include <QObject>
#include <QString>

#include <optional>

class QSettings;

namespace cgstep {

struct Lesson;
class LessonSession;

class Practice : public QObject {
    Q_OBJECT
public:
    // settings may be null: nothing is then remembered (tests).
    Practice(LessonSession* session, QSettings* settings, QObject* parent = nullptr);

    bool enabled() const; // for the lesson on screen
    void setEnabled(bool on);

    enum class State { None, Asking, Hinted, Revealed };
    // The exercise of the step on screen when practice is on and the step's records hold its answer.
    const Exercise* exercise() const;
    std::optional<ExpectedAnswer> expected() const;
    State state() const;
    bool concealed() const { return state() == State::Asking || state() == State::Hinted; }
    // The step on screen without what gives the answer away (valid until the next change).
    const cg::Step* shownStep();
    // The question, and after a wrong try the hint, with the step's placeholders filled.
    QString questionMarkdown() const;
    // The step's title while it asks: the exercise's own when the step's would tell the answer.
    QString title() const;
    // Checks an answer and moves the state on: Right reveals; Wrong hints the first time and
    // reveals the second; Unreadable changes nothing.
    AnswerCheck answer(const QString& given);
    int tries() const;
    bool rightFirstTime() const;
    QString lastAnswer() const;

    // The set "another one" draws from, and how many draws were made in it.
    quint32 set() const { return set_; }
    void setSet(quint32 set);
    int draw() const { return draw_; }
    // The next draw of the set: fresh parameters and segments, then the first exercise step.
    void anotherOne();
    // Draw `k` of `set`: each parameter the lesson names in "practice" uniform in its range, on
    // the parameter's own increments; the rest as in `base`.
    static cg::Params drawParams(const Lesson& lesson, const cg::Params& base, quint32 set, int k);
    // Draw `k` of `set`: `count` segments with whole-number ends around the window of `like`.
    static cg::ClipScene drawSegments(const cg::ClipScene& like, int count, quint32 set, int k);

    struct Progress {
        int tried = 0, rightFirst = 0;
    };
    Progress progress(const QString& lessonId) const;

signals:
    void changed();                          // the exercise on screen changed state
    void progressChanged(const QString& lessonId);

private:
    struct Attempt {
        int tries = 0;
        bool revealed = false, rightFirst = false;
        QString last;
    };
    QString key() const;
    void count(bool rightFirst);

    LessonSession* session_;
    QSettings* settings_;
    QHash<QString, bool> enabled_;           // lesson id → practice on
    QHash<QString, Attempt> attempts_;       // lesson/step id → the attempt at its exercise
    QHash<QString, Progress> progress_;      // lesson id → counts (when there are no settings)
    std::optional<cg::Step> shown_;
    quint32 set_ = 1;
    int draw_ = 0;
};

} // namespace cgstep
