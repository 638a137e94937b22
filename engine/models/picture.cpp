#include "models/picture.hpp"

#include "core/angles.hpp"

#include <cmath>

namespace cg {

std::vector<Vec2> loopEdges(const std::vector<Vec2>& loop)
{
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < loop.size(); ++i) out.insert(out.end(), {loop[i], loop[(i + 1) % loop.size()]});
    return out;
}

Vec2 sunCentre() { return {8.2, 6.4}; }
double sunRadius() { return 1; }

const std::vector<Vec2>& housePicture()
{
    static const std::vector<Vec2> edges = [] {
        std::vector<Vec2> e;
        auto add = [&e](std::vector<Vec2> loop) {
            const auto l = loopEdges(loop);
            e.insert(e.end(), l.begin(), l.end());
        };
        add({{1, 1}, {6, 1}, {6, 4}, {1, 4}});             // walls
        add({{0.5, 4}, {3.5, 6.5}, {6.5, 4}});             // roof
        add({{1.8, 1}, {3, 1}, {3, 3}, {1.8, 3}});         // door
        add({{4, 2}, {5.2, 2}, {5.2, 3.2}, {4, 3.2}});     // window of the house
        add({{5, 5.6}, {5.6, 5.6}, {5.6, 6.6}, {5, 6.6}}); // chimney (through the roof line)
        const int n = 36;
        const Vec2 c = sunCentre();
        const double r = sunRadius();
        for (int i = 0; i < n; ++i) { // the sun
            const double a = 2 * pi * i / n, b = 2 * pi * (i + 1) / n;
            e.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
            e.push_back({c.x + r * std::cos(b), c.y + r * std::sin(b)});
        }
        return e;
    }();
    return edges;
}

} // namespace cg
