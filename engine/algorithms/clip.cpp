#include "algorithms/clip.hpp"

#include "core/text.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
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
    m.texts = {"P1" + (moved1 ? prime : "") + "  " + outcodeBits(c1), "P2" + (moved2 ? prime : "") + "  " + outcodeBits(c2)};
    rec.points(std::move(m));
}

// The OR and AND tests on the two codes, as decisions (each on a step of its own the first
// time, `segNo` counting from 1); returns the verdict.
OutcodeVerdict testCodes(Recorder* rec, int segment, std::uint8_t c1, std::uint8_t c2, bool splitSteps,
                         const std::string& segNo, const Rect& w, Vec2 p1, Vec2 p2)
{
    const std::uint8_t orCode = c1 | c2, andCode = c1 & c2;
    const OutcodeVerdict v = orCode == 0    ? OutcodeVerdict::Inside
                             : andCode != 0 ? OutcodeVerdict::Outside
                                            : OutcodeVerdict::Partial;
    if (!rec) return v;
    const Value seg = static_cast<std::int64_t>(segment);
    auto openStep = [&](const char* test, const char* kind) {
        if (!splitSteps) return;
        rec->beginStep("seg" + segNo + test, kind, {{"segment", segNo}});
        drawScene(*rec, w, p1, p2, Role::Subject);
        endpointMarkers(*rec, "endpoints", p1, c1, p2, c2);
    };
    openStep(".or", "clip_or");
    rec->decision(
        "or_test",
        {{"segment", seg}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)}, {"or", outcodeBits(orCode)}},
        orCode == 0 ? "zero" : "nonzero");
    if (orCode == 0) return v;
    openStep(".and", "clip_and");
    rec->decision(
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
    return std::string(u) + " = " + formulaNumber(u1) + " + (" + formulaNumber(u2) + m + formulaTerm(u1) +
           ")\u00b7(" + formulaNumber(bound) + m + formulaTerm(v1) + ") / (" + formulaNumber(v2) + m +
           formulaTerm(v1) + ")";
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

} // namespace

ClipResult clipSegment(Vec2 p1, Vec2 p2, const Rect& w, Recorder* rec, int segment)
{
    ClipResult r;
    const Vec2 given1 = p1, given2 = p2;
    std::uint8_t c1 = outcode(p1, w), c2 = outcode(p2, w);
    // The trace's names; a silent run builds no strings.
    const std::string segNo = rec ? std::to_string(segment + 1) : std::string();
    const std::string id = rec ? "seg" + segNo : std::string();

    // The region of each endpoint, its four bits in the order T B R L.
    if (rec) {
        rec->beginGroup(id);
        rec->beginStep(id + ".outcodes", "clip_outcodes", {{"segment", segNo}});
        drawScene(*rec, w, p1, p2, Role::Subject);
        endpointMarkers(*rec, "endpoints", p1, c1, p2, c2);
        for (int e = 1; e <= 2; ++e) {
            const Vec2 p = e == 1 ? p1 : p2;
            const std::uint8_t c = e == 1 ? c1 : c2;
            rec->decision("endpoint_code",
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

    // The thesis's decision: OR = 0 wholly inside, AND ≠ 0 wholly outside, else undecided.
    r.verdict = testCodes(rec, segment, c1, c2, true, segNo, w, p1, p2);
    if (rec) {
        rec->decision(
            "outcode",
            {{"segment", static_cast<std::int64_t>(segment)}, {"code1", outcodeBits(c1)}, {"code2", outcodeBits(c2)}},
            verdictName(r.verdict));
    }

    // Cohen–Sutherland: move an outside endpoint onto the first edge its code names, retest.
    OutcodeVerdict now = r.verdict;
    while (now == OutcodeVerdict::Partial) {
        const bool first = c1 != 0;
        Vec2& p = first ? p1 : p2;
        std::uint8_t& c = first ? c1 : c2;
        const Vec2 a = p1, b = p2; // before the move, for the formula
        Vec2 q;
        const char* edge = "";
        std::string formula;
        // The edge chosen has the other endpoint on its inside, so the divisor is not zero.
        if (c & kTop) {
            edge = "T";
            q = {a.x + (b.x - a.x) * (w.ymax - a.y) / (b.y - a.y), w.ymax};
            if (rec) formula = cutFormula("x", a.x, b.x, w.ymax, a.y, b.y);
        } else if (c & kBottom) {
            edge = "B";
            q = {a.x + (b.x - a.x) * (w.ymin - a.y) / (b.y - a.y), w.ymin};
            if (rec) formula = cutFormula("x", a.x, b.x, w.ymin, a.y, b.y);
        } else if (c & kRight) {
            edge = "R";
            q = {w.xmax, a.y + (b.y - a.y) * (w.xmax - a.x) / (b.x - a.x)};
            if (rec) formula = cutFormula("y", a.y, b.y, w.xmax, a.x, b.x);
        } else {
            edge = "L";
            q = {w.xmin, a.y + (b.y - a.y) * (w.xmin - a.x) / (b.x - a.x)};
            if (rec) formula = cutFormula("y", a.y, b.y, w.xmin, a.x, b.x);
        }
        p = q;
        c = outcode(p, w);
        ++r.intersections;
        if (rec) {
            const std::string k = std::to_string(r.intersections);
            rec->beginStep(id + ".clip" + k, "clip_edge",
                           {{"segment", segNo}, {"edge", edge}, {"endpoint", first ? "1" : "2"}, {"k", k}});
            drawScene(*rec, w, given1, given2, Role::Ghost);
            // The part still kept: what this cut is about. One name for the kept part on every
            // step, so that it keeps one colour from the cuts to the summary.
            const std::array<Vec2, 2> kept = {p1, p2};
            rec->points("clipped", kept, Shape::Polyline, Role::Subject);
            endpointMarkers(*rec, "endpoints", p1, c1, p2, c2, p1 != given1, p2 != given2);
            rec->scalar(edge[0] == 'T' || edge[0] == 'B' ? "x_new" : "y_new",
                        edge[0] == 'T' || edge[0] == 'B' ? q.x : q.y, formula);
            rec->decision("intersect",
                          {{"segment", static_cast<std::int64_t>(segment)},
                           {"endpoint", static_cast<std::int64_t>(first ? 1 : 2)},
                           {"edge", std::string(edge)},
                           {"x", q.x},
                           {"y", q.y},
                           {"code", outcodeBits(c)}},
                          "moved");
        }
        now = testCodes(rec, segment, c1, c2, false, segNo, w, p1, p2);
    }

    r.visible = now == OutcodeVerdict::Inside;
    if (r.visible) {
        r.a = p1;
        r.b = p2;
    }
    if (rec) {
        rec->beginStep(id + ".result", "clip_result", {{"segment", segNo}});
        // No ghost of the given segment here: the visible part and the parts cut away are all of it.
        recordWindowRegions(*rec, w, Role::Reference);
        if (r.visible) {
            // What the cuts took away, on either side of the visible part.
            std::vector<Vec2> away;
            if (given1 != r.a) away.insert(away.end(), {given1, r.a});
            if (given2 != r.b) away.insert(away.end(), {r.b, given2});
            if (!away.empty()) rec->points("cut_away", away, Shape::Segments, Role::Discarded);
        } else {
            const std::array<Vec2, 2> all = {given1, given2};
            rec->points("discarded", all, Shape::Polyline, Role::Discarded);
        }
        rec->segment(SegmentRecord{"clipped", {{"segment", static_cast<std::int64_t>(segment)}}, r.visible, r.a, r.b});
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
