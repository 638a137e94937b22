// What the window asks of every view of a step (the 2D canvas, the 3D world, the chart, and
// the views to come): which steps it shows, the whole run once, the step on screen, and the
// texts it drew for the layout tests. MainWindow holds a list of them and knows no more.
#pragma once

#include "core/record.hpp"
#include "views/label_layout.hpp"

#include <QList>
#include <QPainter>
#include <QString>
#include <QWidget>

#include <functional>

class QWidget;

namespace cgstep {

class StepView {
public:
    // The words for a record name (or a label key) on the step on screen, and on any step.
    using LabelFor = std::function<QString(const QString& name)>;
    using StepLabelFor = std::function<QString(const cg::Step& step, const QString& name)>;

    virtual ~StepView() = default;
    virtual QWidget* widget() = 0;
    virtual bool shows(const cg::Step& step) const = 0;
    // The lesson's whole run: what each frame fits, the colour of each name, the legends' sizes.
    virtual void setLessonSteps(const std::vector<cg::Step>& steps, const StepLabelFor& label) = 0;
    virtual void setStep(const cg::Step* step, const LabelFor& label) = 0;
    // A new lesson: fit again, the camera where it starts.
    virtual void resetView() = 0;
    // Before the window is grabbed at `scale` device pixels per pixel.
    virtual void prepareGrab(double /*scale*/) {}
    // Every text drawn at the last paint, in the widget's coordinates.
    virtual QList<TextBox> textBoxes() const = 0;
    // While held (a sweep of one number, live or exported), a rerun only widens the view's fit,
    // so that the picture does not jump from frame to frame.
    virtual void holdFit(bool /*on*/) {}
    // The view drawn again into `painter` (a PDF page's) as lines and text, at the widget's size.
    virtual void drawVector(QPainter* painter) { widget()->render(painter, {}, {}, QWidget::DrawChildren); }
};

// A record's text with each {key} replaced by the words of that label: "{display.cga} 640×200".
QString fillLabelKeys(const std::string& text, const StepView::LabelFor& label);

} // namespace cgstep
