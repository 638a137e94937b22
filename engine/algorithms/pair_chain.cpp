#include "algorithms/pair_chain.hpp"

#include "algorithms/containment.hpp"
#include "algorithms/edge_intersection.hpp"
#include "algorithms/minimax.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace cg {

ScreenFace screenFaceOf(const Face& face)
{
    ScreenFace s{&face, {}, {}, planeOf(face)};
    s.outline.reserve(face.vertices.size());
    for (const Vec3& v : face.vertices) s.outline.push_back({v.x, v.y});
    s.box = boxOf(s.outline);
    return s;
}

std::vector<ScreenFace> screenFacesOf(std::span<const Face> faces)
{
    std::vector<ScreenFace> out;
    out.reserve(faces.size());
    for (const Face& f : faces) out.push_back(screenFaceOf(f));
    return out;
}

const char* overlapName(Overlap o)
{
    switch (o) {
    case Overlap::DisjointByMinimax: return "disjoint_by_minimax";
    case Overlap::EdgesCross: return "edges_cross";
    case Overlap::AInsideB: return "a_inside_b";
    case Overlap::BInsideA: return "b_inside_a";
    case Overlap::ApartAfterTests: return "apart_after_tests";
    case Overlap::Touching: return "touching";
    }
    return "";
}

namespace {

Value index(int i) { return static_cast<std::int64_t>(i); }

// What the traced steps of one pair share; only made when there is a recorder.
struct Trace {
    Recorder& rec;
    const ScreenFace &a, &b;
    int ia, ib;
    std::string id;
};

// A step of the pair, with the two polygons drawn: a is the subject, b the one it is held against.
void openStep(const Trace* t, const char* test, const char* kind)
{
    if (!t) return;
    t->rec.beginStep(t->id + "_" + test, kind, {{"a", std::to_string(t->ia)}, {"b", std::to_string(t->ib)}});
    t->rec.points("face_a", t->a.outline, Shape::Polygon, Role::Subject);
    t->rec.points("face_b", t->b.outline, Shape::Polygon, Role::Result);
}

// Each point once: at a shared corner several edge pairs find the same crossing.
void markers(const Trace* t, const char* name, std::span<const Vec2> pts)
{
    if (!t || pts.empty()) return;
    std::vector<Vec2> once;
    for (Vec2 p : pts)
        if (std::none_of(once.begin(), once.end(), [p](Vec2 q) { return std::abs(p.x - q.x) + std::abs(p.y - q.y) <= 1e-12; }))
            once.push_back(p);
    t->rec.points(name, once, Shape::Markers, Role::Subject);
}

Vec2 at(std::span<const Vec2> poly, std::size_t i) { return poly[i % poly.size()]; }

// ---- minimax on the projected boxes

bool boxesApart(const ScreenFace& a, const ScreenFace& b, const Trace* t)
{
    openStep(t, "minimax", "pair_minimax");
    if (t) {
        t->rec.points("box_a", corners(a.box), Shape::Polygon, Role::Reference);
        t->rec.points("box_b", corners(b.box), Shape::Polygon, Role::Reference);
    }
    return minimaxTest(a.box, b.box, t ? &t->rec : nullptr, t ? t->ia : 0, t ? t->ib : 1) == Minimax::Disjoint;
}

// ---- every edge of a against every edge of b

Inputs edgeInputs(const Trace& t, std::size_t i, std::size_t j)
{
    return {{"a", index(t.ia)},
            {"b", index(t.ib)},
            {"edge_a", index(static_cast<int>(i))},
            {"edge_b", index(static_cast<int>(j))}};
}

// Both forms on one edge pair; the slope form only reports (it is traced, never decides).
void crossEdges(const ScreenFace& a, const ScreenFace& b, std::size_t i, std::size_t j, PairChain& r, const Trace* t)
{
    const Vec2 p1 = a.outline[i], p2 = at(a.outline, i + 1), q1 = b.outline[j], q2 = at(b.outline, j + 1);
    const std::array<Vec2, 2> ea = {p1, p2}, eb = {q1, q2};
    // Edges whose boxes are apart cannot meet: counted, not listed, so that the step stays short.
    if (minimaxTest(boxOf(ea), boxOf(eb)) == Minimax::Disjoint) {
        ++r.edgePairsSkipped;
        return;
    }
    ++r.edgePairsTested;
    Recorder* rec = t ? &t->rec : nullptr;
    const EdgeIntersection d = intersectByDeterminant(p1, p2, q1, q2, rec, t ? edgeInputs(*t, i, j) : Inputs{});
    if (t) intersectBySlope(p1, p2, q1, q2, rec, edgeInputs(*t, i, j));
    if (d.outcome == EdgeCrossing::Cross) r.crossings.push_back(d.at);
}

void intersections(const ScreenFace& a, const ScreenFace& b, PairChain& r, const Trace* t)
{
    openStep(t, "intersections", "pair_intersections");
    for (std::size_t i = 0; i < a.outline.size(); ++i)
        for (std::size_t j = 0; j < b.outline.size(); ++j) crossEdges(a, b, i, j, r, t);
    if (!t) return;
    t->rec.scalar("edge_pairs_tested", r.edgePairsTested);
    t->rec.scalar("edge_pairs_skipped", r.edgePairsSkipped);
    markers(t, "crossings", r.crossings);
}

// ---- containment, when no edges cross

// The first vertex of `from` (face number `owner`) that the half planes place inside or outside
// `in`; a vertex on `in`'s boundary cannot tell, so the next is tried. Nothing when all are.
std::optional<Containment> vertexIn(const ScreenFace& from, int owner, const ScreenFace& in, const Trace* t,
                                    std::vector<Vec2>& tested)
{
    Recorder* rec = t ? &t->rec : nullptr;
    for (std::size_t k = 0; k < from.outline.size(); ++k) {
        const Vec2 p = from.outline[k];
        Inputs ctx;
        if (t) {
            tested.push_back(p);
            ctx = {{"a", index(t->ia)},
                   {"b", index(t->ib)},
                   {"tested", index(owner)},
                   {"point", index(static_cast<int>(k))}};
            containsByAngleSum(in.outline, p, rec, ctx);
        }
        const Containment c = containsByHalfPlanes(in.outline, p, rec, std::move(ctx)).outcome;
        if (c == Containment::Inside || c == Containment::Outside) return c;
    }
    return std::nullopt;
}

Overlap containment(const ScreenFace& a, const ScreenFace& b, const Trace* t)
{
    openStep(t, "containment", "pair_containment");
    std::vector<Vec2> tested;
    const auto aInB = vertexIn(a, t ? t->ia : 0, b, t, tested);
    const auto bInA = aInB == Containment::Inside ? aInB : vertexIn(b, t ? t->ib : 1, a, t, tested);
    markers(t, "test_point", tested);
    if (aInB == Containment::Inside) return Overlap::AInsideB;
    if (bInA == Containment::Inside) return Overlap::BInsideA;
    // Without a crossing a convex polygon has at most two vertices on the other's boundary.
    return aInB && bInA ? Overlap::ApartAfterTests : Overlap::Touching;
}

// ---- the depth test, at a point both cover

// The average of the overlap's corners: the crossings and each polygon's vertices strictly
// inside the other. The overlap is convex, so the point is inside it whenever it has an inside.
Vec2 overlapCentre(const ScreenFace& a, const ScreenFace& b, const PairChain& r)
{
    Vec2 sum;
    int n = 0;
    for (Vec2 p : r.crossings) sum = sum + p, ++n;
    const std::array<std::array<const ScreenFace*, 2>, 2> pairs = {{{&a, &b}, {&b, &a}}};
    for (const auto& [from, in] : pairs)
        for (Vec2 p : from->outline)
            if (containsByHalfPlanes(in->outline, p).outcome == Containment::Inside) sum = sum + p, ++n;
    return (1.0 / n) * sum;
}

bool strictlyInBoth(const ScreenFace& a, const ScreenFace& b, Vec2 p)
{
    return containsByHalfPlanes(a.outline, p).outcome == Containment::Inside &&
           containsByHalfPlanes(b.outline, p).outcome == Containment::Inside;
}

bool edgeOn(const ScreenFace& f, Vec2 p) { return !depthAt(f.plane, p.x, p.y); }

void depth(const ScreenFace& a, const ScreenFace& b, PairChain& r, const Trace* t)
{
    const Vec2 c = overlapCentre(a, b, r);
    // A plane seen edge-on has no inside on the screen: the depth test itself says edge_on.
    if (!edgeOn(a, c) && !edgeOn(b, c) && !strictlyInBoth(a, b, c)) {
        r.overlap = Overlap::Touching;
        return;
    }
    openStep(t, "depth", "pair_depth");
    const std::array<Vec2, 1> cs = {c};
    markers(t, "depth_point", cs);
    if (t) {
        // The two planes A X + B Y + C Z′ + D = 0, a's row then b's: the C that decides edge-on is in view.
        const Plane &pa = a.plane, &pb = b.plane;
        t->rec.matrix(MatrixRecord{"planes", 2, 4, {pa.A, pa.B, pa.C, pa.D, pb.A, pb.B, pb.C, pb.D},
                                   {"A1", "B1", "C1", "D1", "A2", "B2", "C2", "D2"}, {}});
    }
    r.depthPoint = c;
    r.depth = depthTest(*a.face, *b.face, c.x, c.y, t ? &t->rec : nullptr, t ? t->ia : 0, t ? t->ib : 1);
}

PairChain run(const ScreenFace& a, const ScreenFace& b, const Trace* t)
{
    PairChain r;
    if (boxesApart(a, b, t)) return r;
    intersections(a, b, r, t);
    r.overlap = !r.crossings.empty() ? Overlap::EdgesCross : containment(a, b, t);
    if (r.overlap == Overlap::EdgesCross || r.overlap == Overlap::AInsideB || r.overlap == Overlap::BInsideA)
        depth(a, b, r, t);
    return r;
}

} // namespace

PairChain pairChain(const ScreenFace& a, const ScreenFace& b, Recorder* rec, int ia, int ib)
{
    if (!rec || !rec->tracing()) return run(a, b, nullptr);
    const std::string id = "pair_" + std::to_string(ia) + "_" + std::to_string(ib);
    const Trace t{*rec, a, b, ia, ib, id};
    rec->beginGroup(id);
    const PairChain r = run(a, b, &t);
    rec->decision("pair_overlap", {{"a", index(ia)}, {"b", index(ib)}}, overlapName(r.overlap));
    rec->endGroup();
    return r;
}

PairChain pairChain(const Face& a, const Face& b, Recorder* rec, int ia, int ib)
{
    return pairChain(screenFaceOf(a), screenFaceOf(b), rec, ia, ib);
}

} // namespace cg
