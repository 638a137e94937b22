#include "models/uv_sphere.hpp"

#include "transforms/spherical.hpp"

namespace cg {

Vec3 onUnitSphere(double polarDeg, double azimuthDeg) { return toRectangular({1, azimuthDeg, polarDeg}); }

std::vector<Vec3> sphereCell(int ring, int rings, double south, double north, double west, double east)
{
    // East × north points outward, so south-west, south-east, north-east, north-west turn counter-clockwise.
    const Vec3 sw = onUnitSphere(south, west), se = onUnitSphere(south, east), ne = onUnitSphere(north, east),
               nw = onUnitSphere(north, west);
    if (ring == 0) return {sw, ne, nw};         // sw and se are both the south pole
    if (ring == rings - 1) return {sw, se, ne}; // ne and nw are both the north pole
    return {sw, se, ne, nw};
}

SphereMesh uvSphere(int rings, int segments)
{
    SphereMesh m{rings, segments, {}, {}};
    const double dp = 180.0 / rings, da = 360.0 / segments;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            // From the south pole up: the lower edge at polar 180 − r·dp, azimuths from −90°.
            const double lo = 180 - r * dp, a0 = -90 + s * da;
            Face f{sphereCell(r, rings, lo, lo - dp, a0, a0 + da)};
            m.endpoint1.push_back(onUnitSphere(lo, a0));
            m.facets.push_back(std::move(f));
        }
    return m;
}

} // namespace cg
