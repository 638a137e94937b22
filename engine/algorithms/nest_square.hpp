// Fig 3.1, the "Nest Square": each square's corners lie a fraction μ along the previous
// square's edges. The step from one square to the next is one composite matrix about the
// centre c: a turn by α = atan(μ / (1 − μ)) and a scaling by s = √(μ² + (1 − μ)²).
#pragma once

#include "core/matrix.hpp"
#include "core/record.hpp"

#include <array>
#include <vector>

namespace cg {

using Square = std::array<Vec2, 4>; // corners counter-clockwise

// The composite N = T1 · T2 · T3 · T4 = translate(−c) · rotate(α) · scale(s) · translate(c).
// With a recorder: α and s, the four factors and their product N.
Mat3 nestMatrix(Vec2 centre, double mu, Recorder* rec = nullptr);

// N's closed form: s·rotate(α) in the top left, c − s·(c rotated by α) in the bottom row.
Symbolic nestMatrixSymbolic();

// The points a fraction μ along each edge of `sq`: the next square's corners.
std::vector<Vec2> pointsAlongEdges(const Square& sq, double mu);

// The first square and `count` successors, each the previous one times N.
std::vector<Square> nestSquares(const Square& first, const Mat3& N, int count);

} // namespace cg
