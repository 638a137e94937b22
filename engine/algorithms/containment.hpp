// Is a point inside a polygon of the screen (§2.3.2)? The thesis's two ways: (a) the angles its
// edges subtend at the point add up to 360° inside and 0 outside; (b) the point is on the inner
// side of every edge, by the sign of Z in u × v = (0, 0, Z). A point on an edge or a vertex is
// decided first, and said: neither way can tell it apart from rounding.
#pragma once

#include "core/geometry.hpp"
#include "core/record.hpp"

#include <span>
#include <vector>

namespace cg {

enum class Containment { Inside, Outside, OnEdge, OnVertex };

struct ContainmentTest {
    Containment outcome = Containment::Outside;
    int edge = -1;               // the edge or vertex the point is on (edge e from vertex e to e + 1)
    double angleSum = 0;         // (a): in degrees, signed (counter-clockwise positive)
    std::vector<double> crosses; // (b): Z of u × v for each edge
};

// (a) With a recorder, a decision `containment_angle` (inputs angle_sum, and edge when on one);
// `context` (which polygon, which point) goes first in the inputs, here and in (b).
ContainmentTest containsByAngleSum(std::span<const Vec2> polygon, Vec2 p, Recorder* rec = nullptr, Inputs context = {});
// (b) Either vertex order: inside when every Z has the sign of the polygon's own turn (left of
// every edge counter-clockwise, right of every edge clockwise). A decision `containment_halfplane`.
ContainmentTest containsByHalfPlanes(std::span<const Vec2> polygon, Vec2 p, Recorder* rec = nullptr,
                                     Inputs context = {});

} // namespace cg
