// Points and rectangles of the plane and of space.
#pragma once

#include <array>
#include <cmath>

namespace cg {

struct Vec2 {
    double x = 0, y = 0;
    friend bool operator==(const Vec2&, const Vec2&) = default;
};

struct Vec3 {
    double x = 0, y = 0, z = 0;
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + t * (b - a); }
inline double length(Vec2 a) { return std::hypot(a.x, a.y); }

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
// u × v: perpendicular to both, by the right-hand rule (§2.3.1's face normal).
inline Vec3 cross(Vec3 u, Vec3 v) { return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x}; }
inline double length(Vec3 a) { return std::hypot(a.x, a.y, a.z); }
// The unit vector along a, or zero for zero: a light or an eye at the point gives no direction.
inline Vec3 unitOrZero(Vec3 a)
{
    const double n = length(a);
    return n > 0 ? (1 / n) * a : Vec3{};
}
inline Vec3 lerp(Vec3 a, Vec3 b, double t) { return a + t * (b - a); }
// |a − b|₁: the sum of the coordinates' differences, for "did it move?" checks.
inline double manhattan(Vec3 a, Vec3 b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z); }

// An axis-aligned rectangle: a window, a viewport, a screen.
struct Rect {
    double xmin = 0, ymin = 0, xmax = 1, ymax = 1;
    double width() const { return xmax - xmin; }
    double height() const { return ymax - ymin; }
    friend bool operator==(const Rect&, const Rect&) = default;
};

// A rectangle's corners counter-clockwise from (xmin, ymin), as a polygon.
inline std::array<Vec2, 4> corners(const Rect& r)
{
    return {{{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}}};
}

} // namespace cg
