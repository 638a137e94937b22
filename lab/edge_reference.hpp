// The exact answer for hidden lines, by ray casting (issue 9's reference, raycast.hpp), written
// apart from the pair chain and masking: at sample points along the edges of a scene, is the
// point seen? A point of face f's edge is hidden when the nearest face along the ray through it
// is another face, nearer than the point by more than a hair of its depth.
#pragma once

#include "algorithms/masking.hpp"
#include "core/face.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace lab {

struct EdgeSample {
    int face = 0, edge = 0; // edge e from vertex e to e + 1
    double s = 0;           // where along the edge on the screen, 0 … 1
    cg::Vec2 screen;        // that point (d·Xe/Ze, d·Ye/Ze)
    bool visible = true;    // by the ray cast
};

// `count` samples, at seeded random edges and places, of faces in eye coordinates seen at d.
std::vector<EdgeSample> edgeSamples(std::span<const cg::Face> eyeFaces, double d, int count, std::uint32_t seed = 7);

// Whether `p` lies on one of `pieces` (within `tol`, in screen units).
bool onAPiece(const std::vector<cg::Piece>& pieces, cg::Vec2 p, double tol);

} // namespace lab
