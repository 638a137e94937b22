#include "views/chart_view.hpp"

#include <QPicture>
#include <QVBoxLayout>

#include <algorithm>
#include <qcustomplot.h>

namespace cgstep {

namespace {
QCPScatterStyle::ScatterShape glyphShape(int glyph)
{
    switch (glyph) {
    case 1: return QCPScatterStyle::ssSquare;
    case 2: return QCPScatterStyle::ssDiamond;
    case 3: return QCPScatterStyle::ssTriangle;
    default: return QCPScatterStyle::ssDisc;
    }
}
} // namespace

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
    plot_->legend->setBrush(QColor(255, 255, 255, 235));
    plot_->legend->setBorderPen(QPen(QColor(0, 0, 0, 50), 1));
    plot_->setNoAntialiasingOnDrag(true);
    return plot_;
}

void ChartView::setLessonSteps(const std::vector<cg::Step>& steps, const StepLabelFor&) { palette_.assign(steps); }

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
    plot_->xAxis->setLabel(step->options.xAxis.empty() ? QString() : label(QString::fromStdString(step->options.xAxis)));
    plot_->yAxis->setLabel(step->options.yAxis.empty() ? QString() : label(QString::fromStdString(step->options.yAxis)));
    const std::vector<Style> styles = palette_.stepStyles(*step);
    std::size_t k = 0;
    // References first, the subject last, so that it is drawn on top.
    std::vector<std::pair<const cg::PointsRecord*, Style>> order;
    for (const cg::Record& r : step->records)
        if (const auto* p = std::get_if<cg::PointsRecord>(&r)) {
            if (p->dim == 2) order.push_back({p, styles[k]});
            ++k;
        }
    auto rank = [](cg::Role r) {
        switch (r) {
        case cg::Role::Reference: return 0;
        case cg::Role::Discarded: return 1;
        case cg::Role::Ghost: return 2;
        case cg::Role::Result: return 3;
        case cg::Role::Subject: return 4;
        }
        return 0;
    };
    std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) { return rank(a.first->role) < rank(b.first->role); });
    for (const auto& [p, s] : order) {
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
            // A disc is filled with its pen's colour; the other shapes with their brush.
            c->setScatterStyle(s.glyph == 0 ? QCPScatterStyle(QCPScatterStyle::ssDisc, s.colour, 2 * s.marker + 1)
                                            : QCPScatterStyle(glyphShape(s.glyph), s.colour, s.colour, 2 * s.marker + 1));
        } else {
            c->setPen(s.pen());
        }
    }
    plot_->rescaleAxes();
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) a->scaleRange(1.08, a->range().center());
    placeLegend();
    // Queued: a chart just shown has no size until its layout runs, and a 0×0 buffer cannot be painted.
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

// The first corner of the plot (top right, top left, bottom right, bottom left) whose legend
// box covers no data point; below the plot when there is none.
void ChartView::placeLegend()
{
    if (!plot_ || plot_->size().isEmpty()) return;
    QCPLayoutInset* inset = plot_->axisRect()->insetLayout();
    QCPLayoutGrid* grid = plot_->plotLayout();
    if (grid->hasElement(1, 0) && grid->element(1, 0) == plot_->legend) {
        grid->take(plot_->legend);
        grid->simplify();
        inset->addElement(plot_->legend, Qt::AlignTop | Qt::AlignRight);
    }
    // In a corner the entries stand in one column.
    grid->setMargins(QMargins());
    plot_->legend->setWrap(0);
    plot_->legend->setFillOrder(QCPLayoutGrid::foRowsFirst, true);
    plot_->replot(QCustomPlot::rpImmediateRefresh); // lays the legend out, so that its size is known
    const QSize size = plot_->legend->outerRect().size();
    const QRect area = plot_->axisRect()->rect();
    std::vector<QPointF> pts;
    for (int i = 0; i < plot_->plottableCount(); ++i)
        if (auto* c = qobject_cast<QCPCurve*>(plot_->plottable(i)))
            for (auto it = c->data()->constBegin(); it != c->data()->constEnd(); ++it)
                pts.emplace_back(plot_->xAxis->coordToPixel(it->key), plot_->yAxis->coordToPixel(it->value));
    const std::pair<Qt::Alignment, QPoint> corners[] = {
        {Qt::AlignTop | Qt::AlignRight, {area.right() - size.width(), area.top()}},
        {Qt::AlignTop | Qt::AlignLeft, {area.left(), area.top()}},
        {Qt::AlignBottom | Qt::AlignRight, {area.right() - size.width(), area.bottom() - size.height()}},
        {Qt::AlignBottom | Qt::AlignLeft, {area.left(), area.bottom() - size.height()}},
    };
    for (const auto& [align, at] : corners) {
        const QRectF box(QPointF(at), QSizeF(size).grownBy({6, 6, 6, 6}));
        if (std::none_of(pts.begin(), pts.end(), [&](const QPointF& p) { return box.contains(p); })) {
            inset->setInsetAlignment(0, align);
            return;
        }
    }
    inset->take(plot_->legend);
    grid->addElement(1, 0, plot_->legend);
    grid->setRowStretchFactor(1, 0.001);
    // The legend's border is drawn on its outer edge: a margin keeps its right and bottom sides in the widget.
    grid->setMargins(QMargins(4, 0, 4, 4));
    // Below the plot: in one row when it fits the plot's width, else in as many columns as fit.
    for (int columns = plot_->legend->itemCount(); columns >= 1; --columns) {
        plot_->legend->setWrap(columns);
        plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
        // With room to spare: a text drawn into a 2× buffer can come out wider than its metrics said.
        if (plot_->legend->minimumOuterSizeHint().width() * 1.08 + 12 <= plot_->width()) break;
    }
}

void ChartView::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    if (plot_ && plot_->isVisible()) placeLegend();
}

void ChartView::prepareGrab(double scale)
{
    if (!plot_) return;
    plot_->setBufferDevicePixelRatio(scale);
    if (!plot_->size().isEmpty()) {
        placeLegend();
        plot_->replot();
    }
}

int ChartView::curveCount() const { return plot_ ? plot_->plottableCount() : 0; }

QRectF ChartView::legendRect() const
{
    if (!plot_) return {};
    return QRectF(plot_->legend->outerRect()).translated(plot_->pos());
}

QList<TextBox> ChartView::textBoxes() const
{
    QList<TextBox> out;
    if (!plot_ || !plot_->legend->visible()) return out;
    const QPointF at = plot_->pos();
    for (int i = 0; i < plot_->legend->itemCount(); ++i)
        if (auto* item = qobject_cast<QCPPlottableLegendItem*>(plot_->legend->item(i)))
            out.append({QRectF(item->rect()).translated(at), item->plottable()->name()});
    // The tick numbers along each axis, where QCustomPlot puts them.
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis}) {
        const QFontMetricsF fm(a->tickLabelFont());
        const QVector<double> ticks = a->tickVector();
        const QVector<QString> texts = a->tickVectorLabels();
        const QRect r = a->axisRect()->rect();
        for (int i = 0; i < ticks.size() && i < texts.size(); ++i) {
            const double px = a->coordToPixel(ticks[i]);
            const double w = fm.horizontalAdvance(texts[i]), h = fm.height();
            const QRectF box = a->orientation() == Qt::Horizontal
                                   ? QRectF(px - w / 2, r.bottom() + a->tickLabelPadding() + 2, w, h)
                                   : QRectF(r.left() - a->tickLabelPadding() - w - 2, px - h / 2, w, h);
            if (px >= (a->orientation() == Qt::Horizontal ? r.left() : r.top()) - 1 &&
                px <= (a->orientation() == Qt::Horizontal ? r.right() : r.bottom()) + 1)
                out.append({box.translated(at), texts[i]});
        }
    }
    return out;
}

void ChartView::drawVector(QPainter* painter)
{
    QPicture picture;
    {
        QCPPainter p(&picture);
        plot()->toPainter(&p, plot()->width(), plot()->height());
    }
    painter->drawPicture(plot()->pos(), picture);
}

} // namespace cgstep
