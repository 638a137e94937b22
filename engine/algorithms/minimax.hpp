// The minimax test (§2.3.2, fig 2.18): two projected polygons cannot overlap when their boxes
// are apart along x or along y. When the boxes overlap the test cannot tell (fig 2.19 is such a
// pair whose polygons do not meet): inconclusive, never "overlap".
#pragma once

#include "core/geometry.hpp"
#include "core/record.hpp"

#include <span>

namespace cg {

enum class Minimax { Disjoint, Inconclusive };

// The bounding box of points (at least one).
Rect boxOf(std::span<const Vec2> points);

// Disjoint when maxXA < minXB, maxXB < minXA, maxYA < minYB or maxYB < minYA (boxes that only
// touch are inconclusive). With a recorder, a decision `minimax` with inputs a, b and the four
// comparisons' numbers, outcome disjoint or inconclusive.
Minimax minimaxTest(const Rect& a, const Rect& b, Recorder* rec = nullptr, int ia = 0, int ib = 1);

} // namespace cg
