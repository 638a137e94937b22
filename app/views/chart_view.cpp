#include "views/chart_view.hpp"

#include "views/drawing_style.hpp"

#include <QVBoxLayout>

#include <algorithm>
#include <qcustomplot.h>

namespace cgstep {

ChartView::ChartView(QWidget* parent) : QWidget(parent)
{
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(4, 4, 4, 4);
}

// The plot is made when a chart is first shown: most lessons never need one, and a QCustomPlot
// that replots before it has a size cannot paint its buffers.
QCustomPlot* ChartView::plot()
{
    if (plot_) return plot_;
    plot_ = new QCustomPlot(this);
    plot_->setMinimumSize(240, 180);
    plot_->resize(std::max(width(), 240), std::max(height(), 180));
    layout()->addWidget(plot_);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->legend->setVisible(true);
    plot_->setNoAntialiasingOnDrag(true);
    return plot_;
}

void ChartView::setLessonSteps(const std::vector<cg::Step>& steps) { colours_ = assignColours(steps); }

void ChartView::setStep(const cg::Step* step, const LabelFor& label)
{
    plot();
    plot_->clearPlottables();
    plot_->setFont(font());
    plot_->legend->setFont(font());
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) {
        a->setLabelFont(font());
        a->setTickLabelFont(font());
    }
    if (!step) {
        plot_->replot(QCustomPlot::rpQueuedReplot);
        return;
    }
    plot_->xAxis->setLabel(step->options.xAxis.empty() ? QString()
                                                       : label(QString::fromStdString(step->options.xAxis)));
    plot_->yAxis->setLabel(step->options.yAxis.empty() ? QString()
                                                       : label(QString::fromStdString(step->options.yAxis)));
    for (const cg::Record& r : step->records) {
        const auto* p = std::get_if<cg::PointsRecord>(&r);
        if (!p || p->dim != 2) continue;
        const QColor colour = colourFor(colours_, p->name, p->emphasis);
        QVector<double> xs, ys;
        for (const auto& q : p->points)
            if (q) {
                xs << q->x;
                ys << q->y;
            }
        // A curve keeps its points' order (a graph would sort them by x).
        auto* c = new QCPCurve(plot_->xAxis, plot_->yAxis);
        c->setData(xs, ys);
        c->setName(label(QString::fromStdString(p->name)));
        if (p->shape == cg::Shape::Markers) {
            c->setLineStyle(QCPCurve::lsNone);
            c->setScatterStyle(
                QCPScatterStyle(QCPScatterStyle::ssDisc, colour, p->emphasis == cg::Emphasis::Highlight ? 9 : 7));
        } else {
            c->setPen(penFor(p->emphasis, colour));
        }
    }
    plot_->rescaleAxes();
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) a->scaleRange(1.08, a->range().center());
    // Queued: a chart just shown has no size until its layout runs, and a 0×0 buffer cannot be painted.
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void ChartView::prepareGrab(double scale)
{
    if (!plot_) return;
    plot_->setBufferDevicePixelRatio(scale);
    if (!plot_->size().isEmpty()) plot_->replot();
}

int ChartView::curveCount() const { return plot_ ? plot_->plottableCount() : 0; }

} // namespace cgstep
