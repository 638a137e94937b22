#include "views/chart_labels.hpp"

namespace cgstep {

namespace {
constexpr double kMarkRadius = 6; // a point's disc, and a little room round it
}

ChartPointLabels::ChartPointLabels(QCustomPlot* plot) : QCPAbstractItem(plot) {}

void ChartPointLabels::add(QPointF at, const QString& text, const QColor& colour)
{
    points_.push_back({at, text, colour});
}

QPointF ChartPointLabels::pixel(QPointF at) const
{
    return {parentPlot()->xAxis->coordToPixel(at.x()), parentPlot()->yAxis->coordToPixel(at.y())};
}

void ChartPointLabels::draw(QCPPainter* painter)
{
    LabelLayout layout(clipRect());
    for (const Point& p : points_) {
        const QPointF c = pixel(p.at);
        layout.block(QRectF(c.x() - kMarkRadius, c.y() - kMarkRadius, 2 * kMarkRadius, 2 * kMarkRadius));
    }
    for (const std::vector<QPointF>& line : lines_)
        for (std::size_t i = 1; i < line.size(); ++i) layout.avoid(QLineF(pixel(line[i - 1]), pixel(line[i])));
    for (const Point& p : points_) layout.request({pixel(p.at), p.text, parentPlot()->font(), p.colour, kMarkRadius});
    layout.place();
    layout.paint(*painter);
    placed_ = layout.boxes();
}

} // namespace cgstep
