#include "algorithms/clip.hpp"

#include "core/text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <tuple>
#include <vector>

namespace cg {

std::string outcodeBits(std::uint8_t c)
{
    return {c & kTop ? '1' : '0', c & kBottom ? '1' : '0', c & kRight ? '1' : '0', c & kLeft ? '1' : '0'};
}

int thesisCase(std::uint8_t c1, std::uint8_t c2)
{
    if ((c1 | c2) == 0) return 1;
    if ((c1 & c2) != 0) return 2;
    return c1 == 0 || c2 == 0 ? 4 : 3;
}

namespace {
// How far the edges' lines reach past the window: enough to show the nine regions.
double regionReach(const Rect& w) { return 0.6 * std::max(w.width(), w.height()); }

// A region's tint: the mean of its bits' own (T light blue, B light yellow, R light red, L light
// green), so that a corner is the mix of its two neighbours, as its code is their OR; white inside.
std::uint32_t regionTint(std::uint8_t code)
{
    static const std::pair<std::uint8_t, std::uint32_t> tints[] = {
        {kTop, 0xC6DCF2}, {kBottom, 0xFBE6A6}, {kRight, 0xF4C7C7}, {kLeft, 0xCDE8C4}};
    int n = 0, r = 0, g = 0, b = 0;
    for (const auto& [bit, rgb] : tints)
        if (code & bit) ++n, r += (rgb >> 16) & 0xff, g += (rgb >> 8) & 0xff, b += rgb & 0xff;
    if (n == 0) return 0xFFFFFF;
    return static_cast<std::uint32_t>((r / n) << 16 | (g / n) << 8 | (b / n));
}
} // namespace

void recordRegionShading(Recorder& rec, const Rect& w)
{
    if (!rec.tracing()) return;
    const double reach = regionReach(w);
    // Pixels that fit the window exactly, so that the tints change on the edges' lines; about
    // 120 across the whole, and never more than 200 in a band outside (a window much wider than
    // high shades less of the bands beside it).
    auto axis = [&](double size) {
        const int inner = std::max(1, static_cast<int>(std::lround(size / ((size + 2 * reach) / 120))));
        const double px = size / inner;
        const int outer = std::min(200, static_cast<int>(std::ceil(reach / px - 1e-9)));
        return std::tuple{inner, outer, px};
    };
    const auto [nx, ex, pw] = axis(w.width());
    const auto [ny, ey, ph] = axis(w.height());
    ImageRecord img{"region_shading", nx + 2 * ex, ny + 2 * ey, {}, {}, Role::Reference};
    img.at = {w.xmin - ex * pw, w.ymin - ey * ph, w.xmax + ex * pw, w.ymax + ey * ph};
    img.rgb.reserve(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
    for (int row = 0; row < img.height; ++row) // row 0 at the top
        for (int col = 0; col < img.width; ++col) {
            // The pixel's centre, counted from the window's corner so that the edges fall between pixels.
            const double x = col < ex ? w.xmin - (ex - col - 0.5) * pw
                             : col < ex + nx ? w.xmin + (col - ex + 0.5) * pw
                                             : w.xmax + (col - ex - nx + 0.5) * pw;
            const int r = img.height - 1 - row;
            const double y = r < ey ? w.ymin - (ey - r - 0.5) * ph
                             : r < ey + ny ? w.ymin + (r - ey + 0.5) * ph
                                           : w.ymax + (r - ey - ny + 0.5) * ph;
            img.rgb.push_back(regionTint(outcode({x, y}, w)));
        }
    rec.image(std::move(img));
}

void recordWindowRegions(Recorder& rec, const Rect& w, Role codesRole)
{
    if (!rec.tracing()) return; // nine codes' strings, for a trace only
    rec.points("window", corners(w), Shape::Polygon, Role::Reference);
    const double reach = regionReach(w), ex = reach, ey = reach;
    const std::array<Vec2, 8> lines = {{{w.xmin, w.ymin - ey},
                                        {w.xmin, w.ymax + ey},
                                        {w.xmax, w.ymin - ey},
                                        {w.xmax, w.ymax + ey},
                                        {w.xmin - ex, w.ymin},
                                        {w.xmax + ex, w.ymin},
                                        {w.xmin - ex, w.ymax},
                                        {w.xmax + ex, w.ymax}}};
    rec.points("regions", lines, Shape::Segments, Role::Reference);
    PointsRecord codes{"region_codes", 2, {}, Shape::Labels, codesRole};
    const double xs[3] = {w.xmin - 0.5 * ex, (w.xmin + w.xmax) / 2, w.xmax + 0.5 * ex};
    const double ys[3] = {w.ymin - 0.5 * ey, (w.ymin + w.ymax) / 2, w.ymax + 0.5 * ey};
    for (double y : ys)
        for (double x : xs) {
            // The window's own code sits low in it, off the drawing.
            const Vec2 at = (x == xs[1] && y == ys[1]) ? Vec2{x, w.ymin + 0.12 * w.height()} : Vec2{x, y};
            codes.points.emplace_back(Vec3{at.x, at.y, 0});
            codes.texts.push_back(outcodeBits(outcode({x, y}, w)));
        }
    rec.points(std::move(codes));
}

namespace {

// The drawings every step of a segment shares: the window, its nine regions, the segment (the
// subject while it is being tested, a ghost once it has been cut).
void drawScene(Recorder& rec, const Rect& w, Vec2 p1, Vec2 p2, Role segment)
{
    recordWindowRegions(rec, w, Role::Reference);
    const std::array<Vec2, 2> seg = {p1, p2};
    rec.points("segment", seg, Shape::Polyline, segment);
}

const std::string kPrime = "\u2032";

using clip::Cut;
using clip::edgeName;
using clip::Snap;

// "P1", or "P1′" once a cut has moved it.
std::string endName(int e, bool moved)
{
    std::string name = "P";
    name += static_cast<char>('0' + e);
    if (moved) name += kPrime;
    return name;
}

// The endpoints with their codes; an endpoint that a cut has moved is marked ′ (P1′), the
// other keeps its name.
void endpointMarkers(Recorder& rec, const char* name, Vec2 p1, std::uint8_t c1, Vec2 p2, std::uint8_t c2,
                     bool moved1 = false, bool moved2 = false)
{
    PointsRecord m{name, 2, {}, Shape::Markers, Role::Subject};
    m.points = {Vec3{p1.x, p1.y, 0}, Vec3{p2.x, p2.y, 0}};
    m.texts = {endName(1, moved1) + "  " + outcodeBits(c1), endName(2, moved2) + "  " + outcodeBits(c2)};
    rec.points(std::move(m));
}

std::string pointText(Vec2 p)
{
    std::string out = "(";
    out += formatNumber(p.x);
    out += ", ";
    out += formatNumber(p.y);
    out += ")";
    return out;
}

// The letters of a code's 1 bits, "T, L"; "—" for 0000.
std::string bitLetters(std::uint8_t code)
{
    std::string out;
    for (const auto& [bit, letter] : {std::pair{kTop, "T"}, {kBottom, "B"}, {kRight, "R"}, {kLeft, "L"}})
        if (code & bit) out += (out.empty() ? "" : ", ") + std::string(letter);
    return out.empty() ? "\u2014" : out;
}

// Why a point has its code, in symbols: "T: y = 9 > ymax = 8" for each 1 bit (joined by "; "), the
// two ranges for 0000.
std::string codeReason(Vec2 p, const Rect& w)
{
    const std::uint8_t c = outcode(p, w);
    const std::string x = formatNumber(p.x), y = formatNumber(p.y);
    if (c == 0)
        return formatNumber(w.xmin) + " \u2264 x = " + x + " \u2264 " + formatNumber(w.xmax) + ", " +
               formatNumber(w.ymin) + " \u2264 y = " + y + " \u2264 " + formatNumber(w.ymax);
    std::string out;
    auto add = [&](const std::string& part) { out += (out.empty() ? "" : "; ") + part; };
    if (c & kTop) add("T: y = " + y + " > ymax = " + formatNumber(w.ymax));
    if (c & kBottom) add("B: y = " + y + " < ymin = " + formatNumber(w.ymin));
    if (c & kRight) add("R: x = " + x + " > xmax = " + formatNumber(w.xmax));
    if (c & kLeft) add("L: x = " + x + " < xmin = " + formatNumber(w.xmin));
    return out;
}

// An edge's line in symbols and numbers: "y = ymax = 8".
std::string edgeLine(std::uint8_t bit, const Rect& w)
{
    switch (bit) {
    case kTop: return "y = ymax = " + formatNumber(w.ymax);
    case kBottom: return "y = ymin = " + formatNumber(w.ymin);
    case kRight: return "x = xmax = " + formatNumber(w.xmax);
    default: return "x = xmin = " + formatNumber(w.xmin);
    }
}

// The bit table: T B R L of P1 and P2 and, on later steps, their OR and their AND, with the
// thesis's symbols T(1) … and T(1)+T(2), T(1)·T(2).
void bitTable(Recorder& rec, std::uint8_t c1, std::uint8_t c2, int rows, bool moved1 = false, bool moved2 = false)
{
    MatrixRecord m{"bits", rows, 4, {}, {}, {}};
    const std::uint8_t bits[4] = {kTop, kBottom, kRight, kLeft};
    const char* letters[4] = {"T", "B", "R", "L"};
    const std::string one = "(1" + (moved1 ? kPrime : "") + ")", two = "(2" + (moved2 ? kPrime : "") + ")";
    const std::uint8_t codes[4] = {c1, c2, static_cast<std::uint8_t>(c1 | c2), static_cast<std::uint8_t>(c1 & c2)};
    for (int r = 0; r < rows; ++r)
        for (int k = 0; k < 4; ++k) {
            m.values.push_back(codes[r] & bits[k] ? 1 : 0);
            const std::string t = letters[k];
            m.symbolic.push_back(r == 0   ? t + one
                                 : r == 1 ? t + two
                                 : r == 2 ? t + one + "+" + t + two
                                          : t + one + "\u00b7" + t + two);
        }
    rec.matrix(std::move(m));
}

// The window edges named by `mask`, each along its whole line, with a label at its outer end:
// the edges a step turns on (the bits that decide, the edge cut at). `text` words each one.
template <class Text>
void edgeMarks(Recorder& rec, const Rect& w, std::uint8_t mask, Text text)
{
    if (mask == 0) return;
    const double reach = regionReach(w);
    std::vector<Vec2> lines;
    PointsRecord names{"edge_names", 2, {}, Shape::Labels, Role::Result};
    for (std::uint8_t bit : {kTop, kBottom, kRight, kLeft}) {
        if (!(mask & bit)) continue;
        Vec2 a, b, tip;
        if (bit == kTop || bit == kBottom) {
            const double y = bit == kTop ? w.ymax : w.ymin;
            a = {w.xmin - reach, y}, b = {w.xmax + reach, y}, tip = {w.xmax + 0.8 * reach, y};
        } else {
            const double x = bit == kRight ? w.xmax : w.xmin;
            a = {x, w.ymin - reach}, b = {x, w.ymax + reach}, tip = {x, w.ymax + 0.8 * reach};
        }
        lines.insert(lines.end(), {a, b});
        names.points.emplace_back(Vec3{tip.x, tip.y, 0});
        names.texts.push_back(text(bit));
    }
    rec.points("edge", lines, Shape::Segments, Role::Result);
    rec.points(std::move(names));
}

// "T: P1, P2": an edge and the ends beyond it.
std::string beyondText(std::uint8_t bit, std::uint8_t c1, std::uint8_t c2, bool moved1 = false, bool moved2 = false)
{
    std::string ends;
    if (c1 & bit) ends = endName(1, moved1);
    if (c2 & bit) ends += (ends.empty() ? "" : ", ") + endName(2, moved2);
    return std::string(1, edgeName(bit)) + ": " + ends;
}

// What every step of one segment's walk shares.
struct Walk {
    Recorder& rec;
    const Rect& w;
    int segment;
    std::string segNo, id;
    Vec2 given1, given2;
    std::string edges = {}; // the edges cut at so far, "L, T"
};

using Vars = std::vector<std::pair<std::string, std::string>>;

// The OR and AND tests on the two codes, as decisions (each on a step of its own the first
// time).
void traceCodes(const Walk& t, std::uint8_t c1, std::uint8_t c2, bool splitSteps, Vec2 p1, Vec2 p2)
{
    const std::uint8_t orCode = c1 | c2, andCode = c1 & c2;
    Recorder& rec = t.rec;
    const Value seg = static_cast<std::int64_t>(t.segment);
    const Vars codes = {{"segment", t.segNo}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)},
                        {"or", outcodeBits(orCode)}, {"or_bits", bitLetters(orCode)}};
    auto openStep = [&](const char* test, const std::string& kind, Vars vars, int rows) {
        if (!splitSteps) return false;
        rec.beginStep(t.id + test, kind, std::move(vars));
        drawScene(rec, t.w, p1, p2, Role::Subject);
        endpointMarkers(rec, "endpoints", p1, c1, p2, c2);
        bitTable(rec, c1, c2, rows);
        return true;
    };
    if (openStep(".or", orCode == 0 ? "clip_or_zero" : "clip_or_nonzero", codes, 3))
        edgeMarks(rec, t.w, orCode, [&](std::uint8_t bit) { return beyondText(bit, c1, c2); });
    rec.decision(
        "or_test",
        {{"segment", seg}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)}, {"or", outcodeBits(orCode)}},
        orCode == 0 ? "zero" : "nonzero");
    if (orCode == 0) return;
    const int thesis = thesisCase(c1, c2);
    Vars vars = codes;
    vars.insert(vars.end(), {{"and", outcodeBits(andCode)}, {"and_bits", bitLetters(andCode)},
                             {"bits1", bitLetters(c1)}, {"bits2", bitLetters(c2)},
                             {"inner", c1 == 0 ? "P1" : "P2"}, {"outer", c1 == 0 ? "P2" : "P1"},
                             {"outer_bits", bitLetters(c1 == 0 ? c2 : c1)}});
    const char* kind = thesis == 2 ? "clip_and_outside" : thesis == 4 ? "clip_and_partly" : "clip_and_maybe";
    // The deciding bit's edge when the AND is not 0; else the edges with one end beyond them only.
    if (openStep(".and", kind, std::move(vars), 4))
        edgeMarks(rec, t.w, andCode != 0 ? andCode : orCode, [&](std::uint8_t bit) { return beyondText(bit, c1, c2); });
    rec.decision(
        "and_test",
        {{"segment", seg}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)}, {"and", outcodeBits(andCode)}},
        andCode != 0 ? "nonzero" : "zero");
}

// "x = x1 + (x2 − x1)·(ymax − y1) / (y2 − y1)" with the numbers in: where the segment meets an
// edge's line, `u` running along the edge and `v` across it.
std::string cutFormula(const char* u, double u1, double u2, double bound, double v1, double v2)
{
    const std::string m = " \u2212 ";
    return std::string(u) + " = " + formulaNumber(u1) + " + (" + formulaNumber(u2) + m + formulaTerm(u1) + ")\u00b7(" +
           formulaNumber(bound) + m + formulaTerm(v1) + ") / (" + formulaNumber(v2) + m + formulaTerm(v1) + ")";
}

// cutAtEdge's formula with the numbers in, read from a = P1 to b = P2 whichever moves.
std::string cutFormulaFor(const Cut& c, Vec2 a, Vec2 b)
{
    if (c.edge == 'T' || c.edge == 'B') return cutFormula("x", a.x, b.x, c.at.y, a.y, b.y);
    return cutFormula("y", a.y, b.y, c.at.x, a.x, b.x);
}

// The first edge a code names, in the order T B R L.
std::uint8_t firstBit(std::uint8_t code)
{
    for (std::uint8_t bit : {kTop, kBottom, kRight, kLeft})
        if (code & bit) return bit;
    return 0;
}

// When a cut point's code names an edge it is past by no more than rounding (a segment through a
// corner), that edge and the distance: the step says why a point printed on the window is outside.
std::optional<std::pair<char, double>> roundingOvershoot(Vec2 p, std::uint8_t code, const Rect& w, Vec2 a, Vec2 b)
{
    if (code == 0) return std::nullopt;
    const double magnitude = std::max({std::abs(w.xmin), std::abs(w.xmax), std::abs(w.ymin), std::abs(w.ymax),
                                       std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
    const double hair = 16 * std::numeric_limits<double>::epsilon() * magnitude;
    const std::uint8_t bit = firstBit(code);
    const double by = clip::pastEdge(p, bit, w);
    if (by > hair) return std::nullopt;
    return std::pair{edgeName(bit), by};
}

// Cut k as a step: the kept part, the formula in numbers, the new codes and their OR and AND
// (what happens next is the step's kind), and any snap.
void cutStep(Walk& t, int k, bool first, const Cut& cut, const Snap& snap, std::array<Vec2, 2> before, Vec2 p1,
             Vec2 p2, std::uint8_t c1, std::uint8_t c2)
{
    Recorder& rec = t.rec;
    const std::string ks = std::to_string(k), edge(1, cut.edge);
    t.edges += (t.edges.empty() ? "" : ", ") + edge;
    const bool moved1 = p1 != t.given1, moved2 = p2 != t.given2;
    const std::uint8_t orCode = c1 | c2, andCode = c1 & c2;
    // What the tests say of the new codes: drawn, discarded, or cut again at the next edge.
    const char* kind = orCode == 0 ? "clip_edge_inside" : andCode != 0 ? "clip_edge_outside" : "clip_edge_again";
    const bool nextFirst = c1 != 0;
    const std::uint8_t nextBit = firstBit(nextFirst ? c1 : c2);
    const Vec2 q = first ? p1 : p2;
    const std::uint8_t code = first ? c1 : c2, otherCode = first ? c2 : c1;
    rec.beginStep(t.id + ".clip" + ks, kind,
                  {{"segment", t.segNo},
                   {"edge", edge},
                   {"endpoint", first ? "1" : "2"},
                   {"k", ks},
                   {"moved", endName(first ? 1 : 2, true)},
                   {"from", pointText(first ? before[0] : before[1])},
                   {"at", pointText(q)},
                   {"line", edgeLine(cut.bit, t.w)},
                   {"code", outcodeBits(code)},
                   {"other", first ? endName(2, moved2) : endName(1, moved1)},
                   {"other_code", outcodeBits(otherCode)},
                   {"or", outcodeBits(orCode)},
                   {"and", outcodeBits(andCode)},
                   {"and_bits", bitLetters(andCode)},
                   {"next", nextBit ? endName(nextFirst ? 1 : 2, nextFirst ? moved1 : moved2) : ""},
                   {"next_edge", nextBit ? std::string(1, edgeName(nextBit)) : ""}});
    drawScene(rec, t.w, t.given1, t.given2, Role::Ghost);
    // The part still kept: what this cut is about. One name for the kept part on every step, so
    // that it keeps one colour from the cuts to the summary.
    const std::array<Vec2, 2> kept = {p1, p2};
    rec.points("clipped", kept, Shape::Polyline, Role::Subject);
    endpointMarkers(rec, "endpoints", p1, c1, p2, c2, moved1, moved2);
    edgeMarks(rec, t.w, cut.bit, [&](std::uint8_t bit) { return std::string(1, edgeName(bit)) + ": " + edgeLine(bit, t.w); });
    const bool alongX = cut.edge == 'T' || cut.edge == 'B';
    rec.scalar(alongX ? "x_new" : "y_new", alongX ? cut.at.x : cut.at.y, cutFormulaFor(cut, before[0], before[1]));
    bitTable(rec, c1, c2, 4, moved1, moved2);
    const std::int64_t endpoint = first ? 1 : 2;
    rec.decision("intersect",
                 {{"segment", static_cast<std::int64_t>(t.segment)},
                  {"endpoint", endpoint},
                  {"edge", edge},
                  {"x", q.x},
                  {"y", q.y},
                  {"code", outcodeBits(code)}},
                 "moved");
    if (const auto hair = roundingOvershoot(q, code, t.w, t.given1, t.given2))
        rec.decision(
            "hair",
            {{"endpoint", endpoint}, {"edge", std::string(1, hair->first)}, {"by", scientificNumber(hair->second)}},
            "cut_again");
    if (snap.edge)
        rec.decision("snap",
                     {{"endpoint", endpoint}, {"edge", std::string(1, snap.edge)}, {"by", scientificNumber(snap.by)}},
                     "snapped");
}

// The last step of a segment: its visible part and what was cut away, or all of it discarded;
// the kind says which way it came (whole, part after cuts, discarded at once or after a cut).
void resultStep(const Walk& t, const ClipResult& r, Vec2 p1, Vec2 p2, std::uint8_t c1, std::uint8_t c2)
{
    const std::uint8_t andCode = c1 & c2;
    const int thesis = thesisCase(outcode(t.given1, t.w), outcode(t.given2, t.w));
    const char* kind = r.visible ? (r.intersections == 0 ? "clip_result_whole"
                                    : thesis == 4        ? "clip_result_part"
                                                         : "clip_result_cross")
                                 : (r.intersections == 0 ? "clip_result_none" : "clip_result_none_after_cut");
    const std::string part = r.visible ? pointText(r.a) + " \u2013 " + pointText(r.b) : "\u2014";
    t.rec.beginStep(t.id + ".result", kind,
                    {{"segment", t.segNo},
                     {"case", std::to_string(thesis)},
                     {"cuts", std::to_string(r.intersections)},
                     {"edges", t.edges.empty() ? "\u2014" : t.edges},
                     {"part", part},
                     {"p1", endName(1, p1 != t.given1)},
                     {"p2", endName(2, p2 != t.given2)},
                     {"code1", outcodeBits(c1)},
                     {"code2", outcodeBits(c2)},
                     {"and", outcodeBits(andCode)},
                     {"and_bits", bitLetters(andCode)}});
    // No ghost of the given segment here: the visible part and the parts cut away are all of it.
    recordWindowRegions(t.rec, t.w, Role::Reference);
    if (r.visible) {
        // What the cuts took away, on either side of the visible part.
        std::vector<Vec2> away;
        if (t.given1 != r.a) away.insert(away.end(), {t.given1, r.a});
        if (t.given2 != r.b) away.insert(away.end(), {r.b, t.given2});
        if (!away.empty()) t.rec.points("cut_away", away, Shape::Segments, Role::Discarded);
    } else {
        const std::array<Vec2, 2> all = {t.given1, t.given2};
        t.rec.points("discarded", all, Shape::Polyline, Role::Discarded);
        // The ends as the AND test last saw them, with the codes that share a bit.
        endpointMarkers(t.rec, "endpoints", p1, c1, p2, c2, p1 != t.given1, p2 != t.given2);
        // The edge both ends lie beyond: the bit that discarded it.
        edgeMarks(t.rec, t.w, andCode,
                  [&](std::uint8_t bit) { return beyondText(bit, c1, c2, p1 != t.given1, p2 != t.given2); });
    }
    t.rec.segment(SegmentRecord{"clipped", {{"segment", static_cast<std::int64_t>(t.segment)}}, r.visible, r.a, r.b});
}

// The region of each endpoint, its four bits in the order T B R L.
void outcodesStep(const Walk& t, std::uint8_t c1, std::uint8_t c2)
{
    t.rec.beginStep(t.id + ".outcodes", "clip_outcodes",
                    {{"segment", t.segNo},
                     {"p1", pointText(t.given1)},
                     {"p2", pointText(t.given2)},
                     {"code1", outcodeBits(c1)},
                     {"code2", outcodeBits(c2)},
                     {"why1", codeReason(t.given1, t.w)},
                     {"why2", codeReason(t.given2, t.w)}});
    drawScene(t.rec, t.w, t.given1, t.given2, Role::Subject);
    endpointMarkers(t.rec, "endpoints", t.given1, c1, t.given2, c2);
    bitTable(t.rec, c1, c2, 2);
    edgeMarks(t.rec, t.w, c1 | c2, [&](std::uint8_t bit) { return beyondText(bit, c1, c2); });
    for (int e = 1; e <= 2; ++e) {
        const Vec2 p = e == 1 ? t.given1 : t.given2;
        const std::uint8_t c = e == 1 ? c1 : c2;
        t.rec.decision("endpoint_code",
                       {{"endpoint", static_cast<std::int64_t>(e)},
                        {"x", p.x},
                        {"y", p.y},
                        {"T", bool(c & kTop)},
                        {"B", bool(c & kBottom)},
                        {"R", bool(c & kRight)},
                        {"L", bool(c & kLeft)},
                        {"code", outcodeBits(c)}},
                       c == 0 ? "inside" : "outside");
    }
}

// A traced segment's walk begun: its group and its first step, the endpoints' codes.
Walk beginWalk(Recorder& rec, const Rect& w, int segment, Vec2 p1, Vec2 p2)
{
    const std::string segNo = std::to_string(segment + 1);
    Walk t{rec, w, segment, segNo, "seg" + segNo, p1, p2};
    rec.beginGroup(t.id);
    outcodesStep(t, outcode(p1, w), outcode(p2, w));
    return t;
}

// clip_loop's trace for a recorder: each test, cut and result of one segment's walk as its steps.
struct Traced {
    Walk& t;
    void tested(std::uint8_t c1, std::uint8_t c2, bool first, Vec2 p1, Vec2 p2)
    {
        traceCodes(t, c1, c2, first, p1, p2);
        if (!first) return;
        const int thesis = thesisCase(c1, c2);
        t.rec.decision("outcode",
                       {{"segment", static_cast<std::int64_t>(t.segment)},
                        {"code1", outcodeBits(c1)},
                        {"code2", outcodeBits(c2)},
                        {"case", static_cast<std::int64_t>(thesis)}},
                       "case" + std::to_string(thesis));
    }
    void cut(int k, bool first, const Cut& cut, const Snap& snap, const std::array<Vec2, 2>& before, Vec2 p1,
             Vec2 p2, std::uint8_t c1, std::uint8_t c2)
    {
        cutStep(t, k, first, cut, snap, before, p1, p2, c1, c2);
    }
    void result(const ClipResult& r, Vec2 p1, Vec2 p2, std::uint8_t c1, std::uint8_t c2)
    {
        resultStep(t, r, p1, p2, c1, c2);
        t.rec.endGroup();
    }
};

} // namespace

ClipResult clipSegment(Vec2 p1, Vec2 p2, const Rect& w, Recorder* rec, int segment)
{
    if (!rec) return clipSegment(p1, p2, w);
    Walk walk = beginWalk(*rec, w, segment, p1, p2);
    Traced trace{walk};
    return clip::clipWith(p1, p2, w, trace);
}

std::vector<Vec2> clipSegments(const std::vector<Vec2>& pairs, const Rect& window)
{
    std::vector<Vec2> kept;
    for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
        const ClipResult c = clipSegment(pairs[i], pairs[i + 1], window);
        if (c.visible) kept.insert(kept.end(), {c.a, c.b});
    }
    return kept;
}

} // namespace cg
