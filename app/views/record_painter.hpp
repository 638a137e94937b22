// One painter for the points records of a step, used by the 2D canvas and the 3D world view
// alike: outlines, polylines, segments, arrows, markers and labels in their role's style, with
// every text handed to the label layout. The legend's swatches are drawn by the same code.
#pragma once

#include "core/record.hpp"
#include "views/drawing_style.hpp"
#include "views/label_layout.hpp"

#include <QImage>
#include <QLineF>
#include <QList>
#include <QPointF>

#include <functional>
#include <optional>

class QPainter;

namespace cgstep {

// How a view puts record coordinates on screen: a point (or nothing, behind the eye), and a
// segment cut to what can be seen.
class Projection {
public:
    virtual ~Projection() = default;
    virtual std::optional<QPointF> point(const cg::Vec3& p) const = 0;
    virtual std::optional<QLineF> line(const cg::Vec3& a, const cg::Vec3& b) const = 0;
    // Whether outlines may be filled (a 2D shape; a 3D outline seen at a slant is not a region).
    virtual bool fills() const { return true; }
};

// The words of a record's texts: "{display.cga} 640×200" → "CGA 640×200".
using TextFor = std::function<QString(const std::string& text)>;

// A record as a view draws it: the record, the words for its name, its look on this step.
struct Drawing {
    cg::PointsRecord rec;
    QString label;
    Style style;
};

class RecordPainter {
public:
    RecordPainter(QPainter& p, const Projection& proj, LabelLayout& labels, const QFont& font, TextFor text)
        : p_(p), proj_(proj), labels_(labels), font_(font), text_(std::move(text))
    {}
    void draw(const cg::PointsRecord& r, const Style& s);
    // An image record's pixels over `onScreen` (painter coordinates), as squares: no smoothing.
    void image(const cg::ImageRecord& r, const QRectF& onScreen);
    // All of them, references under the others and the subject on top.
    void drawAll(const std::vector<Drawing>& drawings);

    // A legend swatch for a drawing of `shape` in `s`, inside `box`.
    static void swatch(QPainter& p, cg::Shape shape, const Style& s, const QRectF& box);
    static void marker(QPainter& p, QPointF at, const Style& s);
    static void arrowHead(QPainter& p, QPointF from, QPointF to);

private:
    void outline(const std::vector<cg::Vec3>& pts, const Style& s, bool markFirst);
    void line(const QLineF& l); // drawn, and kept clear of labels when it matters
    QRectF room() const;        // where a drawing can be seen, in the painter's coordinates
    void markers(const cg::PointsRecord& r, const Style& s);
    void labels(const cg::PointsRecord& r, const Style& s);

    QPainter& p_;
    const Projection& proj_;
    LabelLayout& labels_;
    QFont font_;
    TextFor text_;
    bool important_ = false; // the record being drawn is the subject or a result
};

// An image record's pixels, or the columns and rows of `part`, as an RGB32 image; a null image
// when the record's pixels do not fill its width × height.
QImage pictureOf(const cg::ImageRecord& r, QRect part = {});

// A legend: one entry per drawing that is not a label, in the same style as its mark.
struct LegendEntry {
    QString label;
    cg::Shape shape;
    Style style;
    bool handle = false; // the ring around a point that can be dragged
    QImage picture = {}; // an image record's: its swatch is the picture itself, made small
};

// The legend entry of an image record: its words and its picture as a thumbnail.
LegendEntry imageEntry(const cg::ImageRecord& r, const QString& label);

QList<LegendEntry> legendEntries(const std::vector<Drawing>& drawings);

// The ring a draggable point wears, `hot` while the mouse is on it; its legend swatch too.
void drawHandleRing(QPainter& p, QPointF at, bool hot);
// The legend's font (a little smaller than the view's), the size it needs in as many columns as
// fit in `maxWidth` (one when none is given), and the legend drawn with its top left at `at`.
// Each entry's text box goes to `labels` as fixed, so that nothing is placed over it.
QFont legendFont(const QFont& viewFont);
// A legend goes above the drawing, which then stays centred, unless a column beside it lets the
// drawing be clearly larger (scales of the drawing with the legend beside it and above it).
inline bool legendBeside(double columnScale, double rowScale) { return columnScale > 1.25 * rowScale; }
QSizeF legendSize(const QList<LegendEntry>& entries, const QFont& viewFont, double maxWidth = 0);
QRectF drawLegend(QPainter& p, const QFont& viewFont, const QList<LegendEntry>& entries, QPointF at,
                  LabelLayout* labels, double maxWidth = 0);

} // namespace cgstep
