#include "algorithms/minimax.hpp"

#include <algorithm>

namespace cg {

Rect boxOf(std::span<const Vec2> points)
{
    Rect r{points[0].x, points[0].y, points[0].x, points[0].y};
    for (const Vec2& p : points)
        r = {std::min(r.xmin, p.x), std::min(r.ymin, p.y), std::max(r.xmax, p.x), std::max(r.ymax, p.y)};
    return r;
}

Minimax minimaxTest(const Rect& a, const Rect& b, Recorder* rec, int ia, int ib)
{
    const bool apart = a.xmax < b.xmin || b.xmax < a.xmin || a.ymax < b.ymin || b.ymax < a.ymin;
    const Minimax m = apart ? Minimax::Disjoint : Minimax::Inconclusive;
    if (rec)
        rec->decision("minimax",
                      {{"a", static_cast<std::int64_t>(ia)},
                       {"b", static_cast<std::int64_t>(ib)},
                       {"maxXA", a.xmax},
                       {"minXB", b.xmin},
                       {"maxXB", b.xmax},
                       {"minXA", a.xmin},
                       {"maxYA", a.ymax},
                       {"minYB", b.ymin},
                       {"maxYB", b.ymax},
                       {"minYA", a.ymin}},
                      apart ? "disjoint" : "inconclusive");
    return m;
}

} // namespace cg
