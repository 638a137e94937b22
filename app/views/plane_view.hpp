// The 2D canvas: a step's points on a grid labelled in world units, y up (or y down for a
// screen). The wheel zooms about the cursor, a drag pans, a double click fits again. On steps
// that allow it, the scene's points can be dragged, or a rectangle drawn for the program.
#pragma once

#include "core/record.hpp"
#include "core/scene.hpp"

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

    // The whole run of a lesson: the region "fit" shows for each frame (every step of a frame,
    // so that nothing jumps from step to step) and the colour of each name, the same on every step.
    void setLessonSteps(const std::vector<cg::Step>& steps);
    // What to draw now: the step's points and segments, with the words for their names.
    void setStep(const cg::Step* step, const LabelFor& label);
    // The scene's draggable points; shown on steps that allow dragging.
    void setHandles(std::vector<cg::Handle> handles);

    void fit(); // show the fit region; later changes of the lesson refit too
    void zoomBy(double factor);
    QPointF toScreen(QPointF world) const;
    QPointF toWorld(QPointF screen) const;
    QRectF visibleWorld() const;
    bool yDown() const { return options_.yDown; }

    QSize sizeHint() const override { return {720, 600}; }
    QSize minimumSizeHint() const override { return {240, 200}; }

signals:
    void firstFramePainted();
    void handleDragged(const QString& id, QPointF world);
    void rectangleDragged(QRectF world);

protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;
    void leaveEvent(QEvent*) override;

private:
    struct Drawing {
        cg::PointsRecord rec;
        QString label;
        QColor colour;
    };
    enum class Drag { None, Pan, Handle, Rectangle };

    void zoomAbout(double factor, QPointF screen);
    void drawGrid(QPainter& p) const;
    void drawRecord(QPainter& p, const Drawing& d) const;
    void drawLegend(QPainter& p) const;
    void drawHandles(QPainter& p) const;
    void drawCursorReadout(QPainter& p) const;
    QColor colourOf(const cg::PointsRecord& rec) const;
    int handleAt(QPointF screen) const;
    void updateCursor(QPointF screen);

    std::vector<Drawing> drawings_;
    std::vector<cg::Handle> handles_;
    QHash<QString, QColor> colours_; // name → colour over the whole lesson
    QHash<QString, QRectF> bounds_;  // frame → what fit shows
    QString frame_;                  // the frame on screen
    cg::StepOptions options_;
    QPointF centre_{0, 0}; // world point at the widget's centre
    double scale_ = 40;    // pixels per world unit
    bool autoFit_ = true;
    bool painted_ = false;
    Drag drag_ = Drag::None;
    int dragHandle_ = -1, hoverHandle_ = -1;
    QPointF dragFrom_, dragNow_;
    QPointF cursor_{-1, -1}; // last mouse position, for the coordinate readout
};

} // namespace cgstep
