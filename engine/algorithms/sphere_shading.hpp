// A faceted sphere shaded four ways (§2.4, §3.1), so that the facets' edges can be seen to go:
// flat with the thesis's normal (the radius through endpoint 1), flat with the facet's own
// normal at its centre, Gouraud (the intensity at each corner, interpolated across the facet)
// and per pixel (the normal interpolated, then shaded). Visibility by the z-buffer of
// image_space; every pixel's point is where its ray meets the facet's plane.
#pragma once

#include "algorithms/image_space.hpp"
#include "algorithms/shading.hpp"
#include "algorithms/sphere_image.hpp"
#include "models/uv_sphere.hpp"
#include "transforms/viewing.hpp"

namespace cg {

enum class SphereShading { FlatEndpoint1, FlatCentre, Gouraud, PerPixel };

// `mesh` seen through `view` and lit from `light` (world): `visit` for each pixel a facet covers,
// with the rule as `how` applies it there, as visitExactSphere does for the true sphere.
void visitShadedSphere(const SphereMesh& mesh, SphereShading how, const ViewingTransform& view, Vec3 light,
                       const FrameSpec& frame, const PixelVisit& visit);

// The intensities of `mesh` seen through `view` and lit from `light` (world), as exactSphereImage
// gives them for the true sphere: each term, their sum, and which pixels a facet covers.
SphereImage shadedSphereImage(const SphereMesh& mesh, SphereShading how, const ViewingTransform& view, Vec3 light,
                              const LightCoefficients& c, const FrameSpec& frame);

} // namespace cg
