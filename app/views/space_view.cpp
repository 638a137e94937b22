#include "views/space_view.hpp"

#include "session/number_format.hpp"
#include "transforms/transform3d.hpp"
#include "transforms/viewing.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace cgstep {

namespace {
constexpr double kDistance = 3.2; // camera distance in scene radii
constexpr double kMargin = 16;

class SpaceProjection : public Projection {
public:
    explicit SpaceProjection(const SpaceView& v) : v_(v) {}
    std::optional<QPointF> point(const cg::Vec3& p) const override
    {
        const cg::Vec3 e = v_.toEye(p);
        if (e.z <= v_.nearPlane()) return std::nullopt;
        return v_.toPixels(e);
    }
    std::optional<QLineF> line(const cg::Vec3& a, const cg::Vec3& b) const override
    {
        const auto cut = cg::clipNear(v_.toEye(a), v_.toEye(b), v_.nearPlane());
        if (!cut) return std::nullopt;
        return QLineF(v_.toPixels(cut->first), v_.toPixels(cut->second));
    }
    bool fills() const override { return false; }

private:
    const SpaceView& v_;
};
} // namespace

SpaceView::SpaceView(QWidget* parent) : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::OpenHandCursor);
    setFocusPolicy(Qt::ClickFocus);
    updateCamera();
}

void SpaceView::setLessonSteps(const std::vector<cg::Step>& steps, const StepLabelFor&)
{
    palette_.assign(steps);
    // One bounding box over the whole lesson, so that the scene does not jump between steps
    // (and, while a sweep holds it, over every run of the sweep).
    if (!held_) lessonPoints_.clear();
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const cg::Vec3& q : lessonPoints_) {
        const double v[3] = {q.x, q.y, q.z};
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
    }
    for (const cg::Step& s : steps)
        for (const cg::Record& r : s.records)
            if (const auto* p = std::get_if<cg::PointsRecord>(&r); p && p->dim == 3 && !p->table)
                for (const auto& q : p->points)
                    if (q) {
                        lessonPoints_.push_back(*q);
                        const double v[3] = {q->x, q->y, q->z};
                        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
                    }
    if (lessonPoints_.empty()) return;
    centre_ = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    radius_ = std::max(1.0, 0.5 * std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
    updateCamera();
}

void SpaceView::setStep(const cg::Step* step, const LabelFor& label)
{
    drawings_.clear();
    label_ = label;
    if (step) {
        const std::vector<Style> styles = palette_.stepStyles(*step);
        std::size_t k = 0;
        for (const cg::Record& r : step->records)
            if (const auto* p = std::get_if<cg::PointsRecord>(&r)) {
                if (p->dim == 3 && !p->table) drawings_.push_back({*p, label(QString::fromStdString(p->name)), styles[k]});
                ++k;
            }
    }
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

cg::Vec3 SpaceView::toEye(const cg::Vec3& w) const { return cg::apply(w - centre_, camera_); }

QPointF SpaceView::toPixels(const cg::Vec3& e) const
{
    const double f = zoom_ * fit_;
    return {width() / 2.0 + offset_.x() + f * e.x / e.z, height() / 2.0 + offset_.y() - f * e.y / e.z};
}

// The lesson's points as the camera sees them, fitted into the widget with the legend's corner
// left free: beside the scene (a column) or above it (a row), whichever leaves it larger.
void SpaceView::fitToView(const QList<LegendEntry>& entries)
{
    const QSizeF legend = legendSize(entries, font()), wide = legendSize(entries, font(), width() - 2 * kMargin);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const cg::Vec3& w : lessonPoints_) {
        const cg::Vec3 e = toEye(w);
        if (e.z <= nearPlane()) continue;
        x0 = std::min(x0, e.x / e.z), x1 = std::max(x1, e.x / e.z);
        y0 = std::min(y0, e.y / e.z), y1 = std::max(y1, e.y / e.z);
    }
    if (x0 > x1) x0 = -1, x1 = 1, y0 = -1, y1 = 1;
    const double bw = std::max(x1 - x0, 1e-6), bh = std::max(y1 - y0, 1e-6);
    const double W = width(), H = height(), lw = legend.width(), lh = wide.height();
    const double col = std::min((W - lw - 3 * kMargin) / bw, (H - 2 * kMargin) / bh);
    const double row = std::min((W - 2 * kMargin) / bw, (H - lh - 3 * kMargin - 18) / bh);
    QRectF area;
    const bool column = legendBeside(col, row);
    legendWidth_ = column ? 0 : W - 2 * kMargin;
    if (column) {
        fit_ = std::max(col, 1.0);
        area = QRectF(lw + 2 * kMargin, kMargin, W - lw - 3 * kMargin, H - 2 * kMargin);
    } else {
        fit_ = std::max(row, 1.0);
        area = QRectF(kMargin, lh + 2 * kMargin, W - 2 * kMargin, H - lh - 3 * kMargin - 18);
    }
    // The box's middle at the area's middle (y up in eye units, down in pixels).
    const QPointF mid((x0 + x1) / 2 * fit_, -(y0 + y1) / 2 * fit_);
    offset_ = area.center() - QPointF(W / 2, H / 2) - mid;
}

QList<LegendEntry> SpaceView::legendEntries() const { return cgstep::legendEntries(drawings_); }

void SpaceView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(0xfb, 0xfb, 0xfd));
    p.setRenderHint(QPainter::Antialiasing);
    const QList<LegendEntry> entries = legendEntries();
    fitToView(entries);
    LabelLayout labels(QRectF(rect()).adjusted(2, 2, -2, -2));
    const QRectF legendBox(QPointF(kMargin * 0.6, kMargin * 0.6), legendSize(entries, font(), legendWidth_));
    if (!entries.isEmpty()) labels.block(legendBox);
    // Where the camera is, for a teacher who wants the same view again.
    // Words, not θ and φ, so that they cannot be taken for the lesson's eye (L06's θ and φ).
    //: The world view's own camera, which the user orbits with the mouse: turned about the vertical, tilted from straight down. Not the lesson's eye; no θ or φ here.
    const QString where = tr("view turned %1\u00b0, tilted %2\u00b0").arg(formatNumber(std::round(theta_)), formatNumber(std::round(phi_)));
    const QFontMetricsF fm(font());
    const QRectF whereBox(width() - fm.horizontalAdvance(where) - 12, height() - fm.height() - 8, fm.horizontalAdvance(where) + 4, fm.height());
    p.setPen(QColor(0x70, 0x70, 0x70));
    p.drawText(whereBox, Qt::AlignCenter | Qt::TextDontClip, where);
    labels.fixed(whereBox, where);

    drawGround(p);
    const SpaceProjection proj(*this);
    RecordPainter painter(p, proj, labels, font(), [this](const std::string& t) { return fillLabelKeys(t, label_); });
    painter.drawAll(drawings_);
    labels.place();
    labels.paint(p);
    if (!entries.isEmpty()) drawLegend(p, font(), entries, legendBox.topLeft(), &labels, legendWidth_);
    texts_ = labels.boxes();
}

double groundStep(double radius)
{
    const double raw = std::max(1.0, radius / 15), decade = std::pow(10.0, std::floor(std::log10(raw)));
    return raw <= decade ? decade : raw <= 2 * decade ? 2 * decade : raw <= 5 * decade ? 5 * decade : 10 * decade;
}

void SpaceView::drawGround(QPainter& p) const
{
    // A faint grid on the XY plane about the origin, for a sense of up and of depth.
    const double step = groundStep(radius_);
    const int n = static_cast<int>(std::ceil(0.6 * radius_ / step));
    const SpaceProjection proj(*this);
    p.setPen(QPen(QColor(0xe4, 0xe4, 0xea), 1));
    for (int i = -n; i <= n; ++i) {
        for (auto l : {proj.line({i * step, -n * step, 0}, {i * step, n * step, 0}), proj.line({-n * step, i * step, 0}, {n * step, i * step, 0})})
            if (l) p.drawLine(*l);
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
