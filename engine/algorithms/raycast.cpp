#include "algorithms/raycast.hpp"

#include <cmath>

namespace cg {

namespace {

// Where the ray t·r meets the face's plane, when it does in front of the eye, and the hit is
// inside the (convex) face: on the inner side of every edge, its ends included.
std::optional<double> hit(const Face& f, Vec3 r)
{
    const std::vector<Vec3>& v = f.vertices;
    const Vec3 n = newellNormal(v);
    const double along = dot(n, r);
    if (std::abs(along) <= 1e-12 * length(n) * length(r)) return std::nullopt; // edge-on
    const double t = dot(n, v[0]) / along;
    if (!(t > 0)) return std::nullopt;
    const Vec3 q = t * r;
    const double tol = 1e-12 * length(n);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3 a = v[i], b = v[(i + 1) % v.size()];
        if (dot(cross(b - a, q - a), n) < -tol * length(b - a)) return std::nullopt;
    }
    return t;
}

} // namespace

std::optional<RayHit> nearestAlongRay(std::span<const Face> faces, Vec2 screen, double d)
{
    const Vec3 r{screen.x, screen.y, d};
    std::optional<RayHit> best;
    for (std::size_t i = 0; i < faces.size(); ++i)
        if (const auto t = hit(faces[i], r); t && (!best || *t < best->t)) best = RayHit{i, *t};
    return best;
}

} // namespace cg
