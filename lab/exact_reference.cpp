#include "lab/exact_reference.hpp"

namespace lab {

using Real = long double;

std::optional<cg::Vec2> exactCrossing(cg::Vec2 p1, cg::Vec2 p2, cg::Vec2 q1, cg::Vec2 q2)
{
    // p1 + t·r = q1 + u·s: t = (q1 − p1) × s / (r × s), u = (q1 − p1) × r / (r × s).
    const Real rx = Real(p2.x) - p1.x, ry = Real(p2.y) - p1.y, sx = Real(q2.x) - q1.x, sy = Real(q2.y) - q1.y;
    const Real wx = Real(q1.x) - p1.x, wy = Real(q1.y) - p1.y;
    const Real den = rx * sy - ry * sx;
    if (den == 0) return std::nullopt;
    const Real t = (wx * sy - wy * sx) / den, u = (wx * ry - wy * rx) / den;
    if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
    return cg::Vec2{static_cast<double>(p1.x + t * rx), static_cast<double>(p1.y + t * ry)};
}

int orientation(cg::Vec2 a, cg::Vec2 b, cg::Vec2 c)
{
    const Real z = (Real(b.x) - a.x) * (Real(c.y) - a.y) - (Real(b.y) - a.y) * (Real(c.x) - a.x);
    return (z > 0) - (z < 0);
}

Side exactSide(std::span<const cg::Vec2> poly, cg::Vec2 p)
{
    bool boundary = false;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const int o = orientation(poly[i], poly[(i + 1) % poly.size()], p);
        if (o < 0) return Side::Outside;
        boundary = boundary || o == 0;
    }
    return boundary ? Side::Boundary : Side::Inside;
}

} // namespace lab
