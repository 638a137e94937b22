// The shaded sphere the shading, raster and mesh measurements share: L11's eye, light and
// coefficients (the unit sphere seen from D = 5), in a square frame of `size` pixels, and the
// grey level of an intensity (255 at the brightest the rule can give any point).
#pragma once

#include "algorithms/image_space.hpp"
#include "algorithms/shading.hpp"
#include "algorithms/sphere_image.hpp"
#include "algorithms/sphere_shading.hpp"
#include "transforms/viewing.hpp"

#include <vector>

namespace lab {

struct LabSphere {
    cg::ViewingTransform view;
    cg::Vec3 light;
    cg::LightCoefficients c;
    cg::FrameSpec frame;
    double white = 1; // the intensity drawn as grey 255
};

LabSphere labSphere(int size);

// Each pixel's grey level, 0 … 255 (not rounded: the error is measured before any rounding).
std::vector<double> greyLevels(const cg::SphereImage& im, double white);

// The analytic sphere and a tessellated one shaded `how`, both at the lab sphere's frame.
cg::SphereImage exactImage(const LabSphere& s);
cg::SphereImage meshImage(const LabSphere& s, const cg::SphereMesh& mesh, cg::SphereShading how);

// A tessellation's errors against the analytic sphere: coverage (fraction of pixels) and mean grey.
struct MeshError {
    double coverage = 0, level = 0;
};
MeshError meshError(const cg::SphereImage& got, const cg::SphereImage& exact, double white);

} // namespace lab
