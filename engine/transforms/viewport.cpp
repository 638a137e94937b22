#include "transforms/viewport.hpp"

#include "core/angles.hpp"
#include "core/scene.hpp"
#include "transforms/transform2d.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

std::optional<ViewportFromWindow> viewportFromWindow(const Rect& w, const Rect& v)
{
    if (!hasExtent(w) || !hasExtent(v)) return std::nullopt;
    ViewportFromWindow m;
    m.S1 = v.width() / w.width();
    m.S2 = v.height() / w.height();
    m.Tw = translate(-w.xmin, -w.ymin);
    m.S = scale(m.S1, m.S2);
    m.Tv = translate(v.xmin, v.ymin);
    m.W = m.Tw * m.S * m.Tv;
    return m;
}

UniformViewportFromWindow uniformViewportFromWindow(const Rect& w, const Rect& v)
{
    UniformViewportFromWindow u;
    u.s = std::min(v.width() / w.width(), v.height() / w.height());
    // Centred: the spare room of the looser axis split evenly on both sides.
    u.corner = {v.xmin + (v.width() - u.s * w.width()) / 2, v.ymin + (v.height() - u.s * w.height()) / 2};
    u.Su = scale(u.s, u.s);
    u.Tvu = translate(u.corner.x, u.corner.y);
    u.Wu = translate(-w.xmin, -w.ymin) * u.Su * u.Tvu;
    return u;
}

std::optional<Rect> windowFromViewportRect(const Rect& w, const Rect& v, const Rect& r)
{
    const auto m = viewportFromWindow(w, v);
    if (!m) return std::nullopt;
    // The mapping undone: x = Xwmin + (xv − Xvmin) / S1, and the same along y with S2.
    const Rect z{w.xmin + (r.xmin - v.xmin) / m->S1, w.ymin + (r.ymin - v.ymin) / m->S2,
                 w.xmin + (r.xmax - v.xmin) / m->S1, w.ymin + (r.ymax - v.ymin) / m->S2};
    // A zoom window too small for a mapping of its own is no zoom window.
    if (!hasExtent(z)) return std::nullopt;
    return z;
}

Mat3 flipY() { return scale(1, -1); }

const std::vector<Display>& displays()
{
    static const std::vector<Display> all = {
        {"cga", 640, 200, 4, 3},
        {"hercules", 720, 348, 4, 3},
        {"digiimage", 256, 256, 4, 3},
        {"square", 1920, 1080, 16, 9},
    };
    return all;
}

double screenCoordinateFactor(const Display& d) { return (d.height / d.dotsDown) / (d.width / d.dotsAcross); }

std::vector<Vec2> circleOnDisplay(const Display& d, double factor, Vec2 offset, double unit)
{
    const double dotW = unit * d.width / d.dotsAcross, dotH = unit * d.height / d.dotsDown;
    const double r = 0.32 * d.dotsDown, cx = d.dotsAcross / 2.0, cy = d.dotsDown / 2.0;
    std::vector<Vec2> pts;
    for (int i = 0; i < 72; ++i) {
        const double a = 2 * pi * i / 72;
        pts.push_back({offset.x + (cx + factor * r * std::cos(a)) * dotW, offset.y + (cy + r * std::sin(a)) * dotH});
    }
    return pts;
}

} // namespace cg
