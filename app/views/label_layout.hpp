// One placement pass for every text a view draws: ticks, axis names and legend entries are
// fixed where their owner puts them; labels of points and marks are placed at the first of
// several candidate positions around their anchor that is free of every other text, every mark,
// the legend and the lines that matter, with a leader line when it had to go farther out. The boxes of all of them
// are kept, so that a test can check that no two overlap.
#pragma once

#include <QColor>
#include <QFont>
#include <QLineF>
#include <QList>
#include <QRectF>
#include <QString>

class QPainter;

namespace cgstep {

// A text as drawn: where, and what it says.
struct TextBox {
    QRectF rect;
    QString text;
};

struct Label {
    QPointF anchor;
    QString text;
    QFont font;
    QColor colour;
    double clearance = 6;  // the radius of the mark at the anchor: the label keeps off it
    bool centred = false;  // on the anchor itself first (a region's code, an axis name)
};

class LabelLayout {
public:
    explicit LabelLayout(const QRectF& bounds) : bounds_(bounds) {}

    // A mark labels keep off (a marker's dot, a handle).
    void block(const QRectF& r) { blocks_.append(r); }
    // A line labels keep off when they can: the step's subject and results, the axes.
    void avoid(const QLineF& l) { lines_.append(l); }
    // A text its owner draws itself, where it is; labels keep off it.
    void fixed(const QRectF& r, const QString& text) { fixed_.append({r, text}); }
    bool isFree(const QRectF& r) const;
    // A label to place; place() decides where, paint() draws them.
    void request(const Label& l) { requests_.append(l); }
    void place();
    void paint(QPainter& p) const;

    // Every text, fixed and placed, in the owner's coordinates.
    QList<TextBox> boxes() const;

private:
    bool leaderIsClear(const Label& l, const QRectF& box) const;
    struct Placed {
        Label label;
        QRectF box;
        bool leader = false;
    };
    QRectF bounds_;
    QList<QRectF> blocks_;
    QList<QLineF> lines_;
    QList<TextBox> fixed_;
    QList<Label> requests_;
    QList<Placed> placed_;
};

} // namespace cgstep
