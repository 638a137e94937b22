// A flat polygon of space, one-sided (§2.3): its vertices run counter-clockwise seen from the
// side it shows, so that (v1 − v0) × (v2 − v0) points out of that side. What a 3D scene is
// made of, and the checks a face must pass before any hidden-surface test may use it.
#pragma once

#include "core/geometry.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace cg {

struct Face {
    std::vector<Vec3> vertices;
    std::uint32_t rgb = 0x808080; // 0xRRGGBB
    friend bool operator==(const Face&, const Face&) = default;
};

// Why a face cannot be used; the app words it.
enum class FaceProblem {
    None,
    TooFewVertices,  // fewer than three
    TooManyVertices, // more than maxFaceVertices
    RepeatedVertex,  // an edge of zero length
    Collinear,       // every vertex on one line: no plane, no normal
    NotPlanar,       // a vertex off the face's plane beyond the tolerance
    NotConvex,       // a turn the other way, or more than one turn around
};

constexpr std::size_t maxFaceVertices = 100;

// The face's normal by Newell's method: the sum over edges, exact for a planar polygon and the
// best plane's normal for one a little off; (v1 − v0) × (v2 − v0) points the same way for a
// convex face. Its length is twice the face's area.
Vec3 newellNormal(std::span<const Vec3> vertices);

// The thesis's normal n = u × v from the first vertex: u = v1 − v0, v = v2 − v0, or, when v2 is
// in line with them (a vertex on a straight edge), the next vertex that is not. For a face that
// passes checkFace it points out of the side the face shows.
struct FirstEdges {
    Vec3 u, v, n;
};
FirstEdges firstEdges(std::span<const Vec3> vertices);

// The first problem of `vertices`, with tolerances scaled to the face's size (its bounding box's
// largest side): a vertex off the plane by more than 1e-7 of it is not planar.
FaceProblem checkFace(std::span<const Vec3> vertices);

} // namespace cg
