// Rectangular (x, y, z) and spherical (D, θ, φ) coordinates (§2.2, fig 2.8):
// x = D sinφ cosθ, y = D sinφ sinθ, z = D cosφ; φ from +Z, θ from +X in the XY plane.
#pragma once

#include "core/geometry.hpp"

namespace cg {

struct Spherical {
    double D = 0, thetaDeg = 0, phiDeg = 0;
};

Vec3 toRectangular(const Spherical& s);

// The way back. At a pole (on the Z axis) θ can be anything and is given as 0; at the
// origin φ can be anything too. `defined` says whether the angles are determined.
struct SphericalResult {
    Spherical s;
    bool thetaDefined = true, phiDefined = true;
};
SphericalResult toSpherical(Vec3 p);

} // namespace cg
