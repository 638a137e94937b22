#include "algorithms/hidden_lines.hpp"

#include "algorithms/containment.hpp"
#include "algorithms/edge_intersection.hpp"
#include "algorithms/minimax.hpp"
#include "algorithms/pair_chain.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

namespace {

Vec2 xy(Vec3 p) { return {p.x, p.y}; }

// Cut parameters closer than this to each other or to an end are one (rounding, not a piece).
constexpr double kSameCut = 1e-12;

void addCut(std::vector<double>& cuts, double t)
{
    if (t > kSameCut && t < 1 - kSameCut) cuts.push_back(t);
}

// ---- where the edge p→q is cut by face g

// Where g's projected edges cross the edge's projection (by the determinant form).
void edgeCuts(const ScreenFace& g, Vec2 p, Vec2 q, std::vector<double>& cuts)
{
    const Vec2 d = q - p;
    const double dd = d.x * d.x + d.y * d.y;
    for (std::size_t j = 0; j < g.outline.size(); ++j) {
        const EdgeIntersection x = intersectByDeterminant(p, q, g.outline[j], g.outline[(j + 1) % g.outline.size()]);
        if (x.outcome != EdgeCrossing::Cross) continue;
        const Vec2 v = x.at - p;
        addCut(cuts, (v.x * d.x + v.y * d.y) / dd);
    }
}

// Where the edge passes through g's plane: A X + B Y + C Z′ + D changes sign along it, and it
// is affine along a line of (xs, ys, Z′), so the parameter is exact up to rounding.
void pierceCut(const ScreenFace& g, Vec3 p, Vec3 q, std::vector<double>& cuts)
{
    const Plane& e = g.plane;
    const double sp = e.A * p.x + e.B * p.y + e.C * p.z + e.D, sq = e.A * q.x + e.B * q.y + e.C * q.z + e.D;
    if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) addCut(cuts, sp / (sp - sq));
}

// ---- whether a point of the edge is hidden

// By g: strictly inside its projection (on its edge is not) and g's plane nearer there.
bool hiddenBy(const ScreenFace& g, Vec3 m)
{
    const Rect& b = g.box;
    if (m.x < b.xmin || m.x > b.xmax || m.y < b.ymin || m.y > b.ymax) return false;
    if (containsByHalfPlanes(g.outline, xy(m)).outcome != Containment::Inside) return false;
    const auto z = depthAt(g.plane, m.x, m.y);
    return z && *z < m.z - kHiddenDepthTolerance * std::max(1.0, std::abs(m.z));
}

bool hiddenByAny(std::span<const ScreenFace* const> others, Vec3 m)
{
    return std::any_of(others.begin(), others.end(), [m](const ScreenFace* g) { return hiddenBy(*g, m); });
}

// ---- one edge

// The scratch space every edge reuses, so that a silent run allocates only the pieces.
struct Scratch {
    std::vector<double> cuts;
    std::vector<const ScreenFace*> others;
};

// The front faces other than `self` whose boxes meet the edge's: the only ones that can cut or hide it.
void facesNear(std::span<const ScreenFace> screen, std::size_t self, const Rect& edgeBox, Scratch& s)
{
    s.others.clear();
    for (std::size_t g = 0; g < screen.size(); ++g)
        if (g != self && minimaxTest(edgeBox, screen[g].box) == Minimax::Inconclusive) s.others.push_back(&screen[g]);
}

// The visible parts of p→q: cut, judged piece by piece at the midpoints, neighbours merged.
std::vector<Piece> visiblePieces(Vec3 p, Vec3 q, Scratch& s)
{
    s.cuts.assign({0.0, 1.0});
    const bool projects = xy(p) != xy(q); // an edge seen end-on has no projection to cut
    for (const ScreenFace* g : s.others) {
        if (projects) edgeCuts(*g, xy(p), xy(q), s.cuts);
        pierceCut(*g, p, q, s.cuts);
    }
    std::sort(s.cuts.begin(), s.cuts.end());
    std::vector<Piece> pieces;
    double openAt = -1; // the start of the visible run being built, or −1
    for (std::size_t i = 0; i + 1 < s.cuts.size(); ++i) {
        const double t0 = s.cuts[i], t1 = s.cuts[i + 1];
        if (t1 - t0 <= kSameCut) continue;
        const bool shows = !hiddenByAny(s.others, lerp(p, q, (t0 + t1) / 2));
        if (shows && openAt < 0) openAt = t0;
        if (!shows && openAt >= 0) pieces.push_back({xy(lerp(p, q, openAt)), xy(lerp(p, q, t0))}), openAt = -1;
    }
    if (openAt >= 0) pieces.push_back({xy(lerp(p, q, openAt)), xy(q)});
    return pieces;
}

void recordEdge(Recorder* rec, const EdgePieces& e, Vec3 p, Vec3 q)
{
    if (!rec) return;
    SegmentRecord r{"visible",
                    {{"polygon", static_cast<std::int64_t>(e.face)}, {"edge", static_cast<std::int64_t>(e.edge)}},
                    !e.pieces.empty(),
                    xy(p),
                    xy(q),
                    e.pieces};
    rec->segment(std::move(r));
}

} // namespace

std::vector<EdgePieces> hiddenLines(std::span<const Face> faces, std::span<const int> front, Recorder* rec)
{
    std::vector<ScreenFace> screen;
    screen.reserve(front.size());
    for (int f : front) screen.push_back(screenFaceOf(faces[static_cast<std::size_t>(f)]));
    if (rec && !rec->tracing()) rec = nullptr;
    std::vector<EdgePieces> out;
    Scratch s;
    for (std::size_t k = 0; k < screen.size(); ++k) {
        const std::vector<Vec3>& v = screen[k].face->vertices;
        for (std::size_t e = 0; e < v.size(); ++e) {
            const Vec3 p = v[e], q = v[(e + 1) % v.size()];
            const std::array<Vec2, 2> ends = {xy(p), xy(q)};
            facesNear(screen, k, boxOf(ends), s);
            out.push_back({front[k], static_cast<int>(e), visiblePieces(p, q, s)});
            recordEdge(rec, out.back(), p, q);
        }
    }
    return out;
}

} // namespace cg
