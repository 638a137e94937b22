// A face in eye space cut at the plane Ze = near (d/10 in L06–L10) before it is projected: the
// part behind it would project through the eye, turned over. Sutherland–Hodgman against one plane.
#pragma once

#include "core/geometry.hpp"

#include <span>
#include <vector>

namespace cg {

enum class NearCut {
    Whole,  // every vertex at Ze ≥ near
    Cut,    // some in front, some behind: the part in front, with new vertices on the plane
    Behind, // every vertex at Ze < near (or the part in front has no area): left out
};

struct NearCutFace {
    NearCut outcome = NearCut::Whole;
    std::vector<Vec3> vertices; // the part kept, in the face's order
};

NearCutFace cutAtNearPlane(std::span<const Vec3> eyeVertices, double near);

} // namespace cg
