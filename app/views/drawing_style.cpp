#include "views/drawing_style.hpp"

namespace cgstep {

QColor resultHue(int i)
{
    // Blue, bluish green, reddish purple, indigo, olive: far from the subject's vermillion, from
    // the references' grey and from one another.
    static const QColor hues[] = {QColor(0x00, 0x72, 0xB2), QColor(0x00, 0x9E, 0x73), QColor(0xCC, 0x79, 0xA7),
                                  QColor(0x33, 0x22, 0x88), QColor(0x99, 0x99, 0x33)};
    return hues[static_cast<std::size_t>(i) % std::size(hues)];
}

QPen Style::pen() const
{
    QPen p(colour, width, dash);
    p.setJoinStyle(Qt::RoundJoin);
    p.setCapStyle(dash == Qt::SolidLine ? Qt::RoundCap : Qt::FlatCap);
    if (dash == Qt::DotLine) {
        // Round dots, not the short dashes a flat-capped dot line draws.
        p.setCapStyle(Qt::RoundCap);
        p.setDashPattern({0.01, 1.6});
    }
    return p;
}

bool Style::looksLike(const Style& o, bool markers) const
{
    if (colour.rgb() != o.colour.rgb()) return false;
    return markers ? glyph == o.glyph : dash == o.dash && std::abs(width - o.width) < 0.6;
}

namespace {
// What a legend swatch shows: dots, arrows, an outline with its first vertex marked, or lines.
int swatchClass(cg::Shape s)
{
    switch (s) {
    case cg::Shape::Markers: return 0;
    case cg::Shape::Arrows: return 1;
    case cg::Shape::Polygon: return 2;
    case cg::Shape::Labels: return -1;
    default: return 3;
    }
}

// Second and third drawings of one role on one step: told apart by the dash.
Qt::PenStyle variantDash(Qt::PenStyle first, int variant)
{
    // The role's own dash for the first of its kind on a step, then the others in turn.
    static const Qt::PenStyle solids[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
    static const Qt::PenStyle broken[] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine, Qt::SolidLine};
    if (first == Qt::SolidLine) return solids[static_cast<std::size_t>(variant) % 4];
    QList<Qt::PenStyle> order{first};
    for (Qt::PenStyle d : broken)
        if (d != first) order << d;
    return order[variant % 4];
}
} // namespace

Style roleStyle(cg::Role role, const QColor& hue, int variant)
{
    Style s;
    switch (role) {
    case cg::Role::Subject:
        s = {kSubjectColour, 3.6, Qt::SolidLine, 7, QColor(0xD5, 0x5E, 0x00, 30), true};
        break;
    case cg::Role::Result:
        s = {hue, 2.6, Qt::SolidLine, 6, QColor(hue.red(), hue.green(), hue.blue(), 40), true};
        break;
    case cg::Role::Reference:
        s = {kReferenceColour, 1.5, Qt::SolidLine, 5, QColor(0, 0, 0, 12), false};
        break;
    case cg::Role::Ghost: {
        const QColor light = QColor::fromHslF(hue.hslHueF(), hue.hslSaturationF() * 0.7, 0.72);
        s = {light, 1.8, Qt::DashLine, 5, Qt::transparent, false};
        break;
    }
    case cg::Role::Discarded:
        s = {kDiscardedColour, 2.5, Qt::DotLine, 4.5, Qt::transparent, false};
        break;
    }
    s.dash = variantDash(s.dash, variant);
    s.glyph = variant % 4;
    return s;
}

void Palette::assign(const std::vector<cg::Step>& steps)
{
    hue_.clear();
    int next = 0;
    // Results first: a name that is a ghost on one step and a result on a later one keeps one hue.
    for (cg::Role pass : {cg::Role::Result, cg::Role::Ghost})
        for (const cg::Step& s : steps)
            for (const cg::Record& r : s.records) {
                QString name;
                if (const auto* p = std::get_if<cg::PointsRecord>(&r); p && p->role == pass)
                    name = QString::fromStdString(p->name);
                else if (const auto* g = std::get_if<cg::SegmentRecord>(&r); g && pass == cg::Role::Result)
                    name = QString::fromStdString(g->name);
                if (!name.isEmpty() && !hue_.contains(name)) hue_.insert(name, next++);
            }
}

Style Palette::style(const std::string& name, cg::Role role, int variant) const
{
    return roleStyle(role, resultHue(hue_.value(QString::fromStdString(name), 0)), variant);
}

std::vector<Style> Palette::stepStyles(const cg::Step& step) const
{
    std::vector<Style> out;
    std::vector<const cg::PointsRecord*> seen;
    for (const cg::Record& r : step.records) {
        const auto* p = std::get_if<cg::PointsRecord>(&r);
        if (!p) continue;
        Style s = style(p->name, p->role);
        // Markers and lines never look alike; two of one look get the next variant. Labels
        // are words on the drawing and need no look of their own.
        const int cls = swatchClass(p->shape);
        // A second ghost on a step gets its own dash even in another hue: light hues look alike.
        int ghosts = 0;
        for (const cg::PointsRecord* q : seen) ghosts += q->role == cg::Role::Ghost && q->dim == p->dim && q->name != p->name;
        if (p->role == cg::Role::Ghost && ghosts > 0) s = style(p->name, p->role, ghosts);
        for (int v = ghosts + 1; v < 8 && cls >= 0; ++v) {
            bool clash = false;
            // Within one view (same dimension); one name drawn twice is one thing.
            for (std::size_t i = 0; i < out.size(); ++i)
                clash = clash || (seen[i]->dim == p->dim && seen[i]->name != p->name &&
                                  swatchClass(seen[i]->shape) == cls && out[i].looksLike(s, cls == 0));
            if (!clash) break;
            s = style(p->name, p->role, v);
        }
        out.push_back(s);
        seen.push_back(p);
    }
    // The names at a drawing's tips (NAME_name, NAME_names) are written in that drawing's colour.
    for (std::size_t i = 0; i < seen.size(); ++i) {
        if (seen[i]->shape != cg::Shape::Labels) continue;
        const std::string& n = seen[i]->name;
        for (const char* suffix : {"_names", "_name"}) {
            const std::string tail(suffix);
            if (n.size() <= tail.size() || n.compare(n.size() - tail.size(), tail.size(), tail) != 0) continue;
            const std::string owner = n.substr(0, n.size() - tail.size());
            for (std::size_t j = 0; j < seen.size(); ++j)
                if (seen[j]->name == owner && seen[j]->dim == seen[i]->dim) out[i].colour = out[j].colour;
            break;
        }
    }
    return out;
}

} // namespace cgstep
