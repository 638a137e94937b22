// Seeded random convex faces of screen space (xs, ys, Z′) for the L09 property tests and the
// benchmark: vertices at increasing angles on an ellipse (so convex and counter-clockwise), Z′
// from a random plane, so that each face is flat by construction.
#pragma once

#include "core/face.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <vector>

namespace cg::test {

struct RandomFaceSpec {
    double lo = 0, hi = 10;        // the centres' range, in x and y
    double rmin = 1, rmax = 4;     // the ellipse's half axes
    double zmin = 0.3, zmax = 0.7; // Z′ at the centre
    double slope = 0.03;           // |∂Z′/∂x|, |∂Z′/∂y| at most
};

// A convex face of `n` vertices (3 or 4 typically); the angles keep at least a tenth of a turn
// between neighbours, so that no vertex is nearly in line with its neighbours.
inline Face randomConvexFace(std::mt19937& rng, int n, const RandomFaceSpec& s = {})
{
    std::uniform_real_distribution<double> u(0, 1);
    auto in = [&](double a, double b) { return a + (b - a) * u(rng); };
    const double pi = std::acos(-1.0), cx = in(s.lo, s.hi), cy = in(s.lo, s.hi);
    const double rx = in(s.rmin, s.rmax), ry = in(s.rmin, s.rmax), turn = in(0, 2 * pi);
    const double z0 = in(s.zmin, s.zmax), gx = in(-s.slope, s.slope), gy = in(-s.slope, s.slope);
    std::vector<double> angles;
    while (static_cast<int>(angles.size()) < n) {
        const double a = in(0, 2 * pi);
        const bool apart = std::all_of(angles.begin(), angles.end(), [&](double b) {
            const double d = std::abs(a - b);
            return std::min(d, 2 * pi - d) > 0.2 * pi;
        });
        if (apart) angles.push_back(a);
    }
    std::sort(angles.begin(), angles.end());
    Face f;
    for (double a : angles) {
        const double ex = rx * std::cos(a), ey = ry * std::sin(a);
        const double x = cx + ex * std::cos(turn) - ey * std::sin(turn),
                     y = cy + ex * std::sin(turn) + ey * std::cos(turn);
        f.vertices.push_back({x, y, z0 + gx * (x - cx) + gy * (y - cy)});
    }
    return f;
}

// The references the L09 property tests measure by, written apart from the engine's tests:
// strictly inside a counter-clockwise convex polygon (by `margin`, in units of length), and Z′
// of a face's plane at p by Cramer's rule on its first three vertices.
inline bool strictlyInside(std::span<const Vec3> poly, Vec2 p, double margin = 0)
{
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3 a = poly[i], b = poly[(i + 1) % poly.size()];
        if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) <= margin * std::hypot(b.x - a.x, b.y - a.y))
            return false;
    }
    return true;
}

inline double planeZ(const Face& f, Vec2 p)
{
    const Vec3 a = f.vertices[0], b = f.vertices[1], c = f.vertices[2];
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double s = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
    const double t = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
    return a.z + s * (b.z - a.z) + t * (c.z - a.z);
}

} // namespace cg::test
