// The lesson being walked: which lesson, its parameter values, the steps its program
// produced for them, and which step is on screen. Views read it and follow its signals.
#pragma once

#include "session/lesson_catalog.hpp"

#include <QObject>

namespace cgstep {

class LessonSession : public QObject {
    Q_OBJECT
public:
    explicit LessonSession(QObject* parent = nullptr) : QObject(parent) {}

    // Opens a lesson at its first step with the parameters last used with it (or its defaults).
    void setLesson(const Lesson* lesson);
    // A lesson with these parameters (the others at their defaults) and this scene, run once:
    // what a command such as `cgstep trace L02 --set … --scene …` needs.
    void open(const Lesson* lesson, const cg::Params& params, const cg::Scene& scene);
    const Lesson* lesson() const { return lesson_; }

    const cg::Params& params() const { return params_; }
    double param(const QString& name) const;
    // Reruns the program; the step on screen stays the same step (by id) where it still exists.
    void setParam(const QString& name, double value);
    void setParams(const cg::Params& params);

    // The lesson's scene (a window and segments, the zoom windows): its default, a file's, or
    // what the user dragged it into. Setting it reruns the lesson.
    const cg::Scene& scene() const { return scene_; }
    void setScene(const cg::Scene& scene);
    // A scene opened from a file: set, and its own view (a polygon scene's theta, phi, …) goes
    // over the parameters.
    void openScene(const cg::Scene& scene);
    std::vector<cg::Handle> handles() const;
    bool moveHandle(const QString& id, cg::Vec2 to);
    // A rectangle dragged on the canvas of the current step; moves to the step the program names.
    bool rubberBand(const cg::Rect& r);
    // A click on the canvas of the current step; reruns with the parameters the program names.
    bool click(cg::Vec2 at);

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
    QString label(const cg::Step& step, const QString& name) const;
    QHash<QString, QString> placeholderValues(int index) const;
    // A {placeholder} that points into a record of step `index`: {S1}, {T[3,1]}, {screen[9].x}.
    std::optional<QString> recordValue(int index, const QString& name) const;

signals:
    void lessonChanged();
    void stepsChanged(); // rerun: the records (and maybe the step count) changed
    void stepChanged();  // another step is on screen

private:
    void remember();
    void takeSceneParams();
    QString filledText(int index, QString StepText::*part) const;
    void start(const Lesson* lesson, cg::Params params, cg::Scene scene);
    void rerun();
    void rerunKeepingStep();

    const Lesson* lesson_ = nullptr;
    cg::Params params_;
    cg::Scene scene_;
    QHash<QString, cg::Params> remembered_; // lesson id → its last parameters
    QHash<QString, cg::Scene> rememberedScenes_;
    std::vector<cg::Step> steps_;
    int index_ = 0;
};

} // namespace cgstep
