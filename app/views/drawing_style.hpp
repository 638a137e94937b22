// The look the 2D canvas, the 3D world view and the chart share: one colour per record name
// over a whole lesson, pens by emphasis, and the legend box.
#pragma once

#include "core/record.hpp"

#include <QColor>
#include <QHash>
#include <QList>
#include <QPen>

class QPainter;

namespace cgstep {

// Okabe–Ito colours: told apart by most colour-blind students, and on a washed-out projector.
QColor paletteColour(int i);
inline const QColor kReferenceColour(0x8a, 0x8a, 0x8a);
inline const QColor kHighlightColour(0xD5, 0x5E, 0x00);

// Colours by name for every record that is neither a reference nor a highlight, in the order
// names first appear in the lesson's run, so that a drawing keeps its colour from step to step.
QHash<QString, QColor> assignColours(const std::vector<cg::Step>& steps);
QColor colourFor(const QHash<QString, QColor>& colours, const std::string& name, cg::Emphasis e);

// The pen a line of this emphasis is drawn with.
QPen penFor(cg::Emphasis e, const QColor& colour);

// A filled arrowhead at `to`, pointing away from `from`, in the painter's pen colour.
void drawArrowHead(QPainter& p, QPointF from, QPointF to);

struct LegendEntry {
    QString label;
    QColor colour;
    cg::Emphasis emphasis;
    bool marker; // a dot rather than a line
};
// The legend in the top-left corner of a view.
void drawLegend(QPainter& p, const QFont& font, const QList<LegendEntry>& entries);

} // namespace cgstep
