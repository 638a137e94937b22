#include "algorithms/edge_intersection.hpp"

#include "algorithms/minimax.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace cg {

namespace {

const char* outcomeName(EdgeCrossing c)
{
    switch (c) {
    case EdgeCrossing::Cross: return "cross";
    case EdgeCrossing::None: return "none";
    case EdgeCrossing::Parallel: return "parallel";
    case EdgeCrossing::SameLine: return "same_line";
    case EdgeCrossing::FailsVertical: return "fails_vertical";
    }
    return "";
}

// Whether `p`, a point of both lines, lies on both edges: within each edge's box (the minimax
// test on the segments), with a tolerance of rounding in the coordinates.
bool onBothEdges(Vec2 p, Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2)
{
    const std::array<Vec2, 2> e1 = {p1, p2}, e2 = {q1, q2};
    const Rect a = boxOf(e1), b = boxOf(e2);
    const double size = std::max({std::abs(p1.x), std::abs(p1.y), std::abs(p2.x), std::abs(p2.y), std::abs(q1.x),
                                  std::abs(q1.y), std::abs(q2.x), std::abs(q2.y), 1.0});
    const double t = 1e-12 * size;
    auto in = [t](Vec2 q, const Rect& r) {
        return q.x >= r.xmin - t && q.x <= r.xmax + t && q.y >= r.ymin - t && q.y <= r.ymax + t;
    };
    return in(p, a) && in(p, b);
}

void record(Recorder* rec, const char* test, const EdgeIntersection& r, Inputs in)
{
    if (!rec) return;
    in.push_back({"det", r.det});
    if (r.outcome == EdgeCrossing::Cross || r.outcome == EdgeCrossing::None)
        in.insert(in.end(), {{"x", r.at.x}, {"y", r.at.y}});
    rec->decision(test, std::move(in), outcomeName(r.outcome));
}

} // namespace

EdgeIntersection intersectByDeterminant(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, Recorder* rec, Inputs context)
{
    // Each edge's line A x + B y + C = 0.
    const double A1 = p2.y - p1.y, B1 = p1.x - p2.x, C1 = p2.x * p1.y - p1.x * p2.y;
    const double A2 = q2.y - q1.y, B2 = q1.x - q2.x, C2 = q2.x * q1.y - q1.x * q2.y;
    EdgeIntersection r;
    r.det = A1 * B2 - A2 * B1;
    if (std::abs(r.det) <= 1e-12 * (std::abs(A1 * B2) + std::abs(A2 * B1))) {
        // Parallel; the same line when Q1 lies on P's line (A1/A2 = B1/B2 = C1/C2).
        const double off = std::abs(A1 * q1.x + B1 * q1.y + C1),
                     scale = std::abs(C1) + std::abs(A1 * q1.x) + std::abs(B1 * q1.y);
        r.outcome = off <= 1e-12 * scale ? EdgeCrossing::SameLine : EdgeCrossing::Parallel;
    } else {
        r.at = {(B1 * C2 - B2 * C1) / r.det, (C1 * A2 - C2 * A1) / r.det};
        r.outcome = onBothEdges(r.at, p1, p2, q1, q2) ? EdgeCrossing::Cross : EdgeCrossing::None;
    }
    record(rec, "intersection", r, std::move(context));
    return r;
}

EdgeIntersection intersectBySlope(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2, Recorder* rec, Inputs context)
{
    EdgeIntersection r;
    if (p2.x == p1.x || q2.x == q1.x) {
        r.outcome = EdgeCrossing::FailsVertical;
    } else {
        const double m = (p2.y - p1.y) / (p2.x - p1.x), mq = (q2.y - q1.y) / (q2.x - q1.x);
        r.det = mq - m;
        if (r.det == 0) {
            // Equal slopes: the same line when both lines cross x = 0 at the same height.
            r.outcome = (p1.y - m * p1.x) == (q1.y - mq * q1.x) ? EdgeCrossing::SameLine : EdgeCrossing::Parallel;
        } else {
            r.at = {((p1.y - q1.y) - (m * p1.x - mq * q1.x)) / r.det,
                    ((p1.y - m * p1.x) * mq - (q1.y - mq * q1.x) * m) / r.det};
            r.outcome = onBothEdges(r.at, p1, p2, q1, q2) ? EdgeCrossing::Cross : EdgeCrossing::None;
        }
    }
    record(rec, "intersection_slope", r, std::move(context));
    return r;
}

} // namespace cg
