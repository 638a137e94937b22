// First / back / forward / last, a slider over the steps, and "Step k of n: title".
#pragma once

#include <QWidget>

class QLabel;
class QSlider;
class QToolButton;

namespace cgstep {

class StepBar : public QWidget {
    Q_OBJECT
public:
    explicit StepBar(QWidget* parent = nullptr);

    // index is 0-based; count may be 0 when no lesson is open.
    void setPosition(int index, int count, const QString& title);
    QString positionText() const;

signals:
    void stepRequested(int index);

protected:
    void changeEvent(QEvent*) override;

private:
    void retranslate();
    QToolButton *first_, *back_, *forward_, *last_;
    QSlider* slider_;
    QLabel* position_;
    QLabel* title_;
    int index_ = 0, count_ = 0;
};

} // namespace cgstep
