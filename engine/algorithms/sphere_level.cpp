#include "algorithms/sphere_level.hpp"

#include "core/angles.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <cmath>

namespace cg {

DirectLevel directLevelAt(Vec3 P, Vec3 N, Vec3 light, Vec3 view)
{
    const Vec3 n = unitOrZero(N), l = light - P;
    DirectLevel d;
    d.R = unitOrZero(2 * dot(l, n) * n - l);
    d.V = unitOrZero(view - P);
    d.cosine = dot(d.R, d.V);
    d.lightDotN = dot(unitOrZero(l), n);
    d.level = static_cast<int>(std::lround(255 * std::max(0.0, d.cosine)));
    return d;
}

DirectLevel directLevel(const SphereFacet& f, Vec3 light, Vec3 view)
{
    return directLevelAt(f.endpoint1, f.endpoint1, light, view);
}

NewSystem newSystem(const SphereFacet& f)
{
    const double ct = cosDeg(f.azimuthDeg), st = sinDeg(f.azimuthDeg);
    const double cp = cosDeg(f.polarDeg), sp = sinDeg(f.polarDeg);
    const Vec3 e = f.endpoint1;
    return {translate3(-e.x, -e.y, -e.z),
            Mat4{{ct, -st, 0, 0, st, ct, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
            Mat4{{cp, 0, sp, 0, 0, 1, 0, 0, -sp, 0, cp, 0, 0, 0, 0, 1}}};
}

Symbolic newSystemT1Symbolic()
{
    const std::string minus = "\u2212";
    return translate3Symbolic(minus + "x\u2081", minus + "y\u2081", minus + "z\u2081");
}

Symbolic newSystemT2Symbolic()
{
    return byRows({{"cos\u03b8", "\u2212sin\u03b8", "0", "0"},
                   {"sin\u03b8", "cos\u03b8", "0", "0"},
                   {"0", "0", "1", "0"},
                   {"0", "0", "0", "1"}});
}

Symbolic newSystemT3Symbolic()
{
    return byRows({{"cos\u03c6", "0", "sin\u03c6", "0"},
                   {"0", "1", "0", "0"},
                   {"\u2212sin\u03c6", "0", "cos\u03c6", "0"},
                   {"0", "0", "0", "1"}});
}

} // namespace cg
