#include "panels/step_bar.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

namespace cgstep {

StepBar::StepBar(QWidget* parent) : QWidget(parent)
{
    auto* h = new QHBoxLayout(this);
    h->setContentsMargins(8, 4, 8, 4);
    auto button = [this, h](QStyle::StandardPixmap icon, const char* name) {
        auto* b = new QToolButton(this);
        b->setIcon(style()->standardIcon(icon));
        b->setIconSize(QSize(22, 22));
        b->setAutoRaise(true);
        b->setFocusPolicy(Qt::NoFocus);
        b->setObjectName(QLatin1String(name));
        h->addWidget(b);
        return b;
    };
    first_ = button(QStyle::SP_MediaSkipBackward, "firstStep");
    back_ = button(QStyle::SP_MediaSeekBackward, "previousStep");
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setFocusPolicy(Qt::NoFocus);
    slider_->setPageStep(1);
    slider_->setMinimumWidth(160);
    slider_->setMaximumWidth(420);
    h->addWidget(slider_, 1);
    forward_ = button(QStyle::SP_MediaSeekForward, "nextStep");
    last_ = button(QStyle::SP_MediaSkipForward, "lastStep");
    position_ = new QLabel(this);
    position_->setMinimumWidth(110);
    h->addSpacing(8);
    h->addWidget(position_);
    title_ = new QLabel(this);
    QFont f = title_->font();
    f.setBold(true);
    title_->setFont(f);
    title_->setTextFormat(Qt::PlainText);
    h->addWidget(title_, 2);

    connect(first_, &QToolButton::clicked, this, [this] { emit stepRequested(0); });
    connect(back_, &QToolButton::clicked, this, [this] { emit stepRequested(index_ - 1); });
    connect(forward_, &QToolButton::clicked, this, [this] { emit stepRequested(index_ + 1); });
    connect(last_, &QToolButton::clicked, this, [this] { emit stepRequested(count_ - 1); });
    connect(slider_, &QSlider::valueChanged, this, [this](int v) { emit stepRequested(v - 1); });
    retranslate();
}

void StepBar::setPosition(int index, int count, const QString& title)
{
    index_ = index;
    count_ = count;
    {
        const QSignalBlocker block(slider_);
        slider_->setRange(count > 0 ? 1 : 0, count);
        slider_->setValue(count > 0 ? index + 1 : 0);
    }
    first_->setEnabled(index > 0);
    back_->setEnabled(index > 0);
    forward_->setEnabled(index + 1 < count);
    last_->setEnabled(index + 1 < count);
    title_->setText(title);
    retranslate();
}

QString StepBar::positionText() const { return position_->text(); }

void StepBar::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void StepBar::retranslate()
{
    first_->setToolTip(tr("First step (Home)"));
    back_->setToolTip(tr("Previous step (Left, Page Up)"));
    forward_->setToolTip(tr("Next step (Right, Page Down, Space)"));
    last_->setToolTip(tr("Last step (End)"));
    //: The position in the lesson's walk-through, e.g. "Step 3 of 16".
    position_->setText(count_ > 0 ? tr("Step %1 of %2").arg(index_ + 1).arg(count_) : tr("No lesson open"));
}

} // namespace cgstep
