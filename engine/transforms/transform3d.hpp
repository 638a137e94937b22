// The 3D transforms of §2.2.1 as 4×4 matrices under row vectors: the top-left 3×3 part
// scales, reflects and turns; the bottom row (L, M, N) translates; the last column
// (0, 0, 0, 1) makes the product work. Angles in degrees.
#pragma once

#include "core/matrix.hpp"

#include <array>
#include <string>

namespace cg {

// [x y z 1] · M, then back from (x, y, z, H) to (x/H, y/H, z/H).
inline Vec3 apply(Vec3 p, const Mat4& M)
{
    const double x = p.x * M(0, 0) + p.y * M(1, 0) + p.z * M(2, 0) + M(3, 0);
    const double y = p.x * M(0, 1) + p.y * M(1, 1) + p.z * M(2, 1) + M(3, 1);
    const double z = p.x * M(0, 2) + p.y * M(1, 2) + p.z * M(2, 2) + M(3, 2);
    const double h = p.x * M(0, 3) + p.y * M(1, 3) + p.z * M(2, 3) + M(3, 3);
    return {x / h, y / h, z / h};
}

std::vector<Vec3> applyAll(std::span<const Vec3> pts, const Mat4& M);

Mat4 translate3(double L, double M, double N);
Mat4 scale3(double A, double E, double I);
Mat4 reflectXY();         // z → −z
Mat4 reflectYZ();         // x → −x
Mat4 reflectXZ();         // y → −y
Mat4 rotateZ(double deg); // [[c, s, 0], [−s, c, 0], [0, 0, 1]]
Mat4 rotateX(double deg); // [[1, 0, 0], [0, c, s], [0, −s, c]]
Mat4 rotateY(double deg); // [[c, 0, −s], [0, 1, 0], [s, 0, c]]

Symbolic translate3Symbolic(const std::string& L, const std::string& M, const std::string& N);
Symbolic scale3Symbolic(const std::string& A, const std::string& E, const std::string& I);
Symbolic reflectXYSymbolic();
Symbolic reflectYZSymbolic();
Symbolic reflectXZSymbolic();
Symbolic rotateZSymbolic(const std::string& t);
Symbolic rotateXSymbolic(const std::string& t);
Symbolic rotateYSymbolic(const std::string& t);

double determinant(const Mat4& m);

// Where the axes go under a turn applied to points: axis k becomes row k of the turn's 3×3 part.
std::array<Vec3, 3> turnedAxes(const Mat4& turn);
// The coordinates of p along three axes from the origin: its dot product with each.
Vec3 coordinatesAlong(Vec3 p, const std::array<Vec3, 3>& axes);

} // namespace cg
