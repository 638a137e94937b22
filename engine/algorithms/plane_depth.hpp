// The depth test (§2.3.2): each face's plane A X + B Y + C Z + D = 0 with (A, B, C) = u × v and
// D = −A X1 − B Y1 − C Z1; at a point (X, Y) both faces cover, Z = −(A X + B Y + D) / C, and
// the smaller Z is nearer and hides the other. C = 0 is a plane seen edge-on: it has no one Z.
#pragma once

#include "core/face.hpp"
#include "core/record.hpp"

#include <optional>

namespace cg {

struct Plane {
    double A = 0, B = 0, C = 1, D = 0;
};

Plane planeOf(const Face& face);

// Z of the plane at (X, Y); nothing when the plane is edge-on (|C| within 1e-12 of |(A, B, C)|).
std::optional<double> depthAt(const Plane& p, double X, double Y);

enum class DepthOrder { ANearer, BNearer, Same, EdgeOn };

// Which of faces a and b is nearer at (X, Y). With a recorder, a decision `depth` with inputs
// a, b, X, Y, Za, Zb, outcome a_nearer, b_nearer, same or edge_on.
DepthOrder depthTest(const Face& a, const Face& b, double X, double Y, Recorder* rec = nullptr, int ia = 0, int ib = 1);

} // namespace cg
