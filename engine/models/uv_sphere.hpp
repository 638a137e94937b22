// A unit sphere at the origin cut into `rings` bands of latitude and `segments` of longitude,
// each cell a facet (a triangle at the poles, else a quadrilateral), counter-clockwise seen from
// outside. The thesis's model is 30 rings of 20 (§3.1); L11 and the Lab vary them to find the
// least mesh that serves.
#pragma once

#include "core/face.hpp"

#include <vector>

namespace cg {

struct SphereMesh {
    int rings = 0, segments = 0;
    std::vector<Face> facets;     // ring by ring from the south pole, segment by segment from −90°
    std::vector<Vec3> endpoint1;  // each facet's "endpoint 1" (§3.1): its lowest-latitude, first-longitude corner
};

// rings ≥ 2, segments ≥ 3.
SphereMesh uvSphere(int rings, int segments);

// The point of the unit sphere at polar angle `polar` (degrees down from +Z) and `azimuth`
// (degrees about Z from +X): L04's spherical coordinates at radius 1.
Vec3 onUnitSphere(double polarDeg, double azimuthDeg);

// The corners of the cell of ring `ring` (of `rings`, from the south pole) between the polar
// angles south > north and the azimuths west < east, from its south-west corner ("endpoint 1")
// counter-clockwise seen from outside; a polar cell is a triangle.
std::vector<Vec3> sphereCell(int ring, int rings, double south, double north, double west, double east);

} // namespace cg
