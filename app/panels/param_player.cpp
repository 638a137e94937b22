#include "panels/param_player.hpp"

#include "session/lesson_session.hpp"

#include <QCoreApplication>
#include <QEvent>
#include <QKeyEvent>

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
    swallowKey_ = 0;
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
    if (!swallowKey_) QCoreApplication::instance()->removeEventFilter(this);
    emit playingChanged(false);
}

void ParamPlayer::frame()
{
    session_->setParam(name_, next(spec_, session_->param(name_)));
}

bool ParamPlayer::eventFilter(QObject* watched, QEvent* event)
{
    switch (event->type()) {
    // A key that is a shortcut (Right: the next step) is offered as ShortcutOverride before it is
    // a KeyPress: accepted here, it is no shortcut, and its press and release are swallowed.
    case QEvent::ShortcutOverride:
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if (event->type() != QEvent::KeyRelease && playing()) {
            swallowKey_ = key;
            stop();
        } else if (key != swallowKey_) {
            // Another key: the one that stopped the sweep was let go elsewhere.
            forgetKey();
            return QObject::eventFilter(watched, event);
        } else if (event->type() == QEvent::KeyRelease && !static_cast<QKeyEvent*>(event)->isAutoRepeat()) {
            forgetKey();
        }
        event->accept();
        return true;
    }
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
        if (!playing()) return QObject::eventFilter(watched, event);
        stop();
        return true; // the click that stops the sweep does nothing else
    default:
        return QObject::eventFilter(watched, event);
    }
}

void ParamPlayer::forgetKey()
{
    swallowKey_ = 0;
    if (!playing()) QCoreApplication::instance()->removeEventFilter(this);
}

} // namespace cgstep
