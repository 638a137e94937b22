// The authors' sphere of §3.1 (figs 3.7–3.12): the unit sphere at the origin cut into 30 rings
// of 6° of polar angle, each of 20 facets of 18° of azimuth: 600 flat facets, numbered 1…600
// from the south pole up, the rings starting at facets 1, 21, 41, …, 581. Angles as in
// spherical.hpp: polar angle φ down from +Z, azimuth θ about Z from +X, in degrees.
#pragma once

#include "core/face.hpp"

#include <vector>

namespace cg {

constexpr int sphereRings = 30, sphereSegments = 20, sphereFacetCount = sphereRings * sphereSegments;
constexpr double sphereRingDeg = 6, sphereSegmentDeg = 18;

struct SphereFacet {
    int index = 1;        // 1…600
    int ring = 0;         // (index − 1) div 20, 0 at the south pole
    int segment = 0;      // (index − 1) mod 20
    double polarDeg = 0;  // endpoint 1's polar angle: 180 − 6·ring (the facet's southern edge)
    double azimuthDeg = 0; // endpoint 1's azimuth: −90 + 18·segment (the facet's western edge)
    Vec3 endpoint1;       // on the unit sphere at (polarDeg, azimuthDeg): the thesis's normal
    // Counter-clockwise seen from outside, from endpoint 1: east along the southern edge, then
    // north. Four corners, or three in the polar rings, where two corners meet at the pole.
    Face face;
    Vec3 centre;          // the mean of the face's corners: on the facet's plane, inside it
    Vec3 normal;          // the facet's own plane's unit normal, outward
};

// Facet i, 1 ≤ i ≤ 600.
SphereFacet sphereFacet(int i);
// All 600, facet i at [i − 1].
std::vector<SphereFacet> sphereFacets();

} // namespace cg
