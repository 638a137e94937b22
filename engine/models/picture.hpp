// L03's picture in world units: a house with its door on the left and its chimney on the
// right, and a round sun, so that a stretched mapping shows at once.
#pragma once

#include "core/geometry.hpp"

#include <vector>

namespace cg {

// The picture's edges as pairs of points (from, to, from, to, …), ready for clipping.
const std::vector<Vec2>& housePicture();

// The sun: a circle of radius 1 about (8.2, 6.4).
Vec2 sunCentre();
double sunRadius();

// A closed loop as pairs of points: p0 p1, p1 p2, …, pn p0.
std::vector<Vec2> loopEdges(const std::vector<Vec2>& loop);

} // namespace cg
