#include "views/plane_view.hpp"

#include "session/number_format.hpp"
#include "views/drawing_style.hpp"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <cmath>

namespace cgstep {

namespace {

const QColor kHighlight = kHighlightColour;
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
    QHash<QString, QRectF> boxes;
    for (const cg::Step& s : steps) {
        QRectF& box = boxes[QString::fromStdString(s.options.frame)];
        for (const cg::Record& r : s.records) {
            const auto* pts = std::get_if<cg::PointsRecord>(&r);
            if (!pts || pts->dim != 2) continue;
            // A step that names a record to fit (the screen's edge) fits that alone.
            if (!s.options.fitRecord.empty() && pts->name != s.options.fitRecord) continue;
            for (const auto& q : pts->points)
                if (q) box = box.united(QRectF(q->x, q->y, 0, 0).adjusted(-1e-9, -1e-9, 1e-9, 1e-9));
        }
    }
    // Always show the origin and axes, and never less than a unit square.
    for (QRectF& box : boxes) box = box.united(QRectF(-1, -1, 2, 2));
    bounds_ = boxes;
    colours_ = assignColours(steps);
    if (autoFit_ && drag_ == Drag::None) fit();
}

void PlaneView::setStep(const cg::Step* step, const LabelFor& label)
{
    drawings_.clear();
    const cg::StepOptions before = options_;
    options_ = step ? step->options : cg::StepOptions{};
    if (step)
        for (const cg::Record& r : step->records) {
            if (const auto* pts = std::get_if<cg::PointsRecord>(&r); pts && pts->dim == 2) {
                drawings_.push_back({*pts, label(QString::fromStdString(pts->name)), colourOf(*pts)});
            } else if (const auto* seg = std::get_if<cg::SegmentRecord>(&r); seg && seg->visible) {
                // The visible part of a clipped segment, drawn as the step's result.
                cg::PointsRecord p{seg->name, 2, {}, cg::Shape::Segments, cg::Emphasis::Result};
                p.points = {cg::Vec3{seg->a.x, seg->a.y, 0}, cg::Vec3{seg->b.x, seg->b.y, 0}};
                drawings_.push_back({p, label(QString::fromStdString(seg->name)), colourOf(p)});
            }
        }
    const QString frame = QString::fromStdString(options_.frame);
    if (frame != frame_ || before.yDown != options_.yDown) {
        frame_ = frame;
        if (drag_ == Drag::None) fit();
    }
    update();
}

void PlaneView::setHandles(std::vector<cg::Handle> handles)
{
    handles_ = std::move(handles);
    update();
}

QColor PlaneView::colourOf(const cg::PointsRecord& rec) const { return colourFor(colours_, rec.name, rec.emphasis); }

void PlaneView::fit()
{
    autoFit_ = true;
    const QRectF bounds = bounds_.value(frame_, QRectF(-5, -5, 10, 10));
    const QRectF b = bounds.marginsAdded(
        QMarginsF(bounds.width() * 0.08, bounds.height() * 0.08, bounds.width() * 0.08, bounds.height() * 0.08));
    // Leave the top-left corner free for the legend.
    const double w = std::max(50, width() - 40), h = std::max(50, height() - 60);
    scale_ = std::min(w / b.width(), h / b.height());
    centre_ = b.center() + QPointF(-18 / scale_, (options_.yDown ? -18 : 18) / scale_);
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
    const double dy = (w.y() - centre_.y()) * scale_;
    return {width() / 2.0 + (w.x() - centre_.x()) * scale_, height() / 2.0 + (options_.yDown ? dy : -dy)};
}

QPointF PlaneView::toWorld(QPointF s) const
{
    const double dy = (s.y() - height() / 2.0) / scale_;
    return {centre_.x() + (s.x() - width() / 2.0) / scale_, centre_.y() + (options_.yDown ? dy : -dy)};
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
    for (auto emphasis :
         {cg::Emphasis::Reference, cg::Emphasis::Intermediate, cg::Emphasis::Result, cg::Emphasis::Highlight})
        for (const Drawing& d : drawings_)
            if (d.rec.emphasis == emphasis) drawRecord(p, d);
    drawHandles(p);
    if (drag_ == Drag::Rectangle) {
        p.setPen(QPen(kHighlight, 1.5, Qt::DashLine));
        p.setBrush(QColor(0xD5, 0x5E, 0x00, 24));
        p.drawRect(QRectF(dragFrom_, dragNow_).normalized());
    }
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
    p.drawText(QPointF(ax + 8, options_.yDown ? height() - 8 : 14), QStringLiteral("y"));
    if (o.x() >= 0 && o.x() < width() && o.y() >= 0 && o.y() < height())
        p.drawText(QPointF(o.x() - 12, o.y() + 14), QStringLiteral("0"));
}

void PlaneView::drawRecord(QPainter& p, const Drawing& d) const
{
    const cg::PointsRecord& r = d.rec;
    std::vector<QPointF> pts;
    for (const auto& q : r.points)
        if (q) {
            // A point just in front of the eye projects very far out; keep the painter's numbers sane.
            const QPointF s = toScreen(xy(*q));
            pts.push_back({std::clamp(s.x(), -1e6, 1e6), std::clamp(s.y(), -1e6, 1e6)});
        }
    if (pts.empty()) return;

    QPen pen = penFor(r.emphasis, d.colour);
    QColor fill = d.colour;
    fill.setAlpha(44);
    if (r.emphasis == cg::Emphasis::Reference) fill = QColor(0, 0, 0, 14);
    // Stages on the way and highlighted outlines (a window, a viewport) are lines, not shapes.
    if (r.emphasis == cg::Emphasis::Intermediate || r.emphasis == cg::Emphasis::Highlight) fill = Qt::transparent;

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
    case cg::Shape::Polygon: outline(0, pts.size(), true); break;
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
        std::size_t k = 0;
        for (std::size_t i = 0; i < r.points.size(); ++i) {
            if (!r.points[i]) continue;
            const QPointF at = pts[k++];
            p.setPen(QPen(Qt::white, 1.5));
            p.setBrush(pen.color());
            p.drawEllipse(at, 6, 6);
            const auto& q = *r.points[i];
            p.setPen(pen.color().darker(130));
            p.drawText(at + QPointF(9, -8),
                       i < r.texts.size() ? QString::fromStdString(r.texts[i])
                                          : QStringLiteral("(%1, %2)").arg(formatNumber(q.x, 3), formatNumber(q.y, 3)));
        }
        break;
    }
    case cg::Shape::Labels: {
        QFont f = font();
        f.setBold(r.emphasis != cg::Emphasis::Reference);
        f.setFamilies({QStringLiteral("DejaVu Sans Mono")});
        p.setFont(f);
        p.setPen(r.emphasis == cg::Emphasis::Reference ? QColor(0x70, 0x70, 0x70) : pen.color());
        const QFontMetricsF fm(f);
        std::size_t k = 0;
        for (std::size_t i = 0; i < r.points.size(); ++i) {
            if (!r.points[i]) continue;
            const QPointF at = pts[k++];
            const QString t = i < r.texts.size() ? QString::fromStdString(r.texts[i]) : QString();
            const QRectF box(at.x() - fm.horizontalAdvance(t) / 2 - 3, at.y() - fm.height() / 2,
                             fm.horizontalAdvance(t) + 6, fm.height());
            p.fillRect(box, QColor(255, 255, 255, 200));
            p.drawText(box, Qt::AlignCenter, t);
        }
        break;
    }
    case cg::Shape::Segments: {
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        for (std::size_t i = 0; i + 1 < pts.size(); i += 2) p.drawLine(pts[i], pts[i + 1]);
        break;
    }
    case cg::Shape::Arrows: {
        pen.setStyle(Qt::SolidLine);
        p.setPen(pen);
        for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
            p.drawLine(pts[i], pts[i + 1]);
            drawArrowHead(p, pts[i], pts[i + 1]);
        }
        break;
    }
    }
}

void PlaneView::drawLegend(QPainter& p) const
{
    // Labels carry their own words on the drawing; everything else gets a line here.
    QList<LegendEntry> entries;
    for (const Drawing& d : drawings_)
        if (d.rec.shape != cg::Shape::Labels)
            entries.append({d.label, d.colour, d.rec.emphasis, d.rec.shape == cg::Shape::Markers});
    cgstep::drawLegend(p, font(), entries);
}

void PlaneView::drawCursorReadout(QPainter& p) const
{
    if (!rect().contains(cursor_.toPoint())) return;
    const QPointF w = toWorld(cursor_);
    const QString t = QStringLiteral("(%1, %2)").arg(formatNumber(w.x(), 2), formatNumber(w.y(), 2));
    const QFontMetricsF fm(font());
    const QRectF box(width() - fm.horizontalAdvance(t) - 20, height() - fm.height() - 14, fm.horizontalAdvance(t) + 12,
                     fm.height() + 6);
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

int PlaneView::handleAt(QPointF screen) const
{
    if (!options_.dragHandles) return -1;
    int best = -1;
    double bestDist = 10; // pixels
    for (std::size_t i = 0; i < handles_.size(); ++i) {
        const QPointF d = toScreen({handles_[i].at.x, handles_[i].at.y}) - screen;
        const double dist = std::hypot(d.x(), d.y());
        if (dist < bestDist) {
            bestDist = dist;
            best = static_cast<int>(i);
        }
    }
    return best;
}

void PlaneView::updateCursor(QPointF screen)
{
    if (drag_ == Drag::Pan)
        setCursor(Qt::ClosedHandCursor);
    else if (drag_ == Drag::Handle || handleAt(screen) >= 0)
        setCursor(Qt::SizeAllCursor);
    else if (options_.rubberBand)
        setCursor(Qt::CrossCursor);
    else
        setCursor(Qt::OpenHandCursor);
}

void PlaneView::mousePressEvent(QMouseEvent* e)
{
    dragFrom_ = dragNow_ = e->position();
    if (e->button() == Qt::LeftButton && (dragHandle_ = handleAt(e->position())) >= 0)
        drag_ = Drag::Handle;
    else if (e->button() == Qt::LeftButton && options_.rubberBand && !(e->modifiers() & Qt::ControlModifier))
        drag_ = Drag::Rectangle; // Ctrl+drag still pans
    else if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton || e->button() == Qt::RightButton)
        drag_ = Drag::Pan;
    updateCursor(e->position());
}

void PlaneView::mouseMoveEvent(QMouseEvent* e)
{
    cursor_ = e->position();
    switch (drag_) {
    case Drag::Pan: {
        const QPointF d = e->position() - dragNow_;
        centre_ -= QPointF(d.x() / scale_, (options_.yDown ? d.y() : -d.y()) / scale_);
        autoFit_ = false;
        break;
    }
    case Drag::Handle:
        if (dragHandle_ >= 0 && dragHandle_ < static_cast<int>(handles_.size())) {
            const QPointF w = toWorld(e->position());
            emit handleDragged(QString::fromStdString(handles_[static_cast<std::size_t>(dragHandle_)].id), w);
        }
        break;
    case Drag::Rectangle:
    case Drag::None: hoverHandle_ = handleAt(e->position()); break;
    }
    dragNow_ = e->position();
    updateCursor(e->position());
    update();
}

void PlaneView::mouseReleaseEvent(QMouseEvent* e)
{
    if (drag_ == Drag::Rectangle) {
        const QRectF px = QRectF(dragFrom_, e->position()).normalized();
        drag_ = Drag::None;
        if (px.width() > 6 && px.height() > 6)
            emit rectangleDragged(QRectF(toWorld(px.topLeft()), toWorld(px.bottomRight())).normalized());
    }
    drag_ = Drag::None;
    dragHandle_ = -1;
    updateCursor(e->position());
    update();
}

void PlaneView::drawHandles(QPainter& p) const
{
    if (!options_.dragHandles) return;
    for (std::size_t i = 0; i < handles_.size(); ++i) {
        const QPointF at = toScreen({handles_[i].at.x, handles_[i].at.y});
        const bool hot = static_cast<int>(i) == hoverHandle_ || static_cast<int>(i) == dragHandle_;
        p.setPen(QPen(QColor(0x30, 0x30, 0x30), hot ? 2 : 1.2));
        p.setBrush(hot ? QColor(0xff, 0xe0, 0x80) : QColor(255, 255, 255, 230));
        const double r = hot ? 5.5 : 4;
        p.drawRect(QRectF(at.x() - r, at.y() - r, 2 * r, 2 * r));
    }
}

void PlaneView::mouseDoubleClickEvent(QMouseEvent*) { fit(); }

void PlaneView::leaveEvent(QEvent*)
{
    cursor_ = {-1, -1};
    update();
}

} // namespace cgstep
