#include "panels/param_player.hpp"

#include "session/lesson_session.hpp"

#include <QCoreApplication>
#include <QEvent>

#include <cmath>

namespace cgstep {

ParamPlayer::ParamPlayer(LessonSession* session, QObject* parent) : QObject(parent), session_(session)
{
    timer_.setInterval(kFrameMs);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &ParamPlayer::frame);
    // Another lesson: nothing of the old one is swept.
    connect(session_, &LessonSession::lessonChanged, this, &ParamPlayer::stop);
}

double ParamPlayer::next(const cg::ParamSpec& spec, double v)
{
    // A stride of whole slider steps, so that every value shown is one the slider can hold.
    const double steps = std::max(1.0, std::round((spec.max - spec.min) / spec.step / kFramesPerSweep));
    const double stride = steps * spec.step;
    if (v >= spec.max - 1e-9) return spec.min;
    const double n = std::min(spec.max, v + stride);
    return std::round(n / spec.step) * spec.step;
}

void ParamPlayer::play(const QString& name, const cg::ParamSpec& spec)
{
    if (spec.kind == cg::ParamKind::Choice || !(spec.max > spec.min) || !(spec.step > 0)) return;
    name_ = name;
    spec_ = spec;
    if (!timer_.isActive()) {
        QCoreApplication::instance()->installEventFilter(this);
        timer_.start();
        emit playingChanged(true);
    }
}

void ParamPlayer::stop()
{
    if (!timer_.isActive()) return;
    timer_.stop();
    QCoreApplication::instance()->removeEventFilter(this);
    emit playingChanged(false);
}

void ParamPlayer::frame()
{
    session_->setParam(name_, next(spec_, session_->param(name_)));
}

bool ParamPlayer::eventFilter(QObject* watched, QEvent* event)
{
    switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
        stop();
        return true; // the click or key that stops the sweep does nothing else
    default:
        return QObject::eventFilter(watched, event);
    }
}

} // namespace cgstep
