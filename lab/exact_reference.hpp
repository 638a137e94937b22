// References for the screen tests, written apart from edge_intersection and containment: in long
// double (64-bit mantissa on x86, 11 bits more than the methods' doubles) and by another
// formula: the crossing by the edges' parameters, containment by orientations alone. For the
// Lab's cases (coordinates about 1, distances from 1e-15 up) their rounding is some thousand
// times below the smallest distance measured, so their answer is taken as exact.
#pragma once

#include "core/geometry.hpp"

#include <optional>
#include <span>

namespace lab {

// Where P1–P2 meets Q1–Q2, as P1 + t·(P2 − P1) with 0 ≤ t, u ≤ 1 (the ends included), by
// Cramer's rule on t and u; nothing when they do not meet or are parallel.
std::optional<cg::Vec2> exactCrossing(cg::Vec2 p1, cg::Vec2 p2, cg::Vec2 q1, cg::Vec2 q2);

// The sign of the turn a → b → c: +1 counter-clockwise, −1 clockwise, 0 in line.
int orientation(cg::Vec2 a, cg::Vec2 b, cg::Vec2 c);

enum class Side { Inside, Outside, Boundary };
// Where p is against a convex polygon counter-clockwise.
Side exactSide(std::span<const cg::Vec2> convexCcw, cg::Vec2 p);

} // namespace lab
