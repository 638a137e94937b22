// Cohen–Sutherland as a textbook writes it, with no recorder and no guard against rounding:
// the yardstick the engine's silent clipSegment is measured against (issue 11: within 1.3×).
// Same outcode bits, same edge order (T B R L), same formulas, the outside endpoint moved.
#pragma once

#include "core/geometry.hpp"

#include <cstdint>

namespace bench {

struct PlainClip {
    bool visible = false;
    cg::Vec2 a, b;
};

inline std::uint8_t plainOutcode(cg::Vec2 p, const cg::Rect& w)
{
    return static_cast<std::uint8_t>((p.y > w.ymax) << 3 | (p.y < w.ymin) << 2 | (p.x > w.xmax) << 1 | (p.x < w.xmin));
}

inline PlainClip plainCohenSutherland(cg::Vec2 a, cg::Vec2 b, const cg::Rect& w)
{
    std::uint8_t ca = plainOutcode(a, w), cb = plainOutcode(b, w);
    // The bound is no part of the textbook loop: through a corner of a window whose corners are
    // not integers, rounding can make it alternate between two cut points for ever. On the
    // benchmark's window and segments it is never reached (the setup checks every result).
    for (int cut = 0; cut <= 8; ++cut) {
        if ((ca | cb) == 0) return {true, a, b};
        if ((ca & cb) != 0) return {};
        const std::uint8_t c = ca != 0 ? ca : cb;
        cg::Vec2 p;
        if (c & 8)
            p = {a.x + (b.x - a.x) * (w.ymax - a.y) / (b.y - a.y), w.ymax};
        else if (c & 4)
            p = {a.x + (b.x - a.x) * (w.ymin - a.y) / (b.y - a.y), w.ymin};
        else if (c & 2)
            p = {w.xmax, a.y + (b.y - a.y) * (w.xmax - a.x) / (b.x - a.x)};
        else
            p = {w.xmin, a.y + (b.y - a.y) * (w.xmin - a.x) / (b.x - a.x)};
        if (ca != 0)
            a = p, ca = plainOutcode(p, w);
        else
            b = p, cb = plainOutcode(p, w);
    }
    return {};
}

} // namespace bench
