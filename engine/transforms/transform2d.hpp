// The 2D transforms of §2.1.1–2.1.3: the 2×2 forms, their 3×3 homogeneous forms, and their
// symbolic forms as the thesis prints them. Angles are in degrees, counter-clockwise.
#pragma once

#include "core/matrix.hpp"

#include <span>
#include <string>
#include <vector>

namespace cg {

// §2.1.1: (x, y) · M with a 2×2 M.
Mat2 scale2(double A, double D); // (Ax, Dy)
Mat2 reflectAboutYAxis2();       // (−x, y)
Mat2 reflectAboutXAxis2();       // (x, −y)
Mat2 rotate2(double thetaDeg);   // (x cosθ − y sinθ, x sinθ + y cosθ)

// §2.1.2: (x, y, 1) · M with a 3×3 M.
Mat3 translate(double L, double M); // (x + L, y + M)
Mat3 scale(double A, double D);
Mat3 rotate(double thetaDeg);

// §2.1.1.4: (x + L, y + M) for every point, as an addition (no matrix can do it in 2×2).
std::vector<Vec2> translateByAddition(std::span<const Vec2> pts, Vec2 by);

// Does M leave p where it is (to within rounding)? And where does it take it.
struct FixedPoint {
    Vec2 image;
    bool fixed = false;
};
FixedPoint checkFixedPoint(Vec2 p, const Mat3& M);

// Symbolic forms; the arguments are the symbols to print ("L", "−L", "sx").
Symbolic scale2Symbolic(const std::string& A, const std::string& D);
Symbolic reflectAboutYAxis2Symbolic();
Symbolic reflectAboutXAxis2Symbolic();
Symbolic rotate2Symbolic(const std::string& theta);
Symbolic translateSymbolic(const std::string& L, const std::string& M);
Symbolic scaleSymbolic(const std::string& A, const std::string& D);
Symbolic rotateSymbolic(const std::string& theta);

// Closed forms of §2.1.3's products under row vectors, for the symbols L, M and θ (or sx, sy):
// translate(L, M)·rotate(θ); translate(L, M)·rotate(θ)·translate(−L, −M), which fixes (−L, −M);
// translate(−L, −M)·rotate(θ)·translate(L, M), which fixes (L, M); and the same scaling pattern.
Symbolic rotateAfterTranslateSymbolic(const std::string& L, const std::string& M, const std::string& theta);
Symbolic rotateAboutMinusSymbolic(const std::string& L, const std::string& M, const std::string& theta);
Symbolic rotateAboutSymbolic(const std::string& L, const std::string& M, const std::string& theta);
Symbolic scaleAboutMinusSymbolic(const std::string& L, const std::string& M, const std::string& sx,
                                 const std::string& sy);

// What the drawings of §2.1 show beside the figure: the path of a turned point, the direction of
// an outline and where its vertex numbers go.
// The arc a point p follows when turned by θ about c: n + 1 points, p first, its image last.
std::vector<Vec2> rotationArc(Vec2 c, Vec2 p, double thetaDeg, int n = 48);
// The area an outline encloses, positive when it runs counter-clockwise, negative clockwise.
double signedArea(std::span<const Vec2> outline);
// One short arrow along each edge, in the outline's order (from, to pairs, a fraction `from`
// to `to` of the way along the edge): which way the outline runs.
std::vector<Vec2> outlineDirection(std::span<const Vec2> outline, double from = 0.3, double to = 0.62);
// A point a distance d outside each vertex of a simple outline (either direction), where its
// number or name is written.
std::vector<Vec2> outsideVertices(std::span<const Vec2> outline, double d);

// "L" → "−L", "−L" → "L": the printed negation of a symbol.
std::string negated(const std::string& symbol);

} // namespace cg
