#include "views/record_painter.hpp"

#include "session/number_format.hpp"

#include "algorithms/clip.hpp"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace cgstep {

namespace {
constexpr double kFirstVertex = 3.8; // the dot on an outline's first vertex
// An image pixel wider than this on screen is filled as a rectangle: Qt's scaler steps through
// the source in 1/65536ths and would misplace the edges of squares this large.
constexpr double kLargePixel = 64;

// Whether an image record's pixels fill its width × height (anything else is not drawn).
bool filled(const cg::ImageRecord& r)
{
    return r.width > 0 && r.height > 0 && r.rgb.size() == static_cast<std::size_t>(r.width) * r.height;
}

// The columns and rows of a picture of w × h pixels over `whole` that meet `seen`, a part of it.
QRect pixelsSeen(const QRectF& whole, const QRectF& seen, int w, int h)
{
    const double pw = whole.width() / w, ph = whole.height() / h;
    const int c0 = std::clamp(static_cast<int>(std::floor((seen.left() - whole.left()) / pw)), 0, w - 1);
    const int r0 = std::clamp(static_cast<int>(std::floor((seen.top() - whole.top()) / ph)), 0, h - 1);
    const int c1 = std::clamp(static_cast<int>(std::ceil((seen.right() - whole.left()) / pw)), c0 + 1, w);
    const int r1 = std::clamp(static_cast<int>(std::ceil((seen.bottom() - whole.top()) / ph)), r0 + 1, h);
    return QRect(c0, r0, c1 - c0, r1 - r0);
}

std::vector<cg::Vec3> present(const cg::PointsRecord& r)
{
    std::vector<cg::Vec3> out;
    for (const auto& q : r.points)
        if (q) out.push_back(*q);
    return out;
}
} // namespace

void RecordPainter::arrowHead(QPainter& p, QPointF from, QPointF to)
{
    const QPointF dir = to - from;
    const double len = std::hypot(dir.x(), dir.y());
    if (len < 4) return;
    const QPointF u = dir / len, n(-u.y(), u.x());
    const double w = std::max(4.5, p.pen().widthF() * 1.8), l = std::max(11.0, p.pen().widthF() * 4);
    const QColor colour = p.pen().color(); // the head in the shaft's colour
    p.save();
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    p.drawPolygon(QPolygonF{to, to - l * u + w * n, to - l * u - w * n});
    p.restore();
}

void RecordPainter::marker(QPainter& p, QPointF at, const Style& s)
{
    p.save();
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(s.colour);
    const double r = s.marker;
    switch (s.glyph) {
    case 1: p.drawRect(QRectF(at.x() - r * 0.9, at.y() - r * 0.9, 1.8 * r, 1.8 * r)); break;
    case 2:
        p.drawPolygon(QPolygonF{at + QPointF(0, -r * 1.2), at + QPointF(r * 1.2, 0), at + QPointF(0, r * 1.2),
                                at + QPointF(-r * 1.2, 0)});
        break;
    case 3:
        p.drawPolygon(
            QPolygonF{at + QPointF(0, -r * 1.2), at + QPointF(r * 1.1, r * 0.8), at + QPointF(-r * 1.1, r * 0.8)});
        break;
    default: p.drawEllipse(at, r, r); break;
    }
    p.restore();
}

// The painter's device in its drawing coordinates, with room for pens and round caps.
QRectF RecordPainter::room() const
{
    const QPaintDevice* d = p_.device();
    const QRectF all = p_.worldTransform().inverted().mapRect(QRectF(0, 0, d->width(), d->height()));
    return all.adjusted(-32, -32, 32, 32);
}

// Only the part of the line near the device is stroked: a dashed pen strokes the whole length,
// off the device too, and a line a million pixels long (a scene far out, a point just in front
// of the eye) took seconds to paint. The dashes keep their phase, as if the whole line were drawn.
void RecordPainter::line(const QLineF& l)
{
    const QRectF r = room();
    // L02's clipper, in device coordinates: the edges count as inside either way.
    const cg::ClipResult c =
        cg::clipSegment({l.x1(), l.y1()}, {l.x2(), l.y2()}, {r.left(), r.top(), r.right(), r.bottom()});
    if (!c.visible) return;
    const QLineF part(c.a.x, c.a.y, c.b.x, c.b.y);
    const double skipped = QLineF(l.p1(), part.p1()).length();
    if (skipped > 0 && p_.pen().style() != Qt::SolidLine) {
        const QPen whole = p_.pen();
        QPen pen = whole;
        pen.setDashOffset(whole.dashOffset() + skipped / (whole.widthF() > 0 ? whole.widthF() : 1.0));
        p_.setPen(pen);
        p_.drawLine(part);
        p_.setPen(whole);
    } else {
        p_.drawLine(part);
    }
    if (important_) labels_.avoid(part);
}

void RecordPainter::outline(const std::vector<cg::Vec3>& pts, const Style& s, bool markFirst)
{
    if (pts.size() < 2) return;
    // A filled region when every vertex is on screen (2D); else its edges one by one.
    QPolygonF poly;
    bool whole = proj_.fills();
    for (const auto& q : pts)
        if (auto a = proj_.point(q))
            poly << *a;
        else
            whole = false;
    p_.setPen(s.pen());
    if (whole) {
        p_.setBrush(s.fill);
        if (room().contains(poly.boundingRect())) {
            p_.drawPolygon(poly);
            if (important_)
                for (qsizetype i = 0; i < poly.size(); ++i) labels_.avoid(QLineF(poly[i], poly[(i + 1) % poly.size()]));
        } else { // reaching far off the device: the fill, then the edges only where they are seen
            p_.setPen(Qt::NoPen);
            p_.drawPolygon(poly);
            p_.setPen(s.pen());
            for (qsizetype i = 0; i < poly.size(); ++i) line(QLineF(poly[i], poly[(i + 1) % poly.size()]));
        }
    } else {
        for (std::size_t i = 0; i < pts.size(); ++i)
            if (auto l = proj_.line(pts[i], pts[(i + 1) % pts.size()])) line(*l);
    }
    if (markFirst)
        if (auto a = proj_.point(pts.front())) {
            p_.setPen(Qt::NoPen);
            p_.setBrush(s.colour);
            p_.drawEllipse(*a, kFirstVertex, kFirstVertex);
        }
}

void RecordPainter::draw(const cg::PointsRecord& r, const Style& s)
{
    const std::vector<cg::Vec3> pts = present(r);
    if (pts.empty()) return;
    // Labels keep off every line drawn, when they can (they may cross one to stay near their point).
    important_ = r.shape != cg::Shape::Labels;
    p_.save();
    p_.setBrush(Qt::NoBrush);
    switch (r.shape) {
    case cg::Shape::Polygon: outline(pts, s, true); break;
    case cg::Shape::Polygons: {
        const std::size_t g = r.group > 0 ? static_cast<std::size_t>(r.group) : pts.size();
        Style thin = s; // many outlines: thinner, unless they are what the step is about
        thin.fill = Qt::transparent;
        if (r.role != cg::Role::Subject && pts.size() > 2 * g) thin.width = std::min(s.width, 1.8);
        for (std::size_t i = 0; i + g <= pts.size(); i += g)
            outline(std::vector<cg::Vec3>(pts.begin() + static_cast<long>(i), pts.begin() + static_cast<long>(i + g)),
                    thin, false);
        break;
    }
    case cg::Shape::Polyline:
        p_.setPen(s.pen());
        for (std::size_t i = 0; i + 1 < pts.size(); ++i)
            if (auto l = proj_.line(pts[i], pts[i + 1])) line(*l);
        break;
    case cg::Shape::Segments:
    case cg::Shape::Arrows: {
        QPen pen = s.pen();
        if (r.shape == cg::Shape::Arrows) pen.setStyle(Qt::SolidLine);
        p_.setPen(pen);
        for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
            const auto l = proj_.line(pts[i], pts[i + 1]);
            if (!l) continue;
            line(*l);
            // The head only where the arrow's tip itself is seen.
            if (r.shape == cg::Shape::Arrows && proj_.point(pts[i + 1])) arrowHead(p_, l->p1(), l->p2());
        }
        break;
    }
    case cg::Shape::Markers: markers(r, s); break;
    case cg::Shape::Labels: labels(r, s); break;
    }
    p_.restore();
}

QImage pictureOf(const cg::ImageRecord& r, QRect part)
{
    if (!filled(r)) return {};
    if (part.isNull()) part = QRect(0, 0, r.width, r.height);
    QImage img(part.size(), QImage::Format_RGB32);
    for (int y = 0; y < part.height(); ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
        const std::size_t row = static_cast<std::size_t>(part.top() + y) * r.width + part.left();
        for (int x = 0; x < part.width(); ++x) line[x] = 0xff000000u | r.rgb[row + x];
    }
    return img;
}

// Only the pixels near the device are scaled, so that a deep zoom paints a few large squares and
// never an image millions of pixels wide.
void RecordPainter::image(const cg::ImageRecord& r, const QRectF& onScreen)
{
    const QRectF seen = onScreen.intersected(room());
    if (seen.isEmpty() || !filled(r)) return;
    const double pw = onScreen.width() / r.width, ph = onScreen.height() / r.height;
    const QRect part = pixelsSeen(onScreen, seen, r.width, r.height);
    p_.save();
    p_.setRenderHint(QPainter::Antialiasing, false);
    p_.setRenderHint(QPainter::SmoothPixmapTransform, false);
    p_.setClipRect(seen, Qt::IntersectClip);
    if (pw <= kLargePixel && ph <= kLargePixel) {
        p_.drawImage(QRectF(onScreen.left() + part.left() * pw, onScreen.top() + part.top() * ph, part.width() * pw,
                            part.height() * ph),
                     pictureOf(r, part));
    } else {
        for (int y = part.top(); y <= part.bottom(); ++y)
            for (int x = part.left(); x <= part.right(); ++x)
                p_.fillRect(QRectF(onScreen.left() + x * pw, onScreen.top() + y * ph, pw, ph).intersected(seen),
                            QColor::fromRgb(r.rgb[static_cast<std::size_t>(y) * r.width + x]));
    }
    p_.restore();
}

LegendEntry imageEntry(const cg::ImageRecord& r, const QString& label)
{
    // Twice the swatch's size, for a 2× export; few pixels stay squares, many are averaged.
    const QImage full = pictureOf(r);
    const QSize box(60, 32);
    const bool fewer = !full.isNull() && full.width() <= box.width() && full.height() <= box.height();
    QImage thumb = full.isNull() ? full
                                 : full.scaled(box, Qt::KeepAspectRatio,
                                               fewer ? Qt::FastTransformation : Qt::SmoothTransformation);
    return {label, cg::Shape::Polygon, {}, false, thumb};
}

void RecordPainter::drawAll(const std::vector<Drawing>& drawings)
{
    for (auto role : {cg::Role::Reference, cg::Role::Discarded, cg::Role::Ghost, cg::Role::Result, cg::Role::Subject})
        for (const Drawing& d : drawings)
            if (d.rec.role == role) draw(d.rec, d.style);
}

QList<LegendEntry> legendEntries(const std::vector<Drawing>& drawings)
{
    // Labels carry their own words on the drawing; everything else gets a line here.
    // Records of one name (the visible part of each edge) share a look and one entry; so do an
    // outline and the arrows along it (its direction), drawn in one colour under one name.
    QList<LegendEntry> entries;
    for (const Drawing& d : drawings) {
        if (d.rec.shape == cg::Shape::Labels) continue;
        const bool seen = std::any_of(entries.begin(), entries.end(), [&](const LegendEntry& e) {
            return e.label == d.label &&
                   (e.shape == d.rec.shape || (d.rec.shape == cg::Shape::Arrows && e.style.colour == d.style.colour));
        });
        if (!seen) entries.append({d.label, d.rec.shape, d.style});
    }
    return entries;
}

void RecordPainter::markers(const cg::PointsRecord& r, const Style& given)
{
    // Many points (a house's vertices) get smaller dots, so that they do not pile up.
    Style s = given;
    QFont f = font_;
    if (r.points.size() > 8) {
        s.marker = std::min(s.marker, 4.5);
        f.setPointSizeF(font_.pointSizeF() * 0.85);
    }
    f.setBold(s.bold);
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        if (!r.points[i]) continue;
        const auto at = proj_.point(*r.points[i]);
        if (!at) continue;
        marker(p_, *at, s);
        const double reach = s.marker * 1.25 + 1;
        labels_.block(QRectF(at->x() - reach, at->y() - reach, 2 * reach, 2 * reach));
        const auto& q = *r.points[i];
        const QString t = i < r.texts.size() ? text_(r.texts[i])
                          : r.dim == 2       ? QStringLiteral("(%1, %2)").arg(formatNumber(q.x), formatNumber(q.y))
                                             : QString();
        if (!t.isEmpty()) labels_.request({*at, t, f, s.colour.darker(125), reach, false});
    }
}

void RecordPainter::labels(const cg::PointsRecord& r, const Style& s)
{
    QFont f = font_;
    f.setBold(s.bold);
    const QColor c = r.role == cg::Role::Reference ? QColor(0x60, 0x60, 0x60) : s.colour.darker(115);
    for (std::size_t i = 0; i < r.points.size() && i < r.texts.size(); ++i) {
        if (!r.points[i]) continue;
        if (const auto at = proj_.point(*r.points[i])) labels_.request({*at, text_(r.texts[i]), f, c, 8, true});
    }
}

void RecordPainter::swatch(QPainter& p, cg::Shape shape, const Style& s, const QRectF& box)
{
    p.save();
    const double y = box.center().y();
    const QPointF a(box.left() + 2, y), b(box.right() - 2, y);
    switch (shape) {
    case cg::Shape::Markers: {
        Style small = s;
        small.marker = std::min(s.marker, box.height() / 2 - 1);
        marker(p, box.center(), small);
        break;
    }
    case cg::Shape::Arrows: {
        QPen pen = s.pen();
        pen.setStyle(Qt::SolidLine);
        p.setPen(pen);
        p.drawLine(a, b);
        arrowHead(p, a, b);
        break;
    }
    case cg::Shape::Polygon:
        p.setPen(s.pen());
        p.setBrush(s.fill);
        p.drawRect(QRectF(a.x() + 3, box.top() + 2, b.x() - a.x() - 3, box.height() - 4));
        p.setPen(Qt::NoPen);
        p.setBrush(s.colour);
        p.drawEllipse(QPointF(a.x() + 3, box.bottom() - 2), kFirstVertex * 0.8, kFirstVertex * 0.8);
        break;
    case cg::Shape::Polygons: // outlines, as drawn: no fill and no first vertex
        p.setPen(s.pen());
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(a.x() + 3, box.top() + 2, b.x() - a.x() - 3, box.height() - 4));
        break;
    default:
        p.setPen(s.pen());
        p.drawLine(a, b);
        break;
    }
    p.restore();
}

void drawHandleRing(QPainter& p, QPointF at, bool hot)
{
    // A thin square ring around the point, so that the mark inside it keeps its own look.
    const double r = hot ? 10 : 8.5;
    p.save();
    p.setPen(QPen(QColor(0x30, 0x30, 0x30), hot ? 2 : 1.1));
    p.setBrush(hot ? QColor(0xff, 0xe0, 0x80, 120) : QColor(Qt::transparent));
    p.drawRect(QRectF(at.x() - r, at.y() - r, 2 * r, 2 * r));
    p.restore();
}

QFont legendFont(const QFont& viewFont)
{
    QFont f = viewFont;
    f.setPointSizeF(viewFont.pointSizeF() * 0.92);
    return f;
}

namespace {
constexpr double kSwatch = 30, kSwatchGap = 8, kInset = 8, kColumnGap = 18;

struct LegendGrid {
    double entryWidth = 0, line = 0;
    int columns = 1, rows = 0;
    QSizeF size;
};

LegendGrid legendGrid(const QList<LegendEntry>& entries, const QFont& f, double maxWidth)
{
    LegendGrid g;
    if (entries.isEmpty()) return g;
    const QFontMetricsF fm(f);
    double text = 0;
    for (const LegendEntry& e : entries) text = std::max(text, fm.horizontalAdvance(e.label));
    g.entryWidth = kSwatch + kSwatchGap + text + 2;
    g.line = std::max(fm.height() + 3, 18.0);
    const int n = static_cast<int>(entries.size());
    if (maxWidth > 0)
        g.columns =
            std::clamp(static_cast<int>((maxWidth - 2 * kInset + kColumnGap) / (g.entryWidth + kColumnGap)), 1, n);
    g.rows = (n + g.columns - 1) / g.columns;
    g.columns = (n + g.rows - 1) / g.rows; // as few columns as that many rows need
    g.size = {2 * kInset + g.columns * g.entryWidth + (g.columns - 1) * kColumnGap, g.line * g.rows + 8};
    return g;
}

// An image's swatch: the picture in the swatch's box, in its own proportions, with a thin edge.
void drawThumbnail(QPainter& p, const QImage& picture, const QRectF& box)
{
    const QSizeF size = QSizeF(picture.size()).scaled(box.size(), Qt::KeepAspectRatio);
    const QRectF at(box.center() - QPointF(size.width() / 2, size.height() / 2), size);
    p.save();
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(at, picture);
    p.setPen(QPen(kReferenceColour, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(at);
    p.restore();
}
} // namespace

QSizeF legendSize(const QList<LegendEntry>& entries, const QFont& viewFont, double maxWidth)
{
    return legendGrid(entries, legendFont(viewFont), maxWidth).size;
}

QRectF drawLegend(QPainter& p, const QFont& viewFont, const QList<LegendEntry>& entries, QPointF at,
                  LabelLayout* labels, double maxWidth)
{
    if (entries.isEmpty()) return {};
    const QFont font = legendFont(viewFont);
    const QFontMetricsF fm(font);
    const LegendGrid g = legendGrid(entries, font, maxWidth);
    const QRectF box(at, g.size);
    p.save();
    p.setPen(QPen(QColor(0, 0, 0, 50), 1));
    p.setBrush(QColor(255, 255, 255, 235));
    p.drawRoundedRect(box, 6, 6);
    p.setFont(font);
    for (int i = 0; i < entries.size(); ++i) {
        const LegendEntry& e = entries[i];
        const int col = i / g.rows, row = i % g.rows;
        const double x = box.left() + kInset + col * (g.entryWidth + kColumnGap), y = box.top() + 4 + row * g.line;
        const QRectF swatchBox(x, y + g.line / 2 - 8, kSwatch, 16);
        if (!e.picture.isNull()) {
            drawThumbnail(p, e.picture, swatchBox);
        } else if (e.handle) {
            p.save();
            p.translate(swatchBox.center());
            p.scale(0.8, 0.8);
            drawHandleRing(p, {0, 0}, false);
            p.restore();
        } else {
            RecordPainter::swatch(p, e.shape, e.style, swatchBox);
        }
        const QRectF text(x + kSwatch + kSwatchGap, y + (g.line - fm.height()) / 2, fm.horizontalAdvance(e.label) + 2,
                          fm.height());
        p.setPen(QColor(0x20, 0x20, 0x20));
        // Not clipped to its box: a Thai tone mark stacked over a vowel reaches above the font's height.
        p.drawText(text, Qt::AlignLeft | Qt::AlignVCenter | Qt::TextDontClip, e.label);
        if (labels) labels->fixed(text, e.label);
    }
    p.restore();
    if (labels) labels->block(box);
    return box;
}

} // namespace cgstep
