// The exact visibility reference (issue 9): for a point of the screen, the ray from the eye
// through it, and the nearest face it meets. Written apart from the hidden-surface methods, so
// that each of them can be measured against it.
#pragma once

#include "core/face.hpp"

#include <optional>
#include <span>

namespace cg {

struct RayHit {
    std::size_t face = 0; // index into the faces given
    double t = 0;         // the hit is t·(x, y, d): its Ze is t·d
};

// Faces in eye coordinates (the eye at the origin looking along +Ze, the screen at Ze = d); the
// ray through the screen point (x, y). Both sides of a face count (image space fills every face);
// a face the ray runs along, edge-on, is not hit. Ties go to the lower index.
std::optional<RayHit> nearestAlongRay(std::span<const Face> eyeFaces, Vec2 screen, double d);

} // namespace cg
