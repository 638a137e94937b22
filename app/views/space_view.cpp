#include "views/space_view.hpp"

#include "transforms/transform3d.hpp"
#include "transforms/viewing.hpp"
#include "views/drawing_style.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace cgstep {

namespace {
constexpr double kDistance = 3.2; // camera distance in scene radii
}

SpaceView::SpaceView(QWidget* parent) : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::OpenHandCursor);
    setFocusPolicy(Qt::ClickFocus);
    updateCamera();
}

void SpaceView::setLessonSteps(const std::vector<cg::Step>& steps)
{
    colours_ = assignColours(steps);
    // One bounding sphere over the whole lesson, so that the scene does not jump between steps.
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    bool any = false;
    for (const cg::Step& s : steps)
        for (const cg::Record& r : s.records)
            if (const auto* p = std::get_if<cg::PointsRecord>(&r); p && p->dim == 3 && !p->table)
                for (const auto& q : p->points)
                    if (q) {
                        const double v[3] = {q->x, q->y, q->z};
                        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
                        any = true;
                    }
    if (!any) return;
    centre_ = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    radius_ = std::max(1.0, 0.5 * std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
    updateCamera();
}

void SpaceView::setStep(const cg::Step* step, const LabelFor& label)
{
    drawings_.clear();
    if (step)
        for (const cg::Record& r : step->records)
            if (const auto* p = std::get_if<cg::PointsRecord>(&r); p && p->dim == 3 && !p->table)
                drawings_.push_back(
                    {*p, label(QString::fromStdString(p->name)), colourFor(colours_, p->name, p->emphasis)});
    update();
}

void SpaceView::resetCamera()
{
    theta_ = kTheta;
    phi_ = kPhi;
    zoom_ = 1;
    updateCamera();
}

void SpaceView::setCamera(double thetaDeg, double phiDeg)
{
    theta_ = thetaDeg;
    phi_ = std::clamp(phiDeg, 1.0, 179.0);
    updateCamera();
}

void SpaceView::updateCamera()
{
    camera_ = cg::eyeFromWorld(theta_, phi_, kDistance * radius_).T;
    update();
}

cg::Vec3 SpaceView::toEye(const cg::Vec3& w) const
{
    return cg::apply(cg::Vec3{w.x - centre_.x, w.y - centre_.y, w.z - centre_.z}, camera_);
}

QPointF SpaceView::toPixels(const cg::Vec3& e) const
{
    // The scene's sphere fills most of the smaller side: f·r/D ≈ 0.45·min(w, h).
    const double f = zoom_ * 0.48 * std::min(width(), height()) * kDistance;
    return {width() / 2.0 + f * e.x / e.z, height() / 2.0 - f * e.y / e.z};
}

void SpaceView::drawLine(QPainter& p, cg::Vec3 a, cg::Vec3 b) const
{
    const auto cut = cg::clipNear(toEye(a), toEye(b), 0.05 * radius_);
    if (cut) p.drawLine(toPixels(cut->first), toPixels(cut->second));
}

void SpaceView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(0xfb, 0xfb, 0xfd));
    p.setRenderHint(QPainter::Antialiasing);
    drawGround(p);
    for (auto emphasis :
         {cg::Emphasis::Reference, cg::Emphasis::Intermediate, cg::Emphasis::Result, cg::Emphasis::Highlight})
        for (const Drawing& d : drawings_)
            if (d.rec.emphasis == emphasis) drawRecord(p, d);
    QList<LegendEntry> entries;
    for (const Drawing& d : drawings_)
        if (d.rec.shape != cg::Shape::Labels)
            entries.append({d.label, d.colour, d.rec.emphasis, d.rec.shape == cg::Shape::Markers});
    drawLegend(p, font(), entries);
    // Where the camera is, for a teacher who wants the same view again.
    p.setPen(QColor(0x70, 0x70, 0x70));
    p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignRight | Qt::AlignBottom,
               QStringLiteral("\u03b8 %1\u00b0  \u03c6 %2\u00b0").arg(std::lround(theta_)).arg(std::lround(phi_)));
}

void SpaceView::drawGround(QPainter& p) const
{
    // A faint grid on the XY plane about the origin, for a sense of up and of depth: lines one
    // unit apart (or 2, 5, 10 when the scene is large), over about half the scene's size.
    const double step = radius_ < 12 ? 1 : radius_ < 30 ? 2 : radius_ < 60 ? 5 : 10;
    const int n = static_cast<int>(std::ceil(0.6 * radius_ / step));
    p.setPen(QPen(QColor(0xe4, 0xe4, 0xea), 1));
    for (int i = -n; i <= n; ++i) {
        drawLine(p, {i * step, -n * step, 0}, {i * step, n * step, 0});
        drawLine(p, {-n * step, i * step, 0}, {n * step, i * step, 0});
    }
}

void SpaceView::drawRecord(QPainter& p, const Drawing& d) const
{
    const cg::PointsRecord& r = d.rec;
    QPen pen = penFor(r.emphasis, d.colour);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    std::vector<cg::Vec3> pts;
    for (const auto& q : r.points)
        if (q) pts.push_back(*q);
    switch (r.shape) {
    case cg::Shape::Segments:
    case cg::Shape::Arrows:
        for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
            drawLine(p, pts[i], pts[i + 1]);
            if (r.shape != cg::Shape::Arrows) continue;
            const cg::Vec3 ea = toEye(pts[i]), eb = toEye(pts[i + 1]);
            if (ea.z <= 0.05 * radius_ || eb.z <= 0.05 * radius_) continue;
            drawArrowHead(p, toPixels(ea), toPixels(eb));
        }
        break;
    case cg::Shape::Polygon:
    case cg::Shape::Polyline: {
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) drawLine(p, pts[i], pts[i + 1]);
        if (r.shape == cg::Shape::Polygon && pts.size() > 2) drawLine(p, pts.back(), pts.front());
        break;
    }
    case cg::Shape::Polygons: {
        const std::size_t g = r.group > 0 ? static_cast<std::size_t>(r.group) : pts.size();
        for (std::size_t s = 0; s + g <= pts.size(); s += g)
            for (std::size_t i = 0; i < g; ++i) drawLine(p, pts[s + i], pts[s + (i + 1) % g]);
        break;
    }
    case cg::Shape::Markers:
    case cg::Shape::Labels: {
        QFont f = font();
        f.setBold(r.shape == cg::Shape::Labels || r.emphasis == cg::Emphasis::Highlight);
        p.setFont(f);
        std::size_t k = 0;
        for (std::size_t i = 0; i < r.points.size(); ++i) {
            if (!r.points[i]) continue;
            const cg::Vec3 e = toEye(pts[k++]);
            if (e.z <= 0.05 * radius_) continue;
            const QPointF at = toPixels(e);
            const QString text = i < r.texts.size() ? QString::fromStdString(r.texts[i]) : QString();
            if (r.shape == cg::Shape::Markers) {
                p.setPen(QPen(Qt::white, 1.5));
                p.setBrush(pen.color());
                p.drawEllipse(at, 5.5, 5.5);
                p.setPen(pen.color().darker(130));
                p.drawText(at + QPointF(8, -7), text);
            } else {
                p.setPen(pen.color().darker(r.emphasis == cg::Emphasis::Reference ? 160 : 110));
                p.drawText(QRectF(at.x() - 40, at.y() - 12, 80, 24), Qt::AlignCenter, text);
            }
        }
        break;
    }
    }
}

void SpaceView::mousePressEvent(QMouseEvent* e)
{
    dragging_ = true;
    last_ = e->position();
    setCursor(Qt::ClosedHandCursor);
}

void SpaceView::mouseMoveEvent(QMouseEvent* e)
{
    if (!dragging_) return;
    const QPointF d = e->position() - last_;
    last_ = e->position();
    // A drag to the right turns the scene to the right: the camera goes the other way round.
    theta_ = std::fmod(theta_ - 0.4 * d.x(), 360.0);
    phi_ = std::clamp(phi_ - 0.4 * d.y(), 1.0, 179.0);
    updateCamera();
}

void SpaceView::mouseReleaseEvent(QMouseEvent*)
{
    dragging_ = false;
    setCursor(Qt::OpenHandCursor);
}

void SpaceView::mouseDoubleClickEvent(QMouseEvent*) { resetCamera(); }

void SpaceView::wheelEvent(QWheelEvent* e)
{
    zoom_ = std::clamp(zoom_ * std::pow(1.15, e->angleDelta().y() / 120.0), 0.2, 8.0);
    update();
    e->accept();
}

} // namespace cgstep
