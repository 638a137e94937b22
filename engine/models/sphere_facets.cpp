#include "models/sphere_facets.hpp"

#include "models/uv_sphere.hpp"

#include <stdexcept>
#include <string>

namespace cg {

namespace {

Vec3 unit(Vec3 v) { return (1 / length(v)) * v; }

Vec3 meanOf(const std::vector<Vec3>& pts)
{
    Vec3 c;
    for (Vec3 p : pts) c = c + (1.0 / static_cast<double>(pts.size())) * p;
    return c;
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
    f.endpoint1 = onUnitSphere(f.polarDeg, f.azimuthDeg);
    f.face.vertices = sphereCell(f.ring, sphereRings, f.polarDeg, f.polarDeg - sphereRingDeg, f.azimuthDeg,
                                 f.azimuthDeg + sphereSegmentDeg);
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
