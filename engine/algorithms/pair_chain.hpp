// The chain of tests for one pair of projected front faces (§2.3.2, fig 2.17): minimax on the
// boxes; the edges' intersections in both of the thesis's forms; when no edges cross, whether
// one polygon holds the other; and where they overlap, which plane is nearer. The faces are in
// screen space (xs, ys, Z′), Z′ = α − β/Ze smaller nearer, so the projection is (xs, ys) and a
// face's plane in (xs, ys, Z′) is still a plane (1/Ze is affine in xs and ys).
#pragma once

#include "algorithms/plane_depth.hpp"
#include "core/face.hpp"
#include "core/record.hpp"

#include <optional>
#include <span>
#include <vector>

namespace cg {

// A face as the screen tests use it: its (xs, ys) outline, box and plane, worked out once. It
// points at the face, which must outlive it.
struct ScreenFace {
    const Face* face = nullptr;
    std::vector<Vec2> outline;
    Rect box;
    Plane plane;
};

ScreenFace screenFaceOf(const Face& face);
std::vector<ScreenFace> screenFacesOf(std::span<const Face> faces);

// What the chain concluded about the two projections.
enum class Overlap {
    DisjointByMinimax, // the boxes are apart: the pair hides nothing
    EdgesCross,        // some edge of a crosses some edge of b (at an end included)
    AInsideB,          // no edges cross and a vertex of a is inside b: all of a is
    BInsideA,          // no edges cross and a vertex of b is inside a
    ApartAfterTests,   // boxes overlap but the polygons do not meet (fig 2.19)
    Touching,          // the edges meet but the polygons share no inside (a shared edge or vertex)
};

const char* overlapName(Overlap o); // the outcome id: disjoint_by_minimax, edges_cross, …

struct PairChain {
    Overlap overlap = Overlap::DisjointByMinimax;
    std::vector<Vec2> crossings;     // every `cross` of the determinant form, edge pair by pair
    std::optional<Vec2> depthPoint;  // where the depth test was made, when it was
    std::optional<DepthOrder> depth; // its outcome
    int edgePairsTested = 0;         // edge pairs whose boxes met, so that the forms were applied
    int edgePairsSkipped = 0;        // edge pairs whose boxes were apart (minimax on the edges)
    bool overlaps() const
    {
        return overlap == Overlap::EdgesCross || overlap == Overlap::AInsideB || overlap == Overlap::BInsideA;
    }
};

// The chain for faces a and b (indices ia, ib in the scene, for the records).
//   minimax: Disjoint → stop.
//   intersections: every edge pair whose boxes meet, by the determinant form (it decides) and the
//     slope form beside it (fails_vertical included).
//   containment, only when nothing crosses: a vertex of a in b, then one of b in a, by the half
//     planes (they decide) and the angle sum beside them; a vertex on the other's edge or vertex
//     cannot tell, so the next vertex is tried (with no crossing, a convex polygon has at most
//     two such vertices); when every vertex is on the boundary the pair is touching.
//   depth: at the average of the overlap's corners (the crossings and each polygon's vertices
//     inside the other): the overlap is convex, so that point is strictly inside both whenever
//     the overlap has an inside; when it has none the pair is touching and no depth is asked,
//     except for a face seen edge-on (C = 0), where depthTest says edge_on.
// With a recorder, in a group pair_<a>_<b>, one step per test reached: kinds pair_minimax,
// pair_intersections, pair_containment, pair_depth, ids pair_<a>_<b>_minimax and so on, vars a
// and b; the last step ends with a decision `pair_overlap` (inputs a, b; outcome overlapName).
PairChain pairChain(const ScreenFace& a, const ScreenFace& b, Recorder* rec = nullptr, int ia = 0, int ib = 1);
PairChain pairChain(const Face& a, const Face& b, Recorder* rec = nullptr, int ia = 0, int ib = 1);

} // namespace cg
