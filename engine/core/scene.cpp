#include "core/scene.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

std::map<std::string, double, std::less<>> sceneView(const Scene& scene)
{
    const auto* p = std::get_if<PolygonScene>(&scene);
    return p ? p->view : std::map<std::string, double, std::less<>>{};
}

bool withinCoordinateLimit(double v) { return std::abs(v) <= SceneLimits::maxCoordinate; }

Vec2 clampToCoordinateLimit(Vec2 p)
{
    const double m = SceneLimits::maxCoordinate;
    return {std::clamp(p.x, -m, m), std::clamp(p.y, -m, m)};
}

bool hasExtent(const Rect& r)
{
    const double size = std::max({1.0, std::abs(r.xmin), std::abs(r.xmax), std::abs(r.ymin), std::abs(r.ymax)});
    const double least = SceneLimits::minRelativeExtent * size;
    return r.width() >= least && r.height() >= least; // false for NaN
}

} // namespace cg
