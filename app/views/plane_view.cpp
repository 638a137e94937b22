#include "views/plane_view.hpp"

#include "session/number_format.hpp"

#include "algorithms/clip.hpp"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>

namespace cgstep {

namespace {

const QColor kGrid(0xe8, 0xe8, 0xe8);
const QColor kAxis(0x40, 0x40, 0x40);
constexpr double kMargin = 16; // pixels between the fitted drawing and the canvas's edge

// 1, 2 or 5 times a power of ten, at least `minWorld` long.
double niceAbove(double minWorld)
{
    const double p = std::pow(10.0, std::floor(std::log10(minWorld)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= minWorld * (1 - 1e-12)) return m * p;
    return 10 * p;
}

// The points of a record, as world points the legend must not cover: vertices, and along each
// line a point every eighth of its length.
void sample(const cg::PointsRecord& r, std::vector<QPointF>& out)
{
    std::vector<QPointF> v;
    for (const auto& q : r.points)
        if (q) v.emplace_back(q->x, q->y);
    out.insert(out.end(), v.begin(), v.end());
    auto along = [&](QPointF a, QPointF b) {
        for (int k = 1; k < 8; ++k) out.push_back(a + (b - a) * (k / 8.0));
    };
    switch (r.shape) {
    case cg::Shape::Segments:
    case cg::Shape::Arrows:
        for (std::size_t i = 0; i + 1 < v.size(); i += 2) along(v[i], v[i + 1]);
        break;
    case cg::Shape::Polyline:
    case cg::Shape::Polygon:
    case cg::Shape::Polygons:
        for (std::size_t i = 0; i + 1 < v.size(); ++i) along(v[i], v[i + 1]);
        break;
    default: break;
    }
}

// The four places a legend of `size` may take in a W × H canvas: top left first.
std::array<QRectF, 4> legendCorners(double W, double H, const QSizeF& size)
{
    const double w = size.width(), h = size.height();
    return {QRectF(QPointF(10, 10), size), QRectF(QPointF(W - w - 10, 10), size), QRectF(QPointF(10, H - h - 10), size),
            QRectF(QPointF(W - w - 10, H - h - 10), size)};
}

// A clipped segment's visible part, or an edge's visible pieces, drawn as a result.
cg::PointsRecord asPoints(const cg::SegmentRecord& g)
{
    cg::PointsRecord p{g.name, 2, {}, cg::Shape::Segments, cg::Role::Result};
    for (const auto& [a, b] : g.parts()) p.points.insert(p.points.end(), {cg::Vec3{a.x, a.y, 0}, cg::Vec3{b.x, b.y, 0}});
    return p;
}

// The 2D drawings of a step, in record order.
std::vector<cg::PointsRecord> planeRecords(const cg::Step& s)
{
    std::vector<cg::PointsRecord> out;
    for (const cg::Record& r : s.records) {
        if (const auto* p = std::get_if<cg::PointsRecord>(&r); p && p->dim == 2) out.push_back(*p);
        else if (const auto* g = std::get_if<cg::SegmentRecord>(&r); g && g->visible) out.push_back(asPoints(*g));
    }
    return out;
}

// The pictures of a step, in record order.
std::vector<cg::ImageRecord> planeImages(const cg::Step& s)
{
    std::vector<cg::ImageRecord> out;
    for (const cg::Record& r : s.records)
        if (const auto* i = std::get_if<cg::ImageRecord>(&r)) out.push_back(*i);
    return out;
}

bool fitted(const cg::Step& s, const std::string& name)
{
    const auto& only = s.options.fit;
    return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
}

class PlaneProjection : public Projection {
public:
    explicit PlaneProjection(const PlaneView& v) : v_(v) {}
    std::optional<QPointF> point(const cg::Vec3& p) const override
    {
        // A point just in front of the eye projects very far out; keep the painter's numbers sane.
        const QPointF s = v_.toScreen({p.x, p.y});
        return QPointF(std::clamp(s.x(), -1e6, 1e6), std::clamp(s.y(), -1e6, 1e6));
    }
    // A line is cut to the same sane square, not its ends moved one coordinate at a time, which
    // would turn a line reaching far off the canvas.
    std::optional<QLineF> line(const cg::Vec3& a, const cg::Vec3& b) const override
    {
        const QPointF s = v_.toScreen({a.x, a.y}), t = v_.toScreen({b.x, b.y});
        const cg::ClipResult c = cg::clipSegment({s.x(), s.y()}, {t.x(), t.y()}, {-1e6, -1e6, 1e6, 1e6});
        if (!c.visible) return std::nullopt;
        return QLineF(c.a.x, c.a.y, c.b.x, c.b.y);
    }

private:
    const PlaneView& v_;
};

} // namespace

PlaneView::PlaneView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::ClickFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::OpenHandCursor);
}

void PlaneView::setLessonSteps(const std::vector<cg::Step>& steps, const StepLabelFor& label)
{
    steps_ = steps;
    stepLabel_ = label;
    palette_.assign(steps_);
    // The step on screen may be gone from the new run: it is refitted when the window hands the
    // new one over (setStep).
}

PlaneView::Fit PlaneView::fitFor(const cg::Step& current) const
{
    Fit f;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    const QFont legendFont = font();
    for (const cg::Step& s : steps_) {
        // The steps of the current one's named frame, or the current step alone.
        const bool same = current.options.frame.empty() ? s.id == current.id : s.options.frame == current.options.frame;
        if (!same) continue;
        auto words = [&](const std::string& name) {
            return stepLabel_ ? stepLabel_(s, QString::fromStdString(name)) : QString::fromStdString(name);
        };
        auto take = [&](double x, double y) {
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        };
        QList<LegendEntry> entries; // only what the legend's size needs: the words and the shapes
        for (const cg::ImageRecord& i : planeImages(s)) {
            entries.append({words(i.name), cg::Shape::Polygon, {}});
            if (!fitted(s, i.name)) continue;
            take(i.at.xmin, i.at.ymin), take(i.at.xmax, i.at.ymax);
            f.pictures.push_back(i.at);
        }
        std::vector<Drawing> drawn;
        for (const cg::PointsRecord& p : planeRecords(s)) {
            drawn.push_back({p, words(p.name), {}});
            if (!fitted(s, p.name)) continue;
            for (const auto& q : p.points)
                if (q) take(q->x, q->y);
            sample(p, f.samples);
        }
        entries.append(cgstep::legendEntries(drawn));
        if (s.options.dragHandles) entries.append(dragEntry());
        f.legend = f.legend.expandedTo(legendSize(entries, legendFont));
        f.legendWide = f.legendWide.expandedTo(legendSize(entries, legendFont, std::max(120, width()) - 2 * kMargin));
    }
    f.bounds = x0 <= x1 ? QRectF(QPointF(x0, y0), QPointF(x1, y1)) : QRectF(-1, -1, 2, 2);
    // The origin in view on a drawing in world units, and never less than a unit square.
    if (!current.options.yDown) f.bounds = f.bounds.united(QRectF(-1, -1, 2, 2));
    if (f.bounds.width() <= 0) f.bounds.adjust(-1, 0, 1, 0);
    if (f.bounds.height() <= 0) f.bounds.adjust(0, -1, 0, 1);
    return f;
}

void PlaneView::setStep(const cg::Step* step, const LabelFor& label)
{
    drawings_.clear();
    images_.clear();
    imageEntries_.clear();
    step_ = step ? std::optional<cg::Step>(*step) : std::nullopt;
    label_ = label;
    const cg::StepOptions before = options_;
    options_ = step ? step->options : cg::StepOptions{};
    if (step) {
        const std::vector<cg::PointsRecord> recs = planeRecords(*step);
        cg::Step flat; // the palette's look-alike check runs over what this view draws
        for (const auto& r : recs) flat.records.emplace_back(r);
        const std::vector<Style> styles = palette_.stepStyles(flat);
        for (std::size_t i = 0; i < recs.size(); ++i)
            drawings_.push_back({recs[i], label(QString::fromStdString(recs[i].name)), styles[i]});
        images_ = planeImages(*step);
        for (const cg::ImageRecord& i : images_)
            imageEntries_.append(imageEntry(i, label(QString::fromStdString(i.name))));
    }
    const QString frame = step ? QString::fromStdString(step->options.frame.empty() ? "step:" + step->id : step->options.frame) : QString();
    // A new frame is fitted; so is the same one after a rerun, unless the user zoomed or is dragging.
    const bool newFrame = frame != frame_ || before.yDown != options_.yDown;
    frame_ = frame;
    if ((newFrame || autoFit_) && drag_ == Drag::None) fit();
    update();
}

void PlaneView::setHandles(std::vector<cg::Handle> handles)
{
    handles_ = std::move(handles);
    update();
}

void PlaneView::fit()
{
    autoFit_ = true;
    if (!step_) return update();
    const Fit f = fitFor(*step_);
    // A little room round the drawing, for the marks and labels at its edge.
    const QRectF b = f.bounds.marginsAdded(QMarginsF(0.04 * f.bounds.width(), 0.04 * f.bounds.height(),
                                                     0.04 * f.bounds.width(), 0.04 * f.bounds.height()));
    const double W = std::max(120, width()), H = std::max(120, height());
    const double lw = f.legend.width(), lh = f.legendWide.height();
    auto scaleIn = [&](double w, double h) { return std::max(1e-6, std::min(w / b.width(), h / b.height())); };
    // The drawing as large as it goes with the legend in a corner it leaves free; else beside
    // it (a column at the left) or above it (a row at the top), whichever leaves it larger.
    struct Layout {
        double scale;
        QRectF area; // the pixels the drawing is centred in
    };
    std::vector<Layout> layouts = {
        {scaleIn(W - 2 * kMargin, H - 2 * kMargin), QRectF(kMargin, kMargin, W - 2 * kMargin, H - 2 * kMargin)},
    };
    const double colScale = scaleIn(W - lw - 3 * kMargin, H - 2 * kMargin);
    const double rowScale = scaleIn(W - 2 * kMargin, H - lh - 3 * kMargin);
    const Layout col{colScale, QRectF(lw + 2 * kMargin, kMargin, W - lw - 3 * kMargin, H - 2 * kMargin)};
    const Layout row{rowScale, QRectF(kMargin, lh + 2 * kMargin, W - 2 * kMargin, H - lh - 3 * kMargin)};
    const bool column = legendBeside(colScale, rowScale);
    layouts.push_back(column ? col : row);
    for (const Layout& l : layouts) {
        scale_ = l.scale;
        // The last layout keeps a strip free for the legend at the top or the left: it goes there.
        legendReserved_ = &l == &layouts.back();
        legendWidth_ = legendReserved_ && !column ? W - 2 * kMargin : 0;
        const QSizeF legend = legendWidth_ > 0 ? f.legendWide : f.legend;
        const QPointF mid = l.area.center() - QPointF(W / 2, H / 2); // the area's centre off the widget's
        centre_ = b.center() - QPointF(mid.x() / scale_, (options_.yDown ? mid.y() : -mid.y()) / scale_);
        if (lw == 0) break;
        // Free when some corner of the legend's size covers no sample of the drawings and no picture.
        const auto corners = legendCorners(W, H, legend);
        const bool free = std::any_of(corners.begin(), corners.end(), [&](const QRectF& box) {
            return std::none_of(f.samples.begin(), f.samples.end(),
                                [&](const QPointF& s) { return box.contains(toScreen(s)); }) &&
                   std::none_of(f.pictures.begin(), f.pictures.end(),
                                [&](const cg::Rect& r) { return box.intersects(onScreen(r)); });
        });
        if (free) break;
    }
    update();
}

void PlaneView::zoomBy(double factor) { zoomAbout(factor, rect().center()); }

void PlaneView::zoomAbout(double factor, QPointF screen)
{
    const QPointF before = toWorld(screen);
    scale_ = std::clamp(scale_ * factor, 1e-6, 1e7);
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

// Row 0 of a picture at the top of the canvas: at ymax when y is up, at ymin when y is down.
QRectF PlaneView::onScreen(const cg::Rect& r) const
{
    return QRectF(toScreen({r.xmin, r.ymin}), toScreen({r.xmax, r.ymax})).normalized();
}

QRectF PlaneView::visibleWorld() const
{
    const QPointF a = toWorld(QPointF(0, height())), b = toWorld(QPointF(width(), 0));
    return QRectF(a, b).normalized();
}

QList<LegendEntry> PlaneView::legendEntries() const
{
    QList<LegendEntry> entries = imageEntries_ + cgstep::legendEntries(drawings_);
    if (options_.dragHandles && !handles_.empty()) entries.append(dragEntry());
    return entries;
}

LegendEntry PlaneView::dragEntry() { return {tr("a point you can drag"), cg::Shape::Markers, {}, true}; }

// The corner of the legend's size that covers fewest points of the drawing and least of its
// pictures: top left first.
QRectF PlaneView::chooseLegendCorner(const QSizeF& size) const
{
    const double W = width(), H = height();
    std::vector<QPointF> pts;
    for (const Drawing& d : drawings_) {
        std::vector<QPointF> world;
        sample(d.rec, world);
        for (const QPointF& w : world) pts.push_back(toScreen(w));
    }
    if (legendReserved_) return legendCorners(W, H, size)[0]; // the strip the fit left for it
    QRectF best;
    int fewest = -1;
    for (const QRectF& box : legendCorners(W, H, size)) {
        int n = 0;
        for (const QPointF& p : pts) n += box.contains(p);
        for (const cg::ImageRecord& i : images_) { // a picture covered counts as a point per 8 × 8 pixels
            const QRectF over = box.intersected(onScreen(i.at));
            n += static_cast<int>(over.width() * over.height() / 64);
        }
        if (fewest < 0 || n < fewest) fewest = n, best = box;
    }
    return best;
}

void PlaneView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    paintOn(p);
    if (!painted_) {
        painted_ = true;
        emit firstFramePainted();
    }
}

void PlaneView::drawVector(QPainter* painter)
{
    painter->save();
    painter->setFont(font());
    painter->setPen(palette().color(QPalette::WindowText));
    painter->setBrush(Qt::NoBrush);
    paintOn(*painter);
    painter->restore();
}

void PlaneView::paintOn(QPainter& p)
{
    p.fillRect(rect(), Qt::white);
    p.setRenderHint(QPainter::Antialiasing);
    LabelLayout labels(QRectF(rect()).adjusted(2, 2, -2, -2));

    // The legend's place first: the grid's numbers and the labels keep off it.
    const QList<LegendEntry> entries = legendEntries();
    legendRect_ = entries.isEmpty() ? QRectF() : chooseLegendCorner(legendSize(entries, font(), legendWidth_));
    if (!legendRect_.isNull()) labels.block(legendRect_);
    gridTexts_.clear();
    drawGrid(p, labels);

    // References under the others; the subject on top.
    const PlaneProjection proj(*this);
    RecordPainter painter(p, proj, labels, font(), [this](const std::string& t) { return fillLabelKeys(t, label_); });
    for (const cg::ImageRecord& i : images_) painter.image(i, onScreen(i.at)); // under the drawings
    painter.drawAll(drawings_);
    drawHandles(p, labels);
    paintGridTexts(p);
    if (drag_ == Drag::Rectangle) {
        p.setPen(QPen(kSubjectColour, 1.5, Qt::DashLine));
        p.setBrush(QColor(0xD5, 0x5E, 0x00, 24));
        p.drawRect(QRectF(dragFrom_, dragNow_).normalized());
    }
    labels.place();
    labels.paint(p);
    if (!legendRect_.isNull()) drawLegend(p, font(), entries, legendRect_.topLeft(), &labels, legendWidth_);
    texts_ = labels.boxes();
    drawCursorReadout(p);
}

void PlaneView::drawGrid(QPainter& p, LabelLayout& labels)
{
    const QRectF w = visibleWorld();
    QFont small = font();
    small.setPointSizeF(font().pointSizeF() * 0.85);
    p.setFont(small);
    const QFontMetricsF fm(small);
    // Spacing: at least 48 pixels, and wider than the widest number it writes with room to spare.
    double step = niceAbove(48 / scale_);
    for (int i = 0; i < 6; ++i) {
        const double widest = std::max(fm.horizontalAdvance(formatNumber(w.left(), 6)), fm.horizontalAdvance(formatNumber(w.right(), 6)));
        const double widestStep = std::max(widest, fm.horizontalAdvance(formatNumber(step, 6)));
        if (step * scale_ >= widestStep + 18) break;
        step = niceAbove(step * 1.01);
    }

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
    labels.avoid(QLineF(0, ay, width(), ay));
    labels.avoid(QLineF(ax, 0, ax, height()));

    // The axes' names and the origin's 0, then the numbers that leave them and the legend free;
    // they are painted after the drawing (paintGridTexts), over it on a light ground.
    QFont axisFont = small;
    axisFont.setItalic(true);
    axisFont.setBold(true);
    const QFontMetricsF afm(axisFont);
    // Not over a picture (L10's frames): a number there would hide its pixels. One astride the
    // picture's edge (±S on its border) stays.
    const double inset = fm.height() * 0.6;
    auto overPicture = [&](const QRectF& r) {
        return std::any_of(images_.begin(), images_.end(), [&](const cg::ImageRecord& i) {
            return r.intersects(onScreen(i.at).adjusted(inset, inset, -inset, -inset));
        });
    };
    auto fixedText = [&](std::initializer_list<QRectF> places, const QString& t, const QFont& f) {
        for (const QRectF& r : places)
            if (labels.isFree(r) && !overPicture(r)) {
                labels.fixed(r, t);
                gridTexts_.push_back({r, t, f});
                return;
            }
    };
    const QSizeF xs(afm.horizontalAdvance(QStringLiteral("x")) + 4, afm.height());
    // Each axis's name at its far end, or beside the legend when the legend is there.
    const double below = legendRect_.isNull() ? 4 : legendRect_.bottom() + 4;
    fixedText({QRectF(QPointF(width() - xs.width() - 6, ay - xs.height() - 3), xs), QRectF(QPointF(width() - xs.width() - 6, ay + 3), xs)},
              QStringLiteral("x"), axisFont);
    const double yTop = options_.yDown ? height() - xs.height() - 6 : 4;
    fixedText({QRectF(QPointF(ax + 6, yTop), xs), QRectF(QPointF(ax - xs.width() - 6, yTop), xs),
               QRectF(QPointF(ax + 6, below), xs), QRectF(QPointF(ax - xs.width() - 6, below), xs)},
              QStringLiteral("y"), axisFont);
    if (o.x() >= 0 && o.x() < width() && o.y() >= 0 && o.y() < height())
        fixedText({QRectF(o.x() - fm.horizontalAdvance(QStringLiteral("0")) - 8, o.y() + 3, fm.horizontalAdvance(QStringLiteral("0")) + 4, fm.height())},
                  QStringLiteral("0"), small);

    p.setPen(kAxis);
    for (double x = std::ceil(w.left() / step) * step; x <= w.right(); x += step) {
        if (std::abs(x) < step * 1e-6) continue;
        const double sx = toScreen({x, 0}).x();
        p.drawLine(QPointF(sx, ay - 3), QPointF(sx, ay + 3));
        const QString t = formatNumber(x, 6);
        const double tw = fm.horizontalAdvance(t) + 2;
        const double ty = ay + fm.height() + 4 > height() - 2 ? ay - 5 - fm.height() : ay + 4;
        fixedText({QRectF(sx - tw / 2, ty, tw, fm.height())}, t, small);
    }
    for (double y = std::ceil(w.top() / step) * step; y <= w.bottom(); y += step) {
        if (std::abs(y) < step * 1e-6) continue;
        const double sy = toScreen({0, y}).y();
        p.drawLine(QPointF(ax - 3, sy), QPointF(ax + 3, sy));
        const QString t = formatNumber(y, 6);
        const double tw = fm.horizontalAdvance(t) + 2;
        const double tx = ax - tw - 6 < 2 ? ax + 6 : ax - tw - 6;
        fixedText({QRectF(tx, sy - fm.height() / 2, tw, fm.height())}, t, small);
    }
}

// The grid's numbers and names over the drawing, each on a light ground so that a line under it
// does not cross it out.
void PlaneView::paintGridTexts(QPainter& p) const
{
    for (const GridText& t : gridTexts_) {
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 255, 255, 200));
        p.drawRoundedRect(t.box, 2, 2);
        p.setFont(t.font);
        p.setPen(kAxis);
        p.drawText(t.box, Qt::AlignCenter | Qt::TextDontClip, t.text);
    }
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
    p.drawText(box, Qt::AlignCenter | Qt::TextDontClip, t);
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
    if (drag_ == Drag::Pan) setCursor(Qt::ClosedHandCursor);
    else if (drag_ == Drag::Handle || handleAt(screen) >= 0) setCursor(Qt::SizeAllCursor);
    else if (options_.rubberBand) setCursor(Qt::CrossCursor);
    else setCursor(Qt::OpenHandCursor);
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
    } else if (drag_ == Drag::Pan && options_.clickable && e->button() == Qt::LeftButton &&
               QLineF(dragFrom_, e->position()).length() < 4) {
        emit clicked(toWorld(e->position()));
    }
    drag_ = Drag::None;
    dragHandle_ = -1;
    updateCursor(e->position());
    update();
}

void PlaneView::drawHandles(QPainter& p, LabelLayout& labels) const
{
    if (!options_.dragHandles) return;
    for (std::size_t i = 0; i < handles_.size(); ++i) {
        const QPointF at = toScreen({handles_[i].at.x, handles_[i].at.y});
        drawHandleRing(p, at, static_cast<int>(i) == hoverHandle_ || static_cast<int>(i) == dragHandle_);
        labels.block(QRectF(at.x() - 10, at.y() - 10, 20, 20));
    }
}

void PlaneView::mouseDoubleClickEvent(QMouseEvent*) { fit(); }

void PlaneView::leaveEvent(QEvent*)
{
    cursor_ = {-1, -1};
    update();
}

} // namespace cgstep
