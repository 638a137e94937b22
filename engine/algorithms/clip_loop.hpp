// Cohen–Sutherland's loop itself (§2.1.4.1), written once for the traced and the silent clipper:
// `clipWith` tells its Trace of each test, cut and result. clip.cpp's trace turns them into the
// lesson's steps; Quiet is told nothing, so the silent clipSegment inlines into its caller.
#pragma once

#include "core/geometry.hpp"

#include <array>
#include <cstdint>

namespace cg {

// The outcode's four bits, read in the thesis's order T B R L as a binary number.
enum OutcodeBit : std::uint8_t { kTop = 8, kBottom = 4, kRight = 2, kLeft = 1 };

// Points on the window's edge count as inside: each test is strict.
inline std::uint8_t outcode(Vec2 p, const Rect& w)
{
    return static_cast<std::uint8_t>((p.y > w.ymax) << 3 | (p.y < w.ymin) << 2 | (p.x > w.xmax) << 1 |
                                     (p.x < w.xmin));
}

// What the outcode tests say before any intersection: line 1, lines 2–3, lines 4–6 of fig 2.6.
enum class OutcodeVerdict { Inside, Outside, Partial };

struct ClipResult {
    OutcodeVerdict verdict = OutcodeVerdict::Inside;
    bool visible = false;
    Vec2 a, b; // the visible part, endpoints in the segment's own order
    int intersections = 0;
};

namespace clip {

// Two endpoints, one cut on each axis: the loop's bound, which no input can pass.
inline constexpr int kMaxCuts = 4;
inline constexpr std::uint8_t kAxisY = kTop | kBottom, kAxisX = kRight | kLeft;

// The OR test (0: wholly inside), then the AND test (not 0: wholly outside).
inline OutcodeVerdict verdictOf(std::uint8_t c1, std::uint8_t c2)
{
    return (c1 | c2) == 0 ? OutcodeVerdict::Inside : (c1 & c2) != 0 ? OutcodeVerdict::Outside : OutcodeVerdict::Partial;
}

// The letter of an edge's bit.
inline char edgeName(std::uint8_t bit) { return bit == kTop ? 'T' : bit == kBottom ? 'B' : bit == kRight ? 'R' : 'L'; }

inline std::uint8_t axisOf(std::uint8_t edgeBit) { return edgeBit & kAxisY ? kAxisY : kAxisX; }

// An endpoint moved onto the line of one window edge.
struct Cut {
    char edge = 'T';
    std::uint8_t bit = kTop;
    Vec2 at;
};

// Where a–b meets the first edge that `code` (the moving endpoint's) names, in the order T B R L.
// The edge chosen has the other endpoint on its inside, so the divisor is not zero.
inline Cut cutAtEdge(Vec2 a, Vec2 b, std::uint8_t code, const Rect& w)
{
    if (code & kAxisY) {
        const bool top = code & kTop;
        const double y = top ? w.ymax : w.ymin;
        return {top ? 'T' : 'B', top ? kTop : kBottom, {a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}};
    }
    const bool right = code & kRight;
    const double x = right ? w.xmax : w.xmin;
    return {right ? 'R' : 'L', right ? kRight : kLeft, {x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}};
}

// How far p is past the edge of `bit` (negative: inside it).
inline double pastEdge(Vec2 p, std::uint8_t bit, const Rect& w)
{
    return bit == kTop ? p.y - w.ymax : bit == kBottom ? w.ymin - p.y : bit == kRight ? p.x - w.xmax : w.xmin - p.x;
}

// What rounding did to a cut point, and what was done about it.
struct Snap {
    Vec2 at;
    std::uint8_t code = 0; // the code before any snap
    char edge = 0;         // the edge it was set onto; 0 when it needed none
    double by = 0;         // how far outside rounding had left it
};

// An endpoint cut on an axis before lies on that axis's edge line and moves towards the other
// endpoint, which is inside that edge: in exact arithmetic it stays within the axis's range. Past
// it, either rounding did it (set the point onto the edge) or the other endpoint is past the same
// edge and the AND test rejects the segment (leave it). So no endpoint is cut twice on one axis.
inline Snap snapToCutAxes(Vec2 p, std::uint8_t code, std::uint8_t cutAxes, std::uint8_t otherCode, const Rect& w)
{
    Snap s{p, code};
    const std::uint8_t past = code & cutAxes & ~otherCode;
    if (past == 0) return s; // the usual case: nothing to set back
    for (std::uint8_t bit : {kTop, kBottom, kRight, kLeft}) {
        if (!(past & bit)) continue;
        s.edge = edgeName(bit);
        s.by = pastEdge(p, bit, w);
        if (bit & kAxisY)
            s.at.y = bit == kTop ? w.ymax : w.ymin;
        else
            s.at.x = bit == kRight ? w.xmax : w.xmin;
    }
    return s;
}

// A trace that is told nothing: the silent clipper.
struct Quiet {
    void tested(std::uint8_t, std::uint8_t, bool, Vec2, Vec2) {}
    void cut(int, bool, const Cut&, const Snap&, const std::array<Vec2, 2>&, Vec2, Vec2, std::uint8_t, std::uint8_t) {}
    void result(const ClipResult&, Vec2, Vec2, std::uint8_t, std::uint8_t) {}
};

// Clips p1–p2 to w, telling `trace` of the first tests (first = true), of each cut and the tests
// after it, and of the result. Always inlined: g++ otherwise keeps one out-of-line copy for a
// file's several callers, and a call costs the silent loop as much as the loop itself.
template <class Trace>
[[gnu::always_inline]] inline ClipResult clipWith(Vec2 p1, Vec2 p2, const Rect& w, Trace& trace)
{
    ClipResult r;
    std::uint8_t c1 = outcode(p1, w), c2 = outcode(p2, w);

    // The thesis's decision: OR = 0 wholly inside, AND ≠ 0 wholly outside, else one of its two
    // cases that need a cut: one end inside (partly visible) or both outside (it may cross).
    r.verdict = verdictOf(c1, c2);
    trace.tested(c1, c2, true, p1, p2);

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
        trace.cut(r.intersections, first, cut, snap, before, p1, p2, c1, c2);
        now = verdictOf(c1, c2);
        trace.tested(c1, c2, false, p1, p2);
    }
    // Unreachable by snapToCutAxes's argument; kept so that no input can ever loop.
    if (now == OutcodeVerdict::Partial) now = OutcodeVerdict::Outside;

    r.visible = now == OutcodeVerdict::Inside;
    if (r.visible) {
        r.a = p1;
        r.b = p2;
    }
    trace.result(r, p1, p2, c1, c2);
    return r;
}

} // namespace clip

// Clips p1–p2 to `window` (xmin < xmax, ymin < ymax), silently: the loop inlined, nothing recorded.
inline ClipResult clipSegment(Vec2 p1, Vec2 p2, const Rect& window)
{
    clip::Quiet quiet;
    return clip::clipWith(p1, p2, window, quiet);
}

} // namespace cg
