#include "lab/edge_reference.hpp"

#include "algorithms/raycast.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace lab {

namespace {

cg::Vec2 onScreen(cg::Vec3 e, double d) { return {d * e.x / e.z, d * e.y / e.z}; }

// The eye point of the edge P0–P1 that projects to the screen point at s of the projected edge:
// 1/Ze is linear on the screen, so t = s·Z0 / (s·Z0 + (1 − s)·Z1).
cg::Vec3 eyePointAt(cg::Vec3 p0, cg::Vec3 p1, double s)
{
    const double t = s * p0.z / (s * p0.z + (1 - s) * p1.z);
    return p0 + t * (p1 - p0);
}

} // namespace

std::vector<EdgeSample> edgeSamples(std::span<const cg::Face> eyeFaces, double d, int count, std::uint32_t seed)
{
    std::vector<EdgeSample> out;
    if (eyeFaces.empty()) return out;
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> face(0, eyeFaces.size() - 1);
    std::uniform_real_distribution<double> along(0.02, 0.98); // clear of the corners, where edges meet
    for (int k = 0; k < count; ++k) {
        const std::size_t f = face(rng);
        const std::vector<cg::Vec3>& v = eyeFaces[f].vertices;
        const std::size_t e = std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng);
        const double s = along(rng);
        const cg::Vec3 p = eyePointAt(v[e], v[(e + 1) % v.size()], s);
        EdgeSample sample{static_cast<int>(f), static_cast<int>(e), s, onScreen(p, d), true};
        const auto hit = cg::nearestAlongRay(eyeFaces, sample.screen, d);
        sample.visible = !(hit && hit->face != f && hit->t * d < p.z * (1 - 1e-9));
        out.push_back(sample);
    }
    return out;
}

bool onAPiece(const std::vector<cg::Piece>& pieces, cg::Vec2 p, double tol)
{
    for (const cg::Piece& q : pieces) {
        const cg::Vec2 a = q[0], b = q[1];
        const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
        const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0;
        if (std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y) <= tol) return true;
    }
    return false;
}

} // namespace lab
