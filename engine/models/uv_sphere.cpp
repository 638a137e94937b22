#include "models/uv_sphere.hpp"

#include <cmath>

namespace cg {

Vec3 onUnitSphere(double polarDeg, double azimuthDeg)
{
    const double rad = std::acos(-1.0) / 180, p = polarDeg * rad, a = azimuthDeg * rad;
    return {std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p)};
}

SphereMesh uvSphere(int rings, int segments)
{
    SphereMesh m{rings, segments, {}, {}};
    const double dp = 180.0 / rings, da = 360.0 / segments;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            // From the south pole up: the lower edge at polar 180 − r·dp, azimuths from −90°.
            const double lo = 180 - r * dp, hi = 180 - (r + 1) * dp, a0 = -90 + s * da, a1 = a0 + da;
            Face f;
            f.vertices.push_back(onUnitSphere(lo, a0));
            if (r > 0) f.vertices.push_back(onUnitSphere(lo, a1)); // the south pole is one corner
            f.vertices.push_back(onUnitSphere(hi, a1));
            if (r < rings - 1) f.vertices.push_back(onUnitSphere(hi, a0)); // and the north pole
            m.endpoint1.push_back(onUnitSphere(lo, a0));
            m.facets.push_back(std::move(f));
        }
    return m;
}

} // namespace cg
