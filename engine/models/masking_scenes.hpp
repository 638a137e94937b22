// The line scenes of L10's masking (§2.3.3.1). Figs 2.21 and 2.22 are lost; these are
// reconstructions, and the lesson says so.
#pragma once

#include "core/geometry.hpp"

#include <array>
#include <vector>

namespace cg {

using Segment3 = std::array<Vec3, 2>;

// Fig 2.21: five profile lines of a surface, across X at y = −3, −1, 1, 3, 5 (front to back from
// the side of L06's eye at θ = −60°): the front two cross and make a band that hides parts of
// the others.
std::vector<Segment3> maskingProfiles();

// Fig 2.22: two walls that pass through each other, each drawn as three lines at heights 0,
// 0.75 and 1.5: AB from A = (−3, −5) to B = (3, 6.5), DE from D = (−5, 0.5) to E = (5, 0.5) in x, y.
// From θ = −60° A's end of AB is nearer than DE, E's end of DE nearer than AB: their depth ranges
// overlap and no order of whole lines draws both right. Lines 0–2 are AB's, 3–5 DE's.
std::vector<Segment3> crossingWalls();

} // namespace cg
