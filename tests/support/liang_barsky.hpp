// Liang–Barsky: the segment as p1 + t(p2 − p1), t kept where all four edges agree. Written
// independently of clip.cpp, with the same rule that the edge itself is inside: the clip tests'
// reference.
#pragma once

#include "core/geometry.hpp"

#include <algorithm>

namespace cg {

struct LiangBarsky {
    bool visible;
    Vec2 a, b;
};

inline LiangBarsky liangBarsky(Vec2 p1, Vec2 p2, const Rect& w)
{
    const double dx = p2.x - p1.x, dy = p2.y - p1.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {p1.x - w.xmin, w.xmax - p1.x, p1.y - w.ymin, w.ymax - p1.y};
    double t0 = 0, t1 = 1;
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return {false, {}, {}};
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
    }
    if (t0 > t1) return {false, {}, {}};
    return {true, {p1.x + t0 * dx, p1.y + t0 * dy}, {p1.x + t1 * dx, p1.y + t1 * dy}};
}

} // namespace cg
