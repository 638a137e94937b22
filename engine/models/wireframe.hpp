// The smallest solid that shows a mirror image or a wrong turn: a house whose chimney stands on
// one side of the roof, as vertices and the edges between them.
#pragma once

#include "core/geometry.hpp"

#include <utility>
#include <vector>

namespace cg {

struct Wireframe {
    std::vector<Vec3> vertices;
    std::vector<std::pair<int, int>> edges;

    // The edges as pairs of points, for a Segments record.
    std::vector<Vec3> edgePoints(const std::vector<Vec3>& at) const;
};

// Walls 4 × 3 × 2.5 on the XY plane from the origin, a roof ridge along x at height 4, and a
// chimney near the far end of the roof's y < 1.5 side.
const Wireframe& house();

} // namespace cg
