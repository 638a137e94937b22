#include "views/drawing_style.hpp"

#include <QFontMetricsF>
#include <QPainter>

#include <cmath>

namespace cgstep {

QColor paletteColour(int i)
{
    static const QColor palette[] = {QColor(0x00, 0x72, 0xB2), QColor(0x00, 0x9E, 0x73), QColor(0xCC, 0x79, 0xA7),
                                     QColor(0xE6, 0x9F, 0x00), QColor(0x56, 0xB4, 0xE9), QColor(0x7A, 0x5C, 0x00)};
    return palette[static_cast<std::size_t>(i) % std::size(palette)];
}

QHash<QString, QColor> assignColours(const std::vector<cg::Step>& steps)
{
    QHash<QString, QColor> colours;
    int next = 0;
    auto take = [&](const std::string& n, cg::Emphasis e) {
        const QString name = QString::fromStdString(n);
        if (e != cg::Emphasis::Reference && e != cg::Emphasis::Highlight && !colours.contains(name))
            colours.insert(name, paletteColour(next++));
    };
    for (const cg::Step& s : steps)
        for (const cg::Record& r : s.records) {
            if (const auto* p = std::get_if<cg::PointsRecord>(&r))
                take(p->name, p->emphasis);
            else if (const auto* g = std::get_if<cg::SegmentRecord>(&r))
                take(g->name, cg::Emphasis::Result);
        }
    return colours;
}

QColor colourFor(const QHash<QString, QColor>& colours, const std::string& name, cg::Emphasis e)
{
    if (e == cg::Emphasis::Reference) return kReferenceColour;
    if (e == cg::Emphasis::Highlight) return kHighlightColour;
    return colours.value(QString::fromStdString(name), paletteColour(0));
}

QPen penFor(cg::Emphasis e, const QColor& colour)
{
    QPen pen;
    switch (e) {
    case cg::Emphasis::Reference: pen = QPen(kReferenceColour, 1.6, Qt::DashLine); break;
    case cg::Emphasis::Intermediate: pen = QPen(colour, 1.8, Qt::DashLine); break;
    default: pen = QPen(colour, 2.6); break;
    }
    pen.setJoinStyle(Qt::RoundJoin);
    pen.setCapStyle(Qt::RoundCap);
    return pen;
}

void drawArrowHead(QPainter& p, QPointF from, QPointF to)
{
    const QPointF dir = to - from;
    const double len = std::hypot(dir.x(), dir.y());
    if (len < 4) return;
    const QPointF u = dir / len, n(-u.y(), u.x());
    p.save();
    p.setBrush(p.pen().color());
    p.drawPolygon(QPolygonF{to, to - 11 * u + 4.5 * n, to - 11 * u - 4.5 * n});
    p.restore();
}

void drawLegend(QPainter& p, const QFont& font, const QList<LegendEntry>& entries)
{
    if (entries.isEmpty()) return;
    const QFontMetricsF fm(font);
    double w = 0;
    for (const LegendEntry& e : entries) w = std::max(w, fm.horizontalAdvance(e.label));
    const double line = fm.height() + 4;
    const QRectF box(10, 10, w + 46, line * static_cast<double>(entries.size()) + 10);
    p.save();
    p.setPen(QPen(QColor(0, 0, 0, 40), 1));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 6, 6);
    p.setFont(font);
    double y = box.top() + 5;
    for (const LegendEntry& e : entries) {
        const QRectF swatch(box.left() + 10, y + line / 2 - 6, 22, 12);
        if (e.marker) {
            p.setPen(Qt::NoPen);
            p.setBrush(e.colour);
            p.drawEllipse(swatch.center(), 5, 5);
        } else {
            p.setPen(penFor(e.emphasis, e.colour));
            p.setBrush(Qt::NoBrush);
            p.drawLine(QPointF(swatch.left(), swatch.center().y()), QPointF(swatch.right(), swatch.center().y()));
        }
        p.setPen(QColor(0x20, 0x20, 0x20));
        p.drawText(QPointF(swatch.right() + 8, y + (line + fm.ascent() - fm.descent()) / 2), e.label);
        y += line;
    }
    p.restore();
}

} // namespace cgstep
