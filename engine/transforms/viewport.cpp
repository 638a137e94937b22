#include "transforms/viewport.hpp"

#include "transforms/transform2d.hpp"

namespace cg {

std::optional<WindowToViewport> windowToViewport(const Rect& w, const Rect& v)
{
    if (!(w.width() > 0) || !(w.height() > 0)) return std::nullopt;
    WindowToViewport m;
    m.S1 = v.width() / w.width();
    m.S2 = v.height() / w.height();
    m.Tw = translate(-w.xmin, -w.ymin);
    m.S = scale(m.S1, m.S2);
    m.Tv = translate(v.xmin, v.ymin);
    m.W = m.Tw * m.S * m.Tv;
    return m;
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

double screenCoordinateFactor(const Display& d)
{
    return (d.height / d.dotsDown) / (d.width / d.dotsAcross);
}

} // namespace cg
