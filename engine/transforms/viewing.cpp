#include "transforms/viewing.hpp"

#include "core/angles.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

namespace {
const std::string kMinus = "\u2212";
}

ViewingTransform eyeFromWorld(double theta, double phi, double D)
{
    const double st = sinDeg(theta), ct = cosDeg(theta), sp = sinDeg(phi), cp = cosDeg(phi);
    ViewingTransform v;
    v.T1 = translate3(-D * sp * ct, -D * sp * st, -D * cp);
    v.T2 = Mat4{{st, ct, 0, 0, -ct, st, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    v.T3 = Mat4{{1, 0, 0, 0, 0, -cp, -sp, 0, 0, sp, -cp, 0, 0, 0, 0, 1}};
    v.T4 = scale3(-1, 1, 1);
    v.T = v.T1 * v.T2 * v.T3 * v.T4;
    return v;
}

Symbolic viewT1Symbolic()
{
    return translate3Symbolic(kMinus + "D sin\u03c6 cos\u03b8", kMinus + "D sin\u03c6 sin\u03b8",
                              kMinus + "D cos\u03c6");
}

Symbolic viewT2Symbolic()
{
    return byRows({
        {"sin\u03b8", "cos\u03b8", "0", "0"},
        {kMinus + "cos\u03b8", "sin\u03b8", "0", "0"},
        {"0", "0", "1", "0"},
        {"0", "0", "0", "1"},
    });
}

Symbolic viewT3Symbolic()
{
    return byRows({
        {"1", "0", "0", "0"},
        {"0", kMinus + "cos\u03c6", kMinus + "sin\u03c6", "0"},
        {"0", "sin\u03c6", kMinus + "cos\u03c6", "0"},
        {"0", "0", "0", "1"},
    });
}

Symbolic viewT4Symbolic() { return scale3Symbolic(kMinus + "1", "1", "1"); }

Symbolic viewTSymbolic()
{
    return byRows({
        {kMinus + "sin\u03b8", kMinus + "cos\u03b8 cos\u03c6", kMinus + "cos\u03b8 sin\u03c6", "0"},
        {"cos\u03b8", kMinus + "sin\u03b8 cos\u03c6", kMinus + "sin\u03b8 sin\u03c6", "0"},
        {"0", "sin\u03c6", kMinus + "cos\u03c6", "0"},
        {"0", "0", "D", "1"},
    });
}

Symbolic viewT12Symbolic()
{
    return byRows({
        {"sin\u03b8", "cos\u03b8", "0", "0"},
        {kMinus + "cos\u03b8", "sin\u03b8", "0", "0"},
        {"0", "0", "1", "0"},
        {"0", kMinus + "D sin\u03c6", kMinus + "D cos\u03c6", "1"},
    });
}

Symbolic viewT123Symbolic()
{
    return byRows({
        {"sin\u03b8", kMinus + "cos\u03b8 cos\u03c6", kMinus + "cos\u03b8 sin\u03c6", "0"},
        {kMinus + "cos\u03b8", kMinus + "sin\u03b8 cos\u03c6", kMinus + "sin\u03b8 sin\u03c6", "0"},
        {"0", "sin\u03c6", kMinus + "cos\u03c6", "0"},
        {"0", "0", "D", "1"},
    });
}

EyeFrame eyeFrame(const ViewingTransform& v)
{
    // T1 moves the eye to the origin, so the eye is minus T1's translation; T's 3×3 part has
    // orthonormal columns, and the world direction of eye axis k is column k.
    const auto axes = frameAxes(v.T);
    return {{-v.T1(3, 0), -v.T1(3, 1), -v.T1(3, 2)}, axes[0], axes[1], axes[2]};
}

std::array<Vec3, 3> frameAxes(const Mat4& C)
{
    return {{{C(0, 0), C(1, 0), C(2, 0)}, {C(0, 1), C(1, 1), C(2, 1)}, {C(0, 2), C(1, 2), C(2, 2)}}};
}

Vec3 worldOfScreenPoint(const EyeFrame& f, double d, Vec2 s)
{
    return f.at + d * f.zAxis + s.x * f.xAxis + s.y * f.yAxis;
}

std::vector<Vec3> screenCorners(const EyeFrame& f, double d, double S)
{
    return {worldOfScreenPoint(f, d, {-S, -S}), worldOfScreenPoint(f, d, {S, -S}), worldOfScreenPoint(f, d, {S, S}),
            worldOfScreenPoint(f, d, {-S, S})};
}

std::vector<Vec2> projectSegments(const std::vector<Vec3>& e, double d, double near)
{
    std::vector<Vec2> out;
    for (std::size_t i = 0; i + 1 < e.size(); i += 2) {
        const auto cut = clipNear(e[i], e[i + 1], near);
        if (!cut) continue;
        out.push_back(*project(cut->first, d));
        out.push_back(*project(cut->second, d));
    }
    return out;
}

Vec2 parallelProject(Vec3 e, double k) { return {k * e.x, k * e.y}; }

Mat3 pixelsFromScreen(double L, double M, double pcf) { return Mat3{{pcf, 0, 0, 0, -1, 0, L, M, 1}}; }

Symbolic pixelsFromScreenSymbolic()
{
    return byRows({{"PCF", "0", "0"}, {"0", kMinus + "1", "0"}, {"L", "M", "1"}});
}

Vec2 printedPixels(Vec2 s, double L, double M, double pcf) { return {pcf * (s.x + L), -(s.y + M)}; }

std::vector<Vec3> arcAbout(Vec3 centre, Vec3 axis, Vec3 start, double degrees, double radius, int n)
{
    // Rodrigues's turn of a vector across the axis: start·cos α + (axis × start)·sin α.
    const Vec3 across = cross(axis, start);
    std::vector<Vec3> out;
    for (int i = 0; i <= n; ++i) {
        const double a = degrees * i / n;
        out.push_back(centre + radius * (cosDeg(a) * start + sinDeg(a) * across));
    }
    return out;
}

std::optional<Vec2> project(Vec3 e, double d)
{
    if (!(e.z > 0)) return std::nullopt;
    return Vec2{d * e.x / e.z, d * e.y / e.z};
}

std::optional<std::pair<Vec3, Vec3>> clipNear(Vec3 a, Vec3 b, double near)
{
    const bool ina = a.z >= near, inb = b.z >= near;
    if (ina && inb) return std::pair{a, b};
    if (!ina && !inb) return std::nullopt;
    // The point where the segment crosses Ze = near; the divisor is not zero, the ends differ.
    const double t = (near - a.z) / (b.z - a.z);
    const Vec3 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), near};
    return ina ? std::pair{a, c} : std::pair{c, b};
}

double DepthMap::levelSpan(int k, int levels) const
{
    // The ends are K1 and K2 themselves rather than β/(α − 0) and β/(α − 1), which round.
    const double from = k == 0 ? K1 : depthAt(double(k) / levels);
    const double to = k + 1 == levels ? K2 : depthAt(double(k + 1) / levels);
    return to - from;
}

double DepthMap::levelStart(int k, int levels) const
{
    if (k <= 0) return K1;
    if (k >= levels) return K2;
    return depthAt(double(k) / levels);
}

int DepthMap::level(double Ze, int levels) const
{
    const int k = static_cast<int>(std::floor(normalised(Ze) * levels));
    return std::clamp(k, 0, levels - 1);
}

DepthMap::Fault DepthMap::fault() const
{
    if (!(K1 > 0)) return Fault::BehindEye;
    if (K1 == K2) return Fault::NoThickness;
    if (K1 > K2) return Fault::Reversed;
    return Fault::None;
}

double depthAlongImage(double za, double zb, double s) { return 1 / ((1 - s) / za + s / zb); }

} // namespace cg
