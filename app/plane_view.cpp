#include "plane_view.hpp"

#include "number_format.hpp"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <cmath>

namespace cgstep {

namespace {

// Okabe–Ito colours: told apart by most colour-blind students, and on a washed-out projector.
const QColor kPalette[] = {QColor(0x00, 0x72, 0xB2), QColor(0x00, 0x9E, 0x73), QColor(0xCC, 0x79, 0xA7),
                           QColor(0xE6, 0x9F, 0x00), QColor(0x56, 0xB4, 0xE9), QColor(0x7A, 0x5C, 0x00)};
const QColor kReference(0x8a, 0x8a, 0x8a);
const QColor kHighlight(0xD5, 0x5E, 0x00);
const QColor kGrid(0xe4, 0xe4, 0xe4);
const QColor kAxis(0x40, 0x40, 0x40);

// The grid spacing: 1, 2 or 5 times a power of ten, at least `minPixels` apart on screen.
double niceSpacing(double pixelsPerUnit, double minPixels)
{
    const double raw = minPixels / pixelsPerUnit;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

QPointF xy(const cg::Vec3& v) { return {v.x, v.y}; }

} // namespace

PlaneView::PlaneView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::ClickFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::OpenHandCursor);
}

void PlaneView::setLessonSteps(const std::vector<cg::Step>& steps)
{
    QRectF box;
    int next = 0;
    colours_.clear();
    for (const cg::Step& s : steps)
        for (const cg::Record& r : s.records) {
            const auto* pts = std::get_if<cg::PointsRecord>(&r);
            if (!pts || pts->dim != 2) continue;
            for (const auto& q : pts->points)
                if (q) box = box.united(QRectF(xy(*q), QSizeF(0, 0)).adjusted(-1e-9, -1e-9, 1e-9, 1e-9));
            const QString name = QString::fromStdString(pts->name);
            if (pts->emphasis != cg::Emphasis::Reference && pts->emphasis != cg::Emphasis::Highlight &&
                !colours_.contains(name))
                colours_.insert(name, kPalette[next++ % std::size(kPalette)]);
        }
    // Always show the origin and axes, and never less than a unit square.
    box = box.united(QRectF(-1, -1, 2, 2));
    bounds_ = box;
    if (autoFit_) fit();
}

void PlaneView::setStep(const cg::Step* step, const LabelFor& label)
{
    drawings_.clear();
    if (step)
        for (const cg::Record& r : step->records)
            if (const auto* pts = std::get_if<cg::PointsRecord>(&r); pts && pts->dim == 2) {
                Drawing d{*pts, label(QString::fromStdString(pts->name)), colourOf(*pts)};
                drawings_.push_back(std::move(d));
            }
    update();
}

QColor PlaneView::colourOf(const cg::PointsRecord& rec) const
{
    if (rec.emphasis == cg::Emphasis::Reference) return kReference;
    if (rec.emphasis == cg::Emphasis::Highlight) return kHighlight;
    return colours_.value(QString::fromStdString(rec.name), kPalette[0]);
}

void PlaneView::fit()
{
    autoFit_ = true;
    const QRectF b = bounds_.marginsAdded(QMarginsF(bounds_.width() * 0.08, bounds_.height() * 0.08,
                                                    bounds_.width() * 0.08, bounds_.height() * 0.08));
    // Leave the top-left corner free for the legend.
    const double w = std::max(50, width() - 40), h = std::max(50, height() - 60);
    scale_ = std::min(w / b.width(), h / b.height());
    centre_ = b.center() + QPointF(-18 / scale_, 18 / scale_);
    update();
}

void PlaneView::zoomBy(double factor) { zoomAbout(factor, rect().center()); }

void PlaneView::zoomAbout(double factor, QPointF screen)
{
    const QPointF before = toWorld(screen);
    scale_ = std::clamp(scale_ * factor, 1e-3, 1e6);
    const QPointF after = toWorld(screen);
    centre_ += before - after;
    autoFit_ = false;
    update();
}

QPointF PlaneView::toScreen(QPointF w) const
{
    return {width() / 2.0 + (w.x() - centre_.x()) * scale_, height() / 2.0 - (w.y() - centre_.y()) * scale_};
}

QPointF PlaneView::toWorld(QPointF s) const
{
    return {centre_.x() + (s.x() - width() / 2.0) / scale_, centre_.y() - (s.y() - height() / 2.0) / scale_};
}

QRectF PlaneView::visibleWorld() const
{
    const QPointF a = toWorld(QPointF(0, height())), b = toWorld(QPointF(width(), 0));
    return QRectF(a, b).normalized();
}

void PlaneView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    p.setRenderHint(QPainter::Antialiasing);
    drawGrid(p);
    // Reference drawings under the others; highlights on top.
    for (auto emphasis : {cg::Emphasis::Reference, cg::Emphasis::Intermediate, cg::Emphasis::Result,
                          cg::Emphasis::Highlight})
        for (const Drawing& d : drawings_)
            if (d.rec.emphasis == emphasis) drawRecord(p, d);
    drawLegend(p);
    drawCursorReadout(p);
    if (!painted_) {
        painted_ = true;
        emit firstFramePainted();
    }
}

void PlaneView::drawGrid(QPainter& p) const
{
    const QRectF w = visibleWorld();
    const double step = niceSpacing(scale_, 48);
    QFont small = font();
    small.setPointSizeF(font().pointSizeF() * 0.85);
    p.setFont(small);
    const QFontMetricsF fm(small);

    // Lines, then the two axes over them.
    p.setPen(QPen(kGrid, 1));
    for (double x = std::ceil(w.left() / step) * step; x <= w.right(); x += step)
        p.drawLine(QPointF(toScreen({x, 0}).x(), 0), QPointF(toScreen({x, 0}).x(), height()));
    for (double y = std::ceil(w.top() / step) * step; y <= w.bottom(); y += step)
        p.drawLine(QPointF(0, toScreen({0, y}).y()), QPointF(width(), toScreen({0, y}).y()));

    // Axes where they are, or pinned to the edge when the origin is off screen, so numbers stay.
    const QPointF o = toScreen({0, 0});
    const double ax = std::clamp(o.x(), 0.0, double(width() - 1));
    const double ay = std::clamp(o.y(), 0.0, double(height() - 1));
    p.setPen(QPen(kAxis, 1.4));
    p.drawLine(QPointF(0, ay), QPointF(width(), ay));
    p.drawLine(QPointF(ax, 0), QPointF(ax, height()));

    p.setPen(kAxis);
    for (double x = std::ceil(w.left() / step) * step; x <= w.right(); x += step) {
        if (std::abs(x) < step * 1e-6) continue;
        const double sx = toScreen({x, 0}).x();
        p.drawLine(QPointF(sx, ay - 3), QPointF(sx, ay + 3));
        const QString t = formatNumber(x, 6);
        const double ty = ay + fm.ascent() + 4 > height() - 2 ? ay - 6 : ay + fm.ascent() + 4;
        p.drawText(QPointF(sx - fm.horizontalAdvance(t) / 2, ty), t);
    }
    for (double y = std::ceil(w.top() / step) * step; y <= w.bottom(); y += step) {
        if (std::abs(y) < step * 1e-6) continue;
        const double sy = toScreen({0, y}).y();
        p.drawLine(QPointF(ax - 3, sy), QPointF(ax + 3, sy));
        const QString t = formatNumber(y, 6);
        const double tx = ax - fm.horizontalAdvance(t) - 6 < 2 ? ax + 6 : ax - fm.horizontalAdvance(t) - 6;
        p.drawText(QPointF(tx, sy + fm.ascent() / 2 - 1), t);
    }
    QFont axisFont = small;
    axisFont.setItalic(true);
    axisFont.setBold(true);
    p.setFont(axisFont);
    p.drawText(QPointF(width() - 16, ay - 6), QStringLiteral("x"));
    p.drawText(QPointF(ax + 8, 14), QStringLiteral("y"));
    if (o.x() >= 0 && o.x() < width() && o.y() >= 0 && o.y() < height())
        p.drawText(QPointF(o.x() - 12, o.y() + 14), QStringLiteral("0"));
}

void PlaneView::drawRecord(QPainter& p, const Drawing& d) const
{
    const cg::PointsRecord& r = d.rec;
    std::vector<QPointF> pts;
    for (const auto& q : r.points)
        if (q) pts.push_back(toScreen(xy(*q)));
    if (pts.empty()) return;

    QPen pen(d.colour, 2.6);
    QColor fill = d.colour;
    fill.setAlpha(44);
    switch (r.emphasis) {
    case cg::Emphasis::Reference:
        pen = QPen(kReference, 1.6, Qt::DashLine);
        fill = QColor(0, 0, 0, 14);
        break;
    case cg::Emphasis::Intermediate:
        pen = QPen(d.colour, 1.8, Qt::DashLine);
        fill = Qt::transparent;
        break;
    default: break;
    }
    pen.setJoinStyle(Qt::RoundJoin);

    auto outline = [&](std::size_t from, std::size_t n, bool markFirst) {
        QPolygonF poly;
        for (std::size_t i = from; i < from + n && i < pts.size(); ++i) poly << pts[i];
        p.setPen(pen);
        p.setBrush(fill);
        p.drawPolygon(poly);
        if (markFirst && !poly.isEmpty()) {
            p.setPen(Qt::NoPen);
            p.setBrush(pen.color());
            p.drawEllipse(poly.first(), 4.2, 4.2);
        }
    };

    switch (r.shape) {
    case cg::Shape::Polygon:
        outline(0, pts.size(), true);
        break;
    case cg::Shape::Polygons: {
        const std::size_t g = r.group > 0 ? static_cast<std::size_t>(r.group) : pts.size();
        fill = Qt::transparent;
        pen.setWidthF(1.6);
        for (std::size_t i = 0; i + g <= pts.size(); i += g) outline(i, g, false);
        break;
    }
    case cg::Shape::Polyline: {
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawPolyline(pts.data(), static_cast<int>(pts.size()));
        break;
    }
    case cg::Shape::Markers: {
        QFont f = font();
        f.setPointSizeF(font().pointSizeF() * 0.9);
        p.setFont(f);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            p.setPen(QPen(Qt::white, 1.5));
            p.setBrush(pen.color());
            p.drawEllipse(pts[i], 6, 6);
            const auto& q = *r.points[i];
            p.setPen(pen.color().darker(130));
            p.drawText(pts[i] + QPointF(9, -8),
                       QStringLiteral("(%1, %2)").arg(formatNumber(q.x, 3), formatNumber(q.y, 3)));
        }
        break;
    }
    case cg::Shape::Arrows: {
        pen.setStyle(Qt::SolidLine);
        p.setPen(pen);
        p.setBrush(pen.color());
        for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
            const QPointF a = pts[i], b = pts[i + 1];
            p.drawLine(a, b);
            const QPointF dir = b - a;
            const double len = std::hypot(dir.x(), dir.y());
            if (len < 1) continue;
            const QPointF u = dir / len, n(-u.y(), u.x());
            p.drawPolygon(QPolygonF{b, b - 12 * u + 5 * n, b - 12 * u - 5 * n});
        }
        break;
    }
    }
}

void PlaneView::drawLegend(QPainter& p) const
{
    if (drawings_.empty()) return;
    const QFontMetricsF fm(font());
    double w = 0;
    for (const Drawing& d : drawings_) w = std::max(w, fm.horizontalAdvance(d.label));
    const double line = fm.height() + 4;
    const QRectF box(10, 10, w + 46, line * static_cast<double>(drawings_.size()) + 10);
    p.setPen(QPen(QColor(0, 0, 0, 40), 1));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 6, 6);
    double y = box.top() + 5;
    p.setFont(font());
    for (const Drawing& d : drawings_) {
        const QRectF swatch(box.left() + 10, y + line / 2 - 6, 22, 12);
        if (d.rec.shape == cg::Shape::Markers) {
            p.setPen(Qt::NoPen);
            p.setBrush(d.colour);
            p.drawEllipse(swatch.center(), 5, 5);
        } else {
            QPen pen(d.colour, d.rec.emphasis == cg::Emphasis::Result ? 2.6 : 1.8,
                     d.rec.emphasis == cg::Emphasis::Reference || d.rec.emphasis == cg::Emphasis::Intermediate
                         ? Qt::DashLine : Qt::SolidLine);
            p.setPen(pen);
            p.setBrush(Qt::NoBrush);
            p.drawLine(QPointF(swatch.left(), swatch.center().y()), QPointF(swatch.right(), swatch.center().y()));
        }
        p.setPen(QColor(0x20, 0x20, 0x20));
        p.drawText(QPointF(swatch.right() + 8, y + (line + fm.ascent() - fm.descent()) / 2), d.label);
        y += line;
    }
}

void PlaneView::drawCursorReadout(QPainter& p) const
{
    if (!rect().contains(cursor_.toPoint())) return;
    const QPointF w = toWorld(cursor_);
    const QString t = QStringLiteral("(%1, %2)").arg(formatNumber(w.x(), 2), formatNumber(w.y(), 2));
    const QFontMetricsF fm(font());
    const QRectF box(width() - fm.horizontalAdvance(t) - 20, height() - fm.height() - 14,
                     fm.horizontalAdvance(t) + 12, fm.height() + 6);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 220));
    p.drawRoundedRect(box, 4, 4);
    p.setPen(QColor(0x30, 0x30, 0x30));
    p.drawText(box, Qt::AlignCenter, t);
}

void PlaneView::resizeEvent(QResizeEvent*)
{
    if (autoFit_) fit();
}

void PlaneView::wheelEvent(QWheelEvent* e)
{
    const double steps = e->angleDelta().y() / 120.0;
    if (steps != 0) zoomAbout(std::pow(1.15, steps), e->position());
    e->accept();
}

void PlaneView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
        dragging_ = true;
        dragFrom_ = e->position();
        setCursor(Qt::ClosedHandCursor);
    }
}

void PlaneView::mouseMoveEvent(QMouseEvent* e)
{
    cursor_ = e->position();
    if (dragging_) {
        const QPointF d = e->position() - dragFrom_;
        centre_ -= QPointF(d.x() / scale_, -d.y() / scale_);
        dragFrom_ = e->position();
        autoFit_ = false;
    }
    update();
}

void PlaneView::mouseReleaseEvent(QMouseEvent*)
{
    dragging_ = false;
    setCursor(Qt::OpenHandCursor);
}

void PlaneView::mouseDoubleClickEvent(QMouseEvent*) { fit(); }

void PlaneView::leaveEvent(QEvent*)
{
    cursor_ = {-1, -1};
    update();
}

void PlaneView::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::FontChange) update();
    QWidget::changeEvent(e);
}

} // namespace cgstep
