// The 2D canvas: a step's points on a grid labelled in world units, y up. The wheel zooms
// about the cursor, a drag pans, a double click fits the lesson's drawings again.
#pragma once

#include "record.hpp"

#include <QColor>
#include <QHash>
#include <QRectF>
#include <QWidget>

#include <functional>

namespace cgstep {

class PlaneView : public QWidget {
    Q_OBJECT
public:
    using LabelFor = std::function<QString(const QString& name)>;

    explicit PlaneView(QWidget* parent = nullptr);

    // The whole run of a lesson: sets the region "fit" shows (every step's drawings, so that
    // nothing jumps from step to step) and the colour of each name, the same on every step.
    void setLessonSteps(const std::vector<cg::Step>& steps);
    // What to draw now: the step's points records, with the words for their names.
    void setStep(const cg::Step* step, const LabelFor& label);

    void fit(); // show the fit region; later changes of the lesson refit too
    void zoomBy(double factor);
    QPointF toScreen(QPointF world) const;
    QPointF toWorld(QPointF screen) const;
    QRectF visibleWorld() const;

    QSize sizeHint() const override { return {720, 600}; }
    QSize minimumSizeHint() const override { return {240, 200}; }

signals:
    void firstFramePainted();

protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;
    void leaveEvent(QEvent*) override;
    void changeEvent(QEvent*) override;

private:
    struct Drawing {
        cg::PointsRecord rec;
        QString label;
        QColor colour;
    };

    void zoomAbout(double factor, QPointF screen);
    void drawGrid(QPainter& p) const;
    void drawRecord(QPainter& p, const Drawing& d) const;
    void drawLegend(QPainter& p) const;
    void drawCursorReadout(QPainter& p) const;
    QColor colourOf(const cg::PointsRecord& rec) const;

    std::vector<Drawing> drawings_;
    QHash<QString, QColor> colours_; // name → colour over the whole lesson
    QRectF bounds_{-5, -5, 10, 10};
    QPointF centre_{0, 0}; // world point at the widget's centre
    double scale_ = 40;    // pixels per world unit
    bool autoFit_ = true;
    bool painted_ = false;
    bool dragging_ = false;
    QPointF dragFrom_;
    QPointF cursor_{-1, -1}; // last mouse position, for the coordinate readout
};

} // namespace cgstep
