// The look every view shares (DESIGN.md, "Colours by role"): one style per role, the same in
// every lesson; a hue per record name over a lesson, so that a drawing keeps its colour from
// step to step; and looks that differ within a step, so that no two legend entries are alike.
#pragma once

#include "core/record.hpp"

#include <QColor>
#include <QHash>
#include <QPen>

namespace cgstep {

// Okabe–Ito colours, told apart by most colour-blind students and on a washed-out projector.
// The subject's vermillion is kept for the subject alone.
inline const QColor kSubjectColour(0xD5, 0x5E, 0x00);
inline const QColor kReferenceColour(0x7a, 0x7a, 0x7a);
inline const QColor kDiscardedColour(0xc0, 0x80, 0x80); // a pale red: thrown away
QColor resultHue(int i); // blue, bluish green, reddish purple, sky blue, dark brown

struct Style {
    QColor colour;
    double width = 2;
    Qt::PenStyle dash = Qt::SolidLine;
    double marker = 5;             // a marker's radius, pixels
    QColor fill = Qt::transparent; // a polygon's fill
    bool bold = false;             // its texts
    int glyph = 0;                 // a marker's shape: 0 disc, 1 square, 2 diamond, 3 triangle
    QPen pen() const;
    // Two styles a student could not tell apart in a legend, as lines or as markers.
    bool looksLike(const Style& o, bool markers) const;
};

// The style of every role, with `hue` for the roles that take one (result, ghost) and `variant`
// (0, 1, 2, …) for a second and third drawing of the same role and hue on one step.
Style roleStyle(cg::Role role, const QColor& hue, int variant = 0);

// The hue of each record name over a lesson's run, in the order names first appear as results
// or ghosts (a ghost keeps the hue it had as a result); and the styles of one step's records.
class Palette {
public:
    void assign(const std::vector<cg::Step>& steps);
    // One style per points record of `step`, in record order; two records whose looks would be
    // alike get different variants (they are different things).
    std::vector<Style> stepStyles(const cg::Step& step) const;
    Style style(const std::string& name, cg::Role role, int variant = 0) const;

private:
    QHash<QString, int> hue_;
};

} // namespace cgstep
