// The 2D canvas: a step's pictures and points on a grid labelled in world units, y up (or y
// down for a screen), the pictures under the points. It fits the records that matter for the
// step, leaving a corner free for the legend; the wheel zooms about the cursor, a drag pans, a
// double click fits again. On steps that allow it, the scene's points can be dragged, or a
// rectangle drawn for the program.
#pragma once

#include "core/scene.hpp"
#include "views/drawing_style.hpp"
#include "views/record_painter.hpp"
#include "views/step_view.hpp"

#include <QRectF>

#include <optional>
#include <QWidget>

namespace cgstep {

class PlaneView : public QWidget, public StepView {
    Q_OBJECT
public:
    explicit PlaneView(QWidget* parent = nullptr);

    QWidget* widget() override { return this; }
    bool shows(const cg::Step& step) const override { return step.options.view != cg::ViewKind::Chart; }
    void setLessonSteps(const std::vector<cg::Step>& steps, const StepLabelFor& label) override;
    void setStep(const cg::Step* step, const LabelFor& label) override;
    void resetView() override { fit(); }
    QList<TextBox> textBoxes() const override { return texts_; }
    // Painted straight into `painter` (a PDF page's): QWidget::render into a PDF loses what is
    // drawn after a picture's clip is restored (the legend, the grid's numbers, ±S).
    void drawVector(QPainter* painter) override;

    // The scene's draggable points; shown on steps that allow dragging.
    void setHandles(std::vector<cg::Handle> handles);

    void fit(); // show the fit region; later changes of the lesson refit too
    void zoomBy(double factor);
    QPointF toScreen(QPointF world) const;
    QPointF toWorld(QPointF screen) const;
    QRectF visibleWorld() const;
    QRectF onScreen(const cg::Rect& world) const; // a picture's place in widget pixels
    bool yDown() const { return options_.yDown; }
    QRectF legendRect() const { return legendRect_; }

    QSize sizeHint() const override { return {720, 600}; }
    QSize minimumSizeHint() const override { return {240, 200}; }

signals:
    void firstFramePainted();
    void handleDragged(const QString& id, QPointF world);
    // A click (a press and release that hardly moved) on a step whose options are clickable.
    void clicked(QPointF world);
    void rectangleDragged(QRectF world);

protected:
    void paintEvent(QPaintEvent*) override;
    void paintOn(QPainter& p);
    void resizeEvent(QResizeEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;
    void leaveEvent(QEvent*) override;

private:
    // What a fit must keep in view: the region, sample points of the drawings, the pictures, the
    // legend's size.
    struct Fit {
        QRectF bounds;
        std::vector<QPointF> samples; // world coordinates
        std::vector<cg::Rect> pictures; // the fitted pictures' rectangles, which the legend keeps off
        QSizeF legend;     // in one column
        QSizeF legendWide; // in as many columns as the canvas's width holds
    };
    enum class Drag { None, Pan, Handle, Rectangle };

    Fit fitFor(const cg::Step& step) const;
    QList<LegendEntry> legendEntries() const;
    static LegendEntry dragEntry(); // the ring of a point that can be dragged
    QRectF chooseLegendCorner(const QSizeF& size) const;
    void zoomAbout(double factor, QPointF screen);
    void drawGrid(QPainter& p, LabelLayout& labels);
    void paintGridTexts(QPainter& p) const;
    void drawHandles(QPainter& p, LabelLayout& labels) const;
    void drawCursorReadout(QPainter& p) const;
    int handleAt(QPointF screen) const;
    void updateCursor(QPointF screen);

    std::vector<cg::Step> steps_;
    StepLabelFor stepLabel_;
    Palette palette_;
    std::vector<Drawing> drawings_;
    std::vector<cg::ImageRecord> images_; // drawn under the drawings
    QList<LegendEntry> imageEntries_;     // their legend entries, thumbnails made once per step
    std::vector<cg::Handle> handles_;
    LabelFor label_;
    std::optional<cg::Step> step_; // a copy: the session's steps are replaced by each rerun
    cg::StepOptions options_;
    QString frame_; // the named frame on screen, or the step's id
    QPointF centre_{0, 0}; // world point at the widget's centre
    double scale_ = 40;    // pixels per world unit
    bool autoFit_ = true;
    bool painted_ = false;
    Drag drag_ = Drag::None;
    int dragHandle_ = -1, hoverHandle_ = -1;
    QPointF dragFrom_, dragNow_;
    QPointF cursor_{-1, -1}; // last mouse position, for the coordinate readout
    QRectF legendRect_;
    struct GridText {
        QRectF box;
        QString text;
        QFont font;
    };
    std::vector<GridText> gridTexts_; // the numbers and names of the last paint's grid
    double legendWidth_ = 0; // the width the legend may take in columns; 0 for one column
    bool legendReserved_ = false; // the fit left a strip at the top or the left for the legend
    QList<TextBox> texts_;
};

} // namespace cgstep
