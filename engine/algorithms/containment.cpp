#include "algorithms/containment.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cg {

namespace {

double crossZ(Vec2 u, Vec2 v) { return u.x * v.y - u.y * v.x; }

// Rounding's reach: a part of the polygon's size (at least 1).
double toleranceOf(std::span<const Vec2> poly, Vec2 p)
{
    double size = std::max({1.0, std::abs(p.x), std::abs(p.y)});
    for (const Vec2& q : poly) size = std::max({size, std::abs(q.x), std::abs(q.y)});
    return 1e-12 * size;
}

// Whether p − a = v lies within tol of the line of edge u: |u × v| / |u| ≤ tol, squared.
bool nearLine(Vec2 u, double cross, double tol2) { return cross * cross <= tol2 * (u.x * u.x + u.y * u.y); }

// On a vertex or an edge, within the tolerance tol = √tol2: which, and where. Squared lengths, so
// that the usual point far from every edge costs no square root (L12 asks this of every pixel).
std::optional<ContainmentTest> onBoundary(std::span<const Vec2> poly, Vec2 p, double tol2)
{
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 d = poly[i] - p;
        if (d.x * d.x + d.y * d.y <= tol2) return ContainmentTest{Containment::OnVertex, static_cast<int>(i), 0, {}};
    }
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()], u = b - a, v = p - a;
        // Near the edge's line and between its ends (0 ≤ t ≤ 1); an edge of no length holds nothing.
        const double uu = u.x * u.x + u.y * u.y, dot = u.x * v.x + u.y * v.y;
        if (uu > 0 && nearLine(u, crossZ(u, v), tol2) && dot >= 0 && dot <= uu)
            return ContainmentTest{Containment::OnEdge, static_cast<int>(i), 0, {}};
    }
    return std::nullopt;
}

const char* name(Containment c)
{
    switch (c) {
    case Containment::Inside: return "inside";
    case Containment::Outside: return "outside";
    case Containment::OnEdge: return "on_edge";
    case Containment::OnVertex: return "on_vertex";
    }
    return "";
}

void record(Recorder* rec, const char* test, const ContainmentTest& t, Inputs in)
{
    if (!rec) return;
    if (t.edge >= 0) in.push_back({t.outcome == Containment::OnVertex ? "vertex" : "edge", std::int64_t{t.edge}});
    rec->decision(test, std::move(in), name(t.outcome));
}

} // namespace

ContainmentTest containsByAngleSum(std::span<const Vec2> poly, Vec2 p, Recorder* rec, Inputs context)
{
    ContainmentTest t;
    const double tol = toleranceOf(poly, p);
    if (const auto b = onBoundary(poly, p, tol * tol)) {
        t = *b;
    } else {
        // Each edge's angle at the point, from its start to its end: atan2 of cross and dot.
        double sum = 0;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Vec2 a = poly[i] - p, c = poly[(i + 1) % poly.size()] - p;
            sum += std::atan2(crossZ(a, c), a.x * c.x + a.y * c.y);
        }
        t.angleSum = sum * 180 / std::acos(-1.0);
        // ±360° or 0 in exact arithmetic: 180° splits them.
        t.outcome = std::abs(t.angleSum) > 180 ? Containment::Inside : Containment::Outside;
    }
    if (rec) context.push_back({"angle_sum", t.angleSum});
    record(rec, "containment_angle", t, std::move(context));
    return t;
}

ContainmentTest containsByHalfPlanes(std::span<const Vec2> poly, Vec2 p, Recorder* rec, Inputs context)
{
    ContainmentTest t;
    t.crosses.reserve(poly.size());
    // A point within the tolerance of a vertex or an edge is within it of some edge's line: when
    // it is near no line, onBoundary cannot find it and is not asked.
    const double tol = toleranceOf(poly, p), tol2 = tol * tol;
    bool nearALine = false;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 u = poly[(i + 1) % poly.size()] - poly[i];
        const double z = crossZ(u, p - poly[i]);
        t.crosses.push_back(z);
        nearALine = nearALine || nearLine(u, z, tol2);
    }
    if (const auto b = nearALine ? onBoundary(poly, p, tol2) : std::nullopt) {
        t.outcome = b->outcome;
        t.edge = b->edge;
    } else {
        // The polygon's own turn: twice its signed area, positive counter-clockwise.
        double area = 0;
        for (std::size_t i = 0; i < poly.size(); ++i) area += crossZ(poly[i], poly[(i + 1) % poly.size()]);
        const bool inside = std::all_of(t.crosses.begin(), t.crosses.end(), [area](double z) { return z * area > 0; });
        t.outcome = inside ? Containment::Inside : Containment::Outside;
    }
    if (!rec) return t;
    Inputs in = std::move(context);
    for (std::size_t i = 0; i < t.crosses.size(); ++i) {
        std::string z = "Z"; // Z0, Z1, …: one per edge
        z += std::to_string(i);
        in.push_back({std::move(z), t.crosses[i]});
    }
    record(rec, "containment_halfplane", t, std::move(in));
    return t;
}

} // namespace cg
