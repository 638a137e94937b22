#include "algorithms/clip.hpp"

#include "core/text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace cg {

std::uint8_t outcode(Vec2 p, const Rect& w)
{
    std::uint8_t c = 0;
    if (p.y > w.ymax) c |= kTop;
    if (p.y < w.ymin) c |= kBottom;
    if (p.x > w.xmax) c |= kRight;
    if (p.x < w.xmin) c |= kLeft;
    return c;
}

std::string outcodeBits(std::uint8_t c)
{
    return {c & kTop ? '1' : '0', c & kBottom ? '1' : '0', c & kRight ? '1' : '0', c & kLeft ? '1' : '0'};
}

void recordWindowRegions(Recorder& rec, const Rect& w, Role codesRole)
{
    if (!rec.tracing()) return; // nine codes' strings, for a trace only
    rec.points("window", corners(w), Shape::Polygon, Role::Reference);
    // The edges' lines reach a little past the window: enough to show the nine regions.
    const double reach = 0.6 * std::max(w.width(), w.height()), ex = reach, ey = reach;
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

// The endpoints with their codes; an endpoint that a cut has moved is marked ′ (P1′), the
// other keeps its name.
void endpointMarkers(Recorder& rec, const char* name, Vec2 p1, std::uint8_t c1, Vec2 p2, std::uint8_t c2,
                     bool moved1 = false, bool moved2 = false)
{
    PointsRecord m{name, 2, {}, Shape::Markers, Role::Subject};
    m.points = {Vec3{p1.x, p1.y, 0}, Vec3{p2.x, p2.y, 0}};
    const std::string prime = "\u2032";
    m.texts = {"P1" + (moved1 ? prime : "") + "  " + outcodeBits(c1),
               "P2" + (moved2 ? prime : "") + "  " + outcodeBits(c2)};
    rec.points(std::move(m));
}

// What every step of one segment's walk shares.
struct Walk {
    Recorder& rec;
    const Rect& w;
    int segment;
    std::string segNo, id;
    Vec2 given1, given2;
};

// The OR and AND tests on the two codes, as decisions (each on a step of its own the first
// time); returns the verdict.
OutcodeVerdict testCodes(const Walk* t, std::uint8_t c1, std::uint8_t c2, bool splitSteps, Vec2 p1, Vec2 p2)
{
    const std::uint8_t orCode = c1 | c2, andCode = c1 & c2;
    const OutcodeVerdict v = orCode == 0    ? OutcodeVerdict::Inside
                             : andCode != 0 ? OutcodeVerdict::Outside
                                            : OutcodeVerdict::Partial;
    if (!t) return v;
    Recorder& rec = t->rec;
    const Value seg = static_cast<std::int64_t>(t->segment);
    auto openStep = [&](const char* test, const char* kind) {
        if (!splitSteps) return;
        rec.beginStep(t->id + test, kind, {{"segment", t->segNo}});
        drawScene(rec, t->w, p1, p2, Role::Subject);
        endpointMarkers(rec, "endpoints", p1, c1, p2, c2);
    };
    openStep(".or", "clip_or");
    rec.decision(
        "or_test",
        {{"segment", seg}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)}, {"or", outcodeBits(orCode)}},
        orCode == 0 ? "zero" : "nonzero");
    if (orCode == 0) return v;
    openStep(".and", "clip_and");
    rec.decision(
        "and_test",
        {{"segment", seg}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)}, {"and", outcodeBits(andCode)}},
        andCode != 0 ? "nonzero" : "zero");
    return v;
}

// "x = x1 + (x2 − x1)·(ymax − y1) / (y2 − y1)" with the numbers in: where the segment meets an
// edge's line, `u` running along the edge and `v` across it.
std::string cutFormula(const char* u, double u1, double u2, double bound, double v1, double v2)
{
    const std::string m = " \u2212 ";
    return std::string(u) + " = " + formulaNumber(u1) + " + (" + formulaNumber(u2) + m + formulaTerm(u1) + ")\u00b7(" +
           formulaNumber(bound) + m + formulaTerm(v1) + ") / (" + formulaNumber(v2) + m + formulaTerm(v1) + ")";
}

const char* verdictName(OutcodeVerdict v)
{
    switch (v) {
    case OutcodeVerdict::Inside: return "inside";
    case OutcodeVerdict::Outside: return "outside";
    case OutcodeVerdict::Partial: return "partial";
    }
    return "";
}

// Two endpoints, one cut on each axis: the loop's bound, which no input can pass.
constexpr int kMaxCuts = 4;
constexpr std::uint8_t kAxisY = kTop | kBottom, kAxisX = kRight | kLeft;

// An endpoint moved onto the line of one window edge.
struct Cut {
    char edge = 'T';
    std::uint8_t bit = kTop;
    Vec2 at;
};

// Where a–b meets the first edge that `code` (the moving endpoint's) names, in the order T B R L.
// The edge chosen has the other endpoint on its inside, so the divisor is not zero.
Cut cutAtEdge(Vec2 a, Vec2 b, std::uint8_t code, const Rect& w)
{
    if (code & (kTop | kBottom)) {
        const double y = code & kTop ? w.ymax : w.ymin;
        return {
            code & kTop ? 'T' : 'B', code & kTop ? kTop : kBottom, {a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}};
    }
    const double x = code & kRight ? w.xmax : w.xmin;
    return {
        code & kRight ? 'R' : 'L', code & kRight ? kRight : kLeft, {x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}};
}

// cutAtEdge's formula with the numbers in, read from a = P1 to b = P2 whichever moves.
std::string cutFormulaFor(const Cut& c, Vec2 a, Vec2 b)
{
    if (c.edge == 'T' || c.edge == 'B') return cutFormula("x", a.x, b.x, c.at.y, a.y, b.y);
    return cutFormula("y", a.y, b.y, c.at.x, a.x, b.x);
}

std::uint8_t axisOf(std::uint8_t edgeBit) { return edgeBit & kAxisY ? kAxisY : kAxisX; }

// What rounding did to a cut point, and what was done about it.
struct Snap {
    Vec2 at;
    std::uint8_t code = 0; // the code before any snap
    char edge = 0;         // the edge it was set onto; 0 when it needed none
    double by = 0;         // how far outside rounding had left it
};

// The letter of an edge's bit, and how far `p` is past that edge (positive outside).
char edgeName(std::uint8_t bit) { return bit == kTop ? 'T' : bit == kBottom ? 'B' : bit == kRight ? 'R' : 'L'; }

double pastEdge(Vec2 p, std::uint8_t bit, const Rect& w)
{
    return bit == kTop ? p.y - w.ymax : bit == kBottom ? w.ymin - p.y : bit == kRight ? p.x - w.xmax : w.xmin - p.x;
}

// The first edge a code names, in the order T B R L.
std::uint8_t firstBit(std::uint8_t code)
{
    for (std::uint8_t bit : {kTop, kBottom, kRight, kLeft})
        if (code & bit) return bit;
    return 0;
}

// An endpoint cut on an axis before lies on that axis's edge line and moves towards the other
// endpoint, which is inside that edge: in exact arithmetic it stays within the axis's range. Past
// it, either rounding did it (set the point onto the edge) or the other endpoint is past the same
// edge and the AND test rejects the segment (leave it). So no endpoint is cut twice on one axis.
Snap snapToCutAxes(Vec2 p, std::uint8_t code, std::uint8_t cutAxes, std::uint8_t otherCode, const Rect& w)
{
    Snap s{p, code};
    for (std::uint8_t bit : {kTop, kBottom, kRight, kLeft}) {
        if (!(code & cutAxes & ~otherCode & bit)) continue;
        s.edge = edgeName(bit);
        s.by = pastEdge(p, bit, w);
        if (bit & kAxisY)
            s.at.y = bit == kTop ? w.ymax : w.ymin;
        else
            s.at.x = bit == kRight ? w.xmax : w.xmin;
    }
    return s;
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
    const double by = pastEdge(p, bit, w);
    if (by > hair) return std::nullopt;
    return std::pair{edgeName(bit), by};
}

// Cut k as a step: the kept part, the formula in numbers, the new code, and any snap.
void cutStep(const Walk& t, int k, bool first, const Cut& cut, const Snap& snap, std::array<Vec2, 2> before, Vec2 p1,
             Vec2 p2, std::uint8_t c1, std::uint8_t c2)
{
    Recorder& rec = t.rec;
    const std::string ks = std::to_string(k), edge(1, cut.edge);
    rec.beginStep(t.id + ".clip" + ks, "clip_edge",
                  {{"segment", t.segNo}, {"edge", edge}, {"endpoint", first ? "1" : "2"}, {"k", ks}});
    drawScene(rec, t.w, t.given1, t.given2, Role::Ghost);
    // The part still kept: what this cut is about. One name for the kept part on every step, so
    // that it keeps one colour from the cuts to the summary.
    const std::array<Vec2, 2> kept = {p1, p2};
    rec.points("clipped", kept, Shape::Polyline, Role::Subject);
    endpointMarkers(rec, "endpoints", p1, c1, p2, c2, p1 != t.given1, p2 != t.given2);
    const bool alongX = cut.edge == 'T' || cut.edge == 'B';
    rec.scalar(alongX ? "x_new" : "y_new", alongX ? cut.at.x : cut.at.y, cutFormulaFor(cut, before[0], before[1]));
    const Vec2 q = first ? p1 : p2;
    const std::int64_t endpoint = first ? 1 : 2;
    rec.decision("intersect",
                 {{"segment", static_cast<std::int64_t>(t.segment)},
                  {"endpoint", endpoint},
                  {"edge", edge},
                  {"x", q.x},
                  {"y", q.y},
                  {"code", outcodeBits(first ? c1 : c2)}},
                 "moved");
    if (const auto hair = roundingOvershoot(q, first ? c1 : c2, t.w, t.given1, t.given2))
        rec.decision(
            "hair",
            {{"endpoint", endpoint}, {"edge", std::string(1, hair->first)}, {"by", scientificNumber(hair->second)}},
            "cut_again");
    if (snap.edge)
        rec.decision("snap",
                     {{"endpoint", endpoint}, {"edge", std::string(1, snap.edge)}, {"by", scientificNumber(snap.by)}},
                     "snapped");
}

// The last step of a segment: its visible part and what was cut away, or all of it discarded.
void resultStep(const Walk& t, const ClipResult& r)
{
    t.rec.beginStep(t.id + ".result", "clip_result", {{"segment", t.segNo}});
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
    }
    t.rec.segment(SegmentRecord{"clipped", {{"segment", static_cast<std::int64_t>(t.segment)}}, r.visible, r.a, r.b});
}

// The region of each endpoint, its four bits in the order T B R L.
void outcodesStep(const Walk& t, std::uint8_t c1, std::uint8_t c2)
{
    t.rec.beginStep(t.id + ".outcodes", "clip_outcodes", {{"segment", t.segNo}});
    drawScene(t.rec, t.w, t.given1, t.given2, Role::Subject);
    endpointMarkers(t.rec, "endpoints", t.given1, c1, t.given2, c2);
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
[[gnu::noinline]] std::unique_ptr<Walk> beginWalk(Recorder& rec, const Rect& w, int segment, Vec2 p1, Vec2 p2,
                                                  std::uint8_t c1, std::uint8_t c2)
{
    const std::string segNo = std::to_string(segment + 1);
    auto t = std::make_unique<Walk>(Walk{rec, w, segment, segNo, "seg" + segNo, p1, p2});
    rec.beginGroup(t->id);
    outcodesStep(*t, c1, c2);
    return t;
}

} // namespace

ClipResult clipSegment(Vec2 p1, Vec2 p2, const Rect& w, Recorder* rec, int segment)
{
    ClipResult r;
    std::uint8_t c1 = outcode(p1, w), c2 = outcode(p2, w);
    // The trace's names, on the heap: a silent run builds no strings and keeps its frame small.
    const std::unique_ptr<Walk> t = rec ? beginWalk(*rec, w, segment, p1, p2, c1, c2) : nullptr;
    const Walk* walk = t.get();

    // The thesis's decision: OR = 0 wholly inside, AND ≠ 0 wholly outside, else undecided.
    r.verdict = testCodes(walk, c1, c2, true, p1, p2);
    if (rec) {
        rec->decision(
            "outcode",
            {{"segment", static_cast<std::int64_t>(segment)}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)}},
            verdictName(r.verdict));
    }

    // Cohen–Sutherland: move an outside endpoint onto the first edge its code names, retest.
    // Each endpoint is cut at most once on each axis (see snapToCutAxes), so at most four cuts.
    OutcodeVerdict now = r.verdict;
    std::uint8_t cutAxes1 = 0, cutAxes2 = 0;
    while (now == OutcodeVerdict::Partial && r.intersections < kMaxCuts) {
        const bool first = c1 != 0;
        const std::array<Vec2, 2> before = {p1, p2};
        const Cut cut = cutAtEdge(p1, p2, first ? c1 : c2, w);
        std::uint8_t& cutAxes = first ? cutAxes1 : cutAxes2;
        cutAxes |= axisOf(cut.bit);
        const Snap snap = snapToCutAxes(cut.at, outcode(cut.at, w), cutAxes, first ? c2 : c1, w);
        const std::uint8_t code = snap.edge ? outcode(snap.at, w) : snap.code;
        if (first)
            p1 = snap.at, c1 = code;
        else
            p2 = snap.at, c2 = code;
        ++r.intersections;
        if (t) cutStep(*t, r.intersections, first, cut, snap, before, p1, p2, c1, c2);
        now = testCodes(walk, c1, c2, false, p1, p2);
    }
    // Unreachable by snapToCutAxes's argument; kept so that no input can ever loop.
    if (now == OutcodeVerdict::Partial) now = OutcodeVerdict::Outside;

    r.visible = now == OutcodeVerdict::Inside;
    if (r.visible) {
        r.a = p1;
        r.b = p2;
    }
    if (t) {
        resultStep(*t, r);
        rec->endGroup();
    }
    return r;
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
