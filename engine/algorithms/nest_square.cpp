#include "algorithms/nest_square.hpp"

#include "core/angles.hpp"
#include "transforms/transform2d.hpp"

#include <cmath>

namespace cg {

Mat3 nestMatrix(Vec2 c, double mu, Recorder* rec)
{
    const double alpha = std::atan2(mu, 1.0 - mu); // radians
    const double s = std::sqrt(mu * mu + (1.0 - mu) * (1.0 - mu));
    const double alphaDeg = degrees(alpha);

    const Mat3 T1 = translate(-c.x, -c.y);
    const Mat3 T2 = rotate(alphaDeg);
    const Mat3 T3 = scale(s, s);
    const Mat3 T4 = translate(c.x, c.y);
    const Mat3 N = T1 * T2 * T3 * T4;

    if (rec) {
        rec->scalar("alpha", alphaDeg, "\u03b1 = atan(\u03bc / (1 \u2212 \u03bc))", "\u00b0");
        rec->scalar("s", s, "s = \u221a(\u03bc\u00b2 + (1 \u2212 \u03bc)\u00b2)");
        rec->matrix("T1", T1, translateSymbolic("\u2212cx", "\u2212cy"));
        rec->matrix("T2", T2, rotateSymbolic("\u03b1"));
        rec->matrix("T3", T3, scaleSymbolic("s", "s"));
        rec->matrix("T4", T4, translateSymbolic("cx", "cy"));
        rec->product("N", N, {"T1", "T2", "T3", "T4"}, nestMatrixSymbolic());
    }
    return N;
}

Symbolic nestMatrixSymbolic()
{
    const std::string m = "\u2212";
    return byRows({
        {"s cos \u03b1", "s sin \u03b1", "0"},
        {m + "s sin \u03b1", "s cos \u03b1", "0"},
        {"cx \u2212 s(cx cos \u03b1 \u2212 cy sin \u03b1)", "cy \u2212 s(cx sin \u03b1 + cy cos \u03b1)", "1"},
    });
}

std::vector<Vec2> pointsAlongEdges(const Square& sq, double mu)
{
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < sq.size(); ++i) out.push_back(lerp(sq[i], sq[(i + 1) % sq.size()], mu));
    return out;
}

std::vector<Square> nestSquares(const Square& first, const Mat3& N, int count)
{
    std::vector<Square> out;
    out.reserve(static_cast<std::size_t>(count) + 1);
    out.push_back(first);
    for (int k = 0; k < count; ++k) {
        Square next;
        for (std::size_t i = 0; i < 4; ++i) next[i] = apply(out.back()[i], N);
        out.push_back(next);
    }
    return out;
}

} // namespace cg
