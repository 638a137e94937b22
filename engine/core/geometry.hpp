// Points and rectangles of the plane and of space.
#pragma once

#include <array>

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
