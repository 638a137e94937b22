#include "core/face.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

namespace {

constexpr double kRelativeTolerance = 1e-7;

// The largest side of the bounding box: the face's size, which every tolerance is a part of.
double sizeOf(std::span<const Vec3> v)
{
    Vec3 lo = v[0], hi = v[0];
    for (const Vec3& p : v) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
}

Vec3 unit(Vec3 v) { return (1 / length(v)) * v; }

} // namespace

Vec3 newellNormal(std::span<const Vec3> v)
{
    const auto term = [](Vec3 a, Vec3 b) {
        return Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    };
    // Edge by edge in order, the last (back to the first vertex) apart: no division to wrap the
    // index, nor a choice of vertex that compilers copy through memory; the z-buffer calls it per face.
    Vec3 n;
    for (std::size_t i = 0; i + 1 < v.size(); ++i) n = n + term(v[i], v[i + 1]);
    if (!v.empty()) n = n + term(v.back(), v.front());
    return n;
}

FirstEdges firstEdges(std::span<const Vec3> p)
{
    FirstEdges e;
    e.u = p[1] - p[0];
    const double least = 1e-12 * length(newellNormal(p));
    for (std::size_t k = 2; k < p.size(); ++k) {
        e.v = p[k] - p[0];
        e.n = cross(e.u, e.v);
        if (length(e.n) > least) break;
    }
    return e;
}

FaceProblem checkFace(std::span<const Vec3> v)
{
    if (v.size() < 3) return FaceProblem::TooFewVertices;
    if (v.size() > maxFaceVertices) return FaceProblem::TooManyVertices;
    const double size = sizeOf(v), tol = kRelativeTolerance * size;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (length(v[(i + 1) % v.size()] - v[i]) <= tol) return FaceProblem::RepeatedVertex;
    // Twice the area against the size squared: a sliver this thin has no plane to speak of.
    const Vec3 n = newellNormal(v);
    if (!(length(n) > kRelativeTolerance * size * size)) return FaceProblem::Collinear;
    const Vec3 nu = unit(n);
    // Every vertex within tol of the plane through the first one.
    for (const Vec3& p : v)
        if (std::abs(dot(p - v[0], nu)) > tol) return FaceProblem::NotPlanar;
    // Convex: every turn goes the normal's way (a straight run through a vertex is allowed), and
    // the turns add up to one turn around, not two (a pentagram turns one way too).
    double turning = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3 a = v[i], b = v[(i + 1) % v.size()], c = v[(i + 2) % v.size()];
        const Vec3 u = unit(b - a), w = unit(c - b);
        const double s = dot(cross(u, w), nu);
        if (s < -kRelativeTolerance) return FaceProblem::NotConvex;
        turning += std::atan2(s, dot(u, w));
    }
    if (std::abs(turning - 2 * std::acos(-1.0)) > 1e-6) return FaceProblem::NotConvex;
    return FaceProblem::None;
}

} // namespace cg
