// A chart of a step's 2D records (QCustomPlot): curves as lines, segments as separate lines,
// markers as dots, labels as texts beside their points, in their roles' styles, with the axis
// titles and legend in the current language; an axis in equal ratios when the step asks. The legend goes in
// the corner of the plot that holds no data, or below the plot when every corner does. The
// only file that includes qcustomplot.h.
#pragma once

#include "views/drawing_style.hpp"
#include "views/step_view.hpp"

#include <QWidget>

#include <memory>

class QCustomPlot;
class QCPItemText;
class QCPItemTracer;

namespace cgstep {

class ChartView : public QWidget, public StepView {
    Q_OBJECT
public:
    explicit ChartView(QWidget* parent = nullptr);

    QWidget* widget() override { return this; }
    bool shows(const cg::Step& step) const override { return step.options.view == cg::ViewKind::Chart; }
    void setLessonSteps(const std::vector<cg::Step>& steps, const StepLabelFor& label) override;
    void setStep(const cg::Step* step, const LabelFor& label) override;
    void resetView() override {}
    void prepareGrab(double scale) override;
    QList<TextBox> textBoxes() const override;
    // QCustomPlot paints from a pixmap buffer; a PDF page gets its lines and text instead:
    // drawn by QCustomPlot itself when the page's painter is one of pagePainter's, else replayed.
    void drawVector(QPainter* painter) override;
    // A painter on `device` that QCustomPlot can draw a chart with (a QCPPainter), active.
    using PagePainter = std::unique_ptr<QPainter, void (*)(QPainter*)>;
    static PagePainter pagePainter(QPaintDevice* device);

    int curveCount() const;
    // Where the legend is, in this widget's coordinates.
    QRectF legendRect() const;

protected:
    void resizeEvent(QResizeEvent*) override;

private:
    QCustomPlot* plot();
    void placeLegend();
    void placeLabels(); // each label in the first place beside its point that covers no data or text
    QCustomPlot* plot_ = nullptr;
    struct Label {
        QCPItemText* item; // placed by pixels from `at`
        QCPItemTracer* at; // its point, in the chart's coordinates
    };
    QList<Label> labels_;
    Palette palette_;
};

} // namespace cgstep
