// The play button's sweep: one parameter stepped from where it is to the top of its range and
// round again from the bottom, at a steady frame rate, while the step stays on screen; any
// click or key stops it (the event that stops it does nothing else).
#pragma once

#include "core/program.hpp"

#include <QObject>
#include <QString>
#include <QTimer>

namespace cgstep {

class LessonSession;

class ParamPlayer : public QObject {
    Q_OBJECT
public:
    static constexpr int kFrameMs = 40;      // 25 frames a second
    static constexpr int kFramesPerSweep = 100; // the whole range in four seconds

    explicit ParamPlayer(LessonSession* session, QObject* parent = nullptr);

    void play(const QString& name, const cg::ParamSpec& spec);
    void stop();
    bool playing() const { return timer_.isActive(); }
    QString param() const { return name_; }
    // The value after `v` in a sweep of `spec`: one frame's stride on, round to the bottom past the top.
    static double next(const cg::ParamSpec& spec, double v);

signals:
    void playingChanged(bool playing);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void frame();
    void forgetKey(); // the key that stopped the sweep is let go: the filter goes


    LessonSession* session_;
    QTimer timer_;
    QString name_;
    cg::ParamSpec spec_;
    int swallowKey_ = 0; // the key that stopped the sweep, swallowed until it is let go
};

} // namespace cgstep
