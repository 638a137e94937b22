#include "lab/random_scene.hpp"

#include <cmath>
#include <random>

namespace lab {

cg::Viewer sceneEye() { return {-90, 0, 12.5, 10, 5}; }

cg::PolygonScene randomQuads(int n, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    // Sides about √(2/n) of the unit square: the quads' total area is about twice the screen's.
    const double side = std::sqrt(2.0 / n), pi = std::acos(-1.0);
    cg::PolygonScene scene;
    for (int i = 0; i < n; ++i) {
        const double cx = u(rng), cy = u(rng), w = side * (0.5 + u(rng)), h = side * (0.5 + u(rng));
        const double a = 2 * pi * u(rng), c = std::cos(a), s = std::sin(a);
        // A small tilt (at most ±5 % of depth across a side) keeps most pairs from piercing.
        const double z0 = 0.1 + 0.8 * u(rng), gx = (u(rng) - 0.5) / side * 0.1, gy = (u(rng) - 0.5) / side * 0.1;
        cg::Face f;
        f.rgb = static_cast<std::uint32_t>(rng() & 0xffffff);
        for (auto [dx, dy] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
            const double x = cx + c * dx * w - s * dy * h, y = cy + s * dx * w + c * dy * h;
            const double z = z0 + gx * (x - cx) + gy * (y - cy);
            // Unit square to ±5 across; depth 0 … 1 to Z = 2.5 … −2.5 (nearer the eye for smaller z).
            f.vertices.push_back({10 * x - 5, 10 * y - 5, 2.5 - 5 * z});
        }
        scene.polygons.push_back(std::move(f));
    }
    return scene;
}

} // namespace lab
