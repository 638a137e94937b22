#include "views/label_layout.hpp"

#include <QFontMetricsF>
#include <QPainter>

#include <cmath>

namespace cgstep {

namespace {

constexpr double kPad = 2; // white space kept around a text
constexpr double kGap = 7; // and beside another text, so that "5" and "0100" never read as "5 0100"

// The candidate boxes for a text of size `s` about `a`: on it and a little off it (when
// centred), then the eight places around it at distance r, then farther rings (reached with a
// leader line).
QList<QRectF> candidates(QPointF a, QSizeF s, double r, bool centred)
{
    QList<QRectF> out;
    const double w = s.width(), h = s.height();
    if (centred) {
        // A region's code or an axis's name: on its place, else moved a little off an axis or a
        // tick, by about half its size, with no leader line; farther out, the rings below.
        out << QRectF(a.x() - w / 2, a.y() - h / 2, w, h);
        for (int k = 1; k <= 2; ++k)
            for (QPointF d : {QPointF(1, 0), QPointF(-1, 0), QPointF(0, -1), QPointF(0, 1), QPointF(1, -1),
                              QPointF(-1, -1), QPointF(1, 1), QPointF(-1, 1)})
                out << QRectF(a.x() - w / 2 + d.x() * k * 0.6 * w, a.y() - h / 2 + d.y() * k * 0.8 * h, w, h);
    }
    for (double k : {1.0, 2.2, 3.6, 5.2, 7.0}) {
        const double d = r * k + 2;
        // Up-right first, as a hand labels a point; then right, down-right, up-left, left, …
        const QPointF tl[] = {{a.x() + d * 0.7, a.y() - d * 0.7 - h}, {a.x() + d, a.y() - h / 2},
                              {a.x() + d * 0.7, a.y() + d * 0.7},     {a.x() - d * 0.7 - w, a.y() - d * 0.7 - h},
                              {a.x() - d - w, a.y() - h / 2},         {a.x() - d * 0.7 - w, a.y() + d * 0.7},
                              {a.x() - w / 2, a.y() - d - h},         {a.x() - w / 2, a.y() + d}};
        for (QPointF p : tl) out << QRectF(p, s);
    }
    return out;
}

// Whether a line passes through a box.
bool crosses(const QLineF& l, const QRectF& r)
{
    if (r.contains(l.p1()) || r.contains(l.p2())) return true;
    const QLineF edges[] = {{r.topLeft(), r.topRight()}, {r.topRight(), r.bottomRight()},
                            {r.bottomRight(), r.bottomLeft()}, {r.bottomLeft(), r.topLeft()}};
    for (const QLineF& e : edges)
        if (l.intersects(e, nullptr) == QLineF::BoundedIntersection) return true;
    return false;
}

double overlap(const QRectF& a, const QRectF& b)
{
    const QRectF i = a.intersected(b);
    return i.isEmpty() ? 0 : i.width() * i.height();
}

} // namespace

bool LabelLayout::isFree(const QRectF& r) const
{
    const QRectF padded = r.adjusted(-kPad, -kPad, kPad, kPad);
    if (!bounds_.contains(r)) return false;
    for (const QRectF& b : blocks_)
        if (padded.intersects(b)) return false;
    const QRectF spaced = r.adjusted(-kGap, -kPad, kGap, kPad);
    for (const TextBox& f : fixed_)
        if (spaced.intersects(f.rect)) return false;
    for (const Placed& p : placed_)
        if (spaced.intersects(p.box)) return false;
    for (const QLineF& l : lines_)
        if (crosses(l, padded)) return false;
    return true;
}

namespace {

// A leader line from the mark's edge to the nearest point of the box.
QLineF leader(const Label& l, const QRectF& box)
{
    const QPointF a = l.anchor;
    const QPointF to(std::clamp(a.x(), box.left(), box.right()), std::clamp(a.y(), box.top(), box.bottom()));
    const QPointF dir = to - a;
    const double len = std::hypot(dir.x(), dir.y());
    return len > l.clearance ? QLineF(a + dir * (l.clearance / len), to) : QLineF(to, to);
}

} // namespace

// A leader passes no other text and no other mark, so that it cannot seem to point at them.
bool LabelLayout::leaderIsClear(const Label& l, const QRectF& box) const
{
    const QLineF line = leader(l, box);
    if (line.length() == 0) return true;
    for (const QRectF& b : blocks_)
        if (!b.contains(l.anchor) && crosses(line, b)) return false;
    for (const TextBox& f : fixed_)
        if (crosses(line, f.rect)) return false;
    for (const Placed& p : placed_)
        if (crosses(line, p.box)) return false;
    return true;
}

void LabelLayout::place()
{
    placed_.clear();
    for (const Label& l : requests_) {
        const QFontMetricsF fm(l.font);
        const QSizeF size(fm.horizontalAdvance(l.text) + 2 * kPad, fm.height());
        const QList<QRectF> options = candidates(l.anchor, size, l.clearance, l.centred);
        const int firstRing = l.centred ? 25 : 8; // the candidates from here on need a leader
        int chosen = -1;
        for (int i = 0; i < options.size() && chosen < 0; ++i)
            if (isFree(options[i]) && (i < firstRing || leaderIsClear(l, options[i]))) chosen = i;
        if (chosen < 0) {
            // Nowhere free: the place that covers least of the others (a crowded drawing).
            double best = 1e300;
            for (int i = 0; i < options.size(); ++i) {
                double cover = bounds_.contains(options[i]) ? 0 : 1e6;
                for (const TextBox& f : fixed_) cover += 50 * overlap(options[i], f.rect);
                for (const Placed& p : placed_) cover += 50 * overlap(options[i], p.box);
                for (const QRectF& b : blocks_) cover += 5 * overlap(options[i], b);
                for (const QLineF& l : lines_) cover += crosses(l, options[i]) ? 40 : 0;
                if (cover < best) best = cover, chosen = i;
            }
        }
        placed_.append({l, options[chosen], chosen >= firstRing});
    }
}

void LabelLayout::paint(QPainter& p) const
{
    p.save();
    for (const Placed& d : placed_) {
        if (const QLineF line = leader(d.label, d.box); d.leader && line.length() > 0) {
            p.setPen(QPen(d.label.colour.lighter(130), 1));
            p.drawLine(line);
        }
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 255, 255, 215));
        p.drawRoundedRect(d.box, 3, 3);
        p.setFont(d.label.font);
        p.setPen(d.label.colour);
        p.drawText(d.box, Qt::AlignCenter | Qt::TextDontClip, d.label.text);
    }
    p.restore();
}

QList<TextBox> LabelLayout::boxes() const
{
    QList<TextBox> out = fixed_;
    for (const Placed& d : placed_) out.append({d.box, d.label.text});
    return out;
}

} // namespace cgstep
