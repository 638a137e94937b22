#include "models/sphere_facets.hpp"

#include "transforms/spherical.hpp"

#include <stdexcept>
#include <string>

namespace cg {

namespace {

Vec3 onSphere(double polarDeg, double azimuthDeg) { return toRectangular({1, azimuthDeg, polarDeg}); }

Vec3 unit(Vec3 v) { return (1 / length(v)) * v; }

Vec3 meanOf(const std::vector<Vec3>& pts)
{
    Vec3 c;
    for (Vec3 p : pts) c = c + (1.0 / static_cast<double>(pts.size())) * p;
    return c;
}

// Corners from endpoint 1 counter-clockwise seen from outside: east × north points outward.
std::vector<Vec3> corners(int ring, double south, double north, double west, double east)
{
    const Vec3 sw = onSphere(south, west), se = onSphere(south, east), ne = onSphere(north, east),
               nw = onSphere(north, west);
    if (ring == 0) return {sw, ne, nw};                 // sw and se are both the south pole
    if (ring == sphereRings - 1) return {sw, se, ne};   // ne and nw are both the north pole
    return {sw, se, ne, nw};
}

} // namespace

SphereFacet sphereFacet(int i)
{
    if (i < 1 || i > sphereFacetCount) throw std::out_of_range("sphere facet " + std::to_string(i));
    SphereFacet f;
    f.index = i;
    f.ring = (i - 1) / sphereSegments;
    f.segment = (i - 1) % sphereSegments;
    f.polarDeg = 180 - sphereRingDeg * f.ring;
    f.azimuthDeg = -90 + sphereSegmentDeg * f.segment;
    f.endpoint1 = onSphere(f.polarDeg, f.azimuthDeg);
    f.face.vertices =
        corners(f.ring, f.polarDeg, f.polarDeg - sphereRingDeg, f.azimuthDeg, f.azimuthDeg + sphereSegmentDeg);
    f.centre = meanOf(f.face.vertices);
    f.normal = unit(newellNormal(f.face.vertices));
    return f;
}

std::vector<SphereFacet> sphereFacets()
{
    std::vector<SphereFacet> out;
    out.reserve(sphereFacetCount);
    for (int i = 1; i <= sphereFacetCount; ++i) out.push_back(sphereFacet(i));
    return out;
}

} // namespace cg
