// The raster benchmarks' scene, shared by the engine's z-buffer and the optional OSMesa run so
// that both draw the same faces: the thesis's 600 facets (§3.1) in eye coordinates, seen as the
// Lab's raster stage sees its sphere (L11's eye: θ −60°, φ 70°, D 5; the screen at d 5, ±1.3).
#pragma once

#include "algorithms/backface.hpp"
#include "algorithms/image_space.hpp"
#include "models/sphere_facets.hpp"
#include "transforms/spherical.hpp"
#include "transforms/transform3d.hpp"
#include "transforms/viewing.hpp"

#include <vector>

namespace bench {

constexpr double sphereEyeTheta = -60, sphereEyePhi = 70, sphereEyeD = 5;

inline cg::FrameSpec sphereFrame(int size) { return {size, size, 1.3, 5}; }

// Every facet in eye coordinates, facet i at [i − 1]; with `frontOnly` only those the eye can
// see, culled in world coordinates (eye space is mirrored, so there a face's turn is reversed).
inline std::vector<cg::Face> sphereEyeFaces(bool frontOnly)
{
    const cg::ViewingTransform view = cg::eyeFromWorld(sphereEyeTheta, sphereEyePhi, sphereEyeD);
    const cg::Vec3 eye = cg::toRectangular({sphereEyeD, sphereEyeTheta, sphereEyePhi});
    std::vector<cg::Face> faces;
    for (const cg::SphereFacet& f : cg::sphereFacets())
        if (!frontOnly || cg::backfaceTest(f.face, eye).side == cg::FaceSide::Front)
            faces.push_back({cg::applyAll(f.face.vertices, view.T), f.face.rgb});
    return faces;
}

} // namespace bench
