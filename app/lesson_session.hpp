// The lesson being walked: which lesson, its parameter values, the steps its program
// produced for them, and which step is on screen. Views read it and follow its signals.
#pragma once

#include "lesson_catalog.hpp"

#include <QObject>

namespace cgstep {

class LessonSession : public QObject {
    Q_OBJECT
public:
    explicit LessonSession(QObject* parent = nullptr) : QObject(parent) {}

    // Opens a lesson at its first step with the parameters last used with it (or its defaults).
    void setLesson(const Lesson* lesson);
    const Lesson* lesson() const { return lesson_; }

    const cg::Params& params() const { return params_; }
    double param(const QString& name) const;
    // Reruns the program; the step on screen stays the same step (by id) where it still exists.
    void setParam(const QString& name, double value);
    void setParams(const cg::Params& params);

    const std::vector<cg::Step>& steps() const { return steps_; }
    int stepCount() const { return static_cast<int>(steps_.size()); }
    int stepIndex() const { return index_; }
    const cg::Step* step() const;
    void setStepIndex(int index);
    int indexOfStep(const QString& id) const; // by id, kind, or 1-based number; −1 if none

    // Text helpers in the current language, with {placeholders} filled from the step and params.
    QString stepTitle(int index) const;
    QString stepBody(int index) const;
    QString label(const QString& name) const; // for the current step's kind
    QHash<QString, QString> placeholderValues(int index) const;

signals:
    void lessonChanged();
    void stepsChanged(); // rerun: the records (and maybe the step count) changed
    void stepChanged();  // another step is on screen

private:
    void rerun();

    const Lesson* lesson_ = nullptr;
    cg::Params params_;
    QHash<QString, cg::Params> remembered_; // lesson id → its last parameters
    std::vector<cg::Step> steps_;
    int index_ = 0;
};

} // namespace cgstep
