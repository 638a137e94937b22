#include "views/chart_view.hpp"

#include <QPicture>
#include <QSet>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <optional>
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
    plot_->clearItems();
    labels_.clear();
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
    // An axis in equal ratios (1, 10, 100 equally spaced) when the step asks, else linear.
    for (auto [a, log] : {std::pair{plot_->xAxis, step->options.xLog}, std::pair{plot_->yAxis, step->options.yLog}}) {
        if (log == (a->scaleType() == QCPAxis::stLogarithmic)) continue;
        a->setScaleType(log ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
        if (log) {
            auto ticker = QSharedPointer<QCPAxisTickerLog>::create();
            ticker->setLogBase(10);
            ticker->setSubTickCount(8);
            a->setTicker(ticker);
            a->setNumberFormat(QStringLiteral("g"));
        } else {
            a->setTicker(QSharedPointer<QCPAxisTicker>::create());
            a->setNumberFormat(QStringLiteral("gbd"));
        }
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
        if (p->shape == cg::Shape::Labels) {
            QFont f = font();
            f.setBold(s.bold);
            const QColor colour = p->role == cg::Role::Reference ? QColor(0x60, 0x60, 0x60) : s.colour.darker(115);
            for (std::size_t i = 0; i < p->points.size() && i < p->texts.size(); ++i) {
                if (!p->points[i]) continue;
                auto* at = new QCPItemTracer(plot_);
                at->setStyle(QCPItemTracer::tsNone);
                at->position->setCoords(p->points[i]->x, p->points[i]->y);
                auto* t = new QCPItemText(plot_);
                t->position->setParentAnchor(at->position);
                t->position->setType(QCPItemPosition::ptAbsolute);
                t->setText(fillLabelKeys(p->texts[i], label));
                t->setFont(f);
                t->setColor(colour);
                t->setBrush(QColor(255, 255, 255, 200));
                t->setPadding(QMargins(2, 0, 2, 0));
                t->setClipToAxisRect(false);
                labels_.append({t, at});
            }
            continue;
        }
        // Segments: one curve per pair, the first named in the legend.
        std::vector<std::pair<QVector<double>, QVector<double>>> pieces(1);
        for (std::size_t i = 0; i < p->points.size(); ++i) {
            if (p->shape == cg::Shape::Segments && i % 2 == 0 && !pieces.back().first.isEmpty()) pieces.emplace_back();
            if (const auto& q = p->points[i]) {
                pieces.back().first << q->x;
                pieces.back().second << q->y;
            }
        }
        bool first = true;
        for (const auto& [xs, ys] : pieces) {
        // A curve keeps its points' order (a graph would sort them by x).
        auto* c = new QCPCurve(plot_->xAxis, plot_->yAxis);
        c->setData(xs, ys);
        c->setName(label(QString::fromStdString(p->name)));
        if (!first) c->removeFromLegend();
        first = false;
        if (p->shape == cg::Shape::Markers) {
            c->setLineStyle(QCPCurve::lsNone);
            // A disc is filled with its pen's colour; the other shapes with their brush.
            c->setScatterStyle(s.glyph == 0 ? QCPScatterStyle(QCPScatterStyle::ssDisc, s.colour, 2 * s.marker + 1)
                                            : QCPScatterStyle(glyphShape(s.glyph), s.colour, s.colour, 2 * s.marker + 1));
        } else {
            c->setPen(s.pen());
        }
        }
    }
    plot_->rescaleAxes();
    for (QCPAxis* a : {plot_->xAxis, plot_->yAxis})
        a->scaleRange(1.08, a->scaleType() == QCPAxis::stLogarithmic ? std::sqrt(a->range().lower * a->range().upper)
                                                                      : a->range().center());
    placeLegend();
    placeLabels();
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

void ChartView::placeLabels()
{
    if (!plot_ || plot_->size().isEmpty() || labels_.isEmpty()) return;
    plot_->replot(QCustomPlot::rpImmediateRefresh); // the legend and the axes laid out
    const QRectF area = plot_->axisRect()->rect();
    std::vector<QRectF> taken;
    if (plot_->legend->visible()) taken.push_back(QRectF(plot_->legend->outerRect()));
    // What the labels must not cover: the markers, and the lines every few pixels along.
    std::vector<QPointF> pts;
    for (int i = 0; i < plot_->plottableCount(); ++i) {
        auto* c = qobject_cast<QCPCurve*>(plot_->plottable(i));
        if (!c) continue;
        std::optional<QPointF> last;
        for (auto it = c->data()->constBegin(); it != c->data()->constEnd(); ++it) {
            const QPointF q(plot_->xAxis->coordToPixel(it->key), plot_->yAxis->coordToPixel(it->value));
            if (last && c->lineStyle() != QCPCurve::lsNone) {
                const int n = std::min(400, static_cast<int>(QLineF(*last, q).length() / 3));
                for (int k = 1; k < n; ++k) pts.push_back(*last + (q - *last) * (double(k) / n));
            }
            pts.push_back(q);
            last = q;
        }
    }
    for (const Label& l : labels_) {
        constexpr double gap = 7;
        // Beside the point: above right first, then the other corners, then the sides.
        const std::pair<Qt::Alignment, QPointF> places[] = {
            {Qt::AlignLeft | Qt::AlignBottom, {gap, -gap}},  {Qt::AlignRight | Qt::AlignBottom, {-gap, -gap}},
            {Qt::AlignLeft | Qt::AlignTop, {gap, gap}},      {Qt::AlignRight | Qt::AlignTop, {-gap, gap}},
            {Qt::AlignLeft | Qt::AlignVCenter, {gap, 0}},    {Qt::AlignRight | Qt::AlignVCenter, {-gap, 0}},
            {Qt::AlignHCenter | Qt::AlignBottom, {0, -gap}}, {Qt::AlignHCenter | Qt::AlignTop, {0, gap}},
        };
        // The text's own box where it would stand (QCustomPlot measures it with the text's font).
        auto boxAt = [&](const std::pair<Qt::Alignment, QPointF>& place) {
            l.item->setPositionAlignment(place.first);
            l.item->position->setCoords(place.second);
            return QRectF(l.item->topLeft->pixelPosition(), l.item->bottomRight->pixelPosition());
        };
        std::size_t best = 0;
        int fewest = -1;
        for (std::size_t i = 0; i < std::size(places); ++i) {
            const QRectF box = boxAt(places[i]);
            // Over another text is worst, then out of the plot, then over the data.
            int bad = area.contains(box) ? 0 : 5000;
            for (const QRectF& t : taken) bad += box.intersects(t) ? 10000 : 0;
            for (const QPointF& q : pts) bad += box.adjusted(-2, -2, 2, 2).contains(q) ? 1 : 0;
            if (fewest < 0 || bad < fewest) {
                fewest = bad;
                best = i;
            }
            if (bad == 0) break;
        }
        taken.push_back(boxAt(places[best]));
    }
}

void ChartView::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    if (plot_ && plot_->isVisible()) {
        placeLegend();
        placeLabels();
    }
}

void ChartView::prepareGrab(double scale)
{
    if (!plot_) return;
    plot_->setBufferDevicePixelRatio(scale);
    if (!plot_->size().isEmpty()) {
        placeLegend();
        placeLabels();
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
    for (const Label& l : labels_)
        out.append({QRectF(l.item->topLeft->pixelPosition(), l.item->bottomRight->pixelPosition()).translated(at),
                    l.item->text()});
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

namespace {
QSet<const QPainter*> pagePainters; // those of pagePainter: QCPPainters, which QPainter cannot tell
}

ChartView::PagePainter ChartView::pagePainter(QPaintDevice* device)
{
    auto* p = new QCPPainter(device);
    pagePainters.insert(p);
    return PagePainter(p, [](QPainter* q) {
        pagePainters.remove(q);
        delete static_cast<QCPPainter*>(q); // QPainter's destructor is not virtual
    });
}

void ChartView::drawVector(QPainter* painter)
{
    // Mixed Thai and Latin text replayed from a QPicture loses its baseline; QCustomPlot drawing
    // on the page itself keeps it.
    if (pagePainters.contains(painter)) {
        auto* page = static_cast<QCPPainter*>(painter);
        page->save();
        page->translate(plot()->pos());
        plot()->toPainter(page, plot()->width(), plot()->height());
        page->restore();
        return;
    }
    QPicture picture;
    {
        QCPPainter p(&picture);
        plot()->toPainter(&p, plot()->width(), plot()->height());
    }
    painter->drawPicture(plot()->pos(), picture);
}

} // namespace cgstep
