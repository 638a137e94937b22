// The shading of the sphere experiment (§3.2, figs 3.6, 3.14): a facet's level from the light
// reflected about its normal and the vector to the viewpoint, and the routine New_System that
// moves the axes onto a facet so that Z becomes its normal.
#pragma once

#include "core/matrix.hpp"
#include "models/sphere_facets.hpp"

namespace cg {

// The direct level, fig 3.6 in one formula: l = light − P, R = 2(l·N̂)N̂ − l, v = view − P,
// level = round(255 · max(0, R̂ · v̂)). No ambient or diffuse term, no exponent.
struct DirectLevel {
    Vec3 R, V;           // R̂ and v̂, unit (zero when the light or the view sits at P)
    double cosine = 0;   // R̂ · v̂, before clamping
    double lightDotN = 0; // L̂ · N̂: negative when the facet is lit from behind, which the level ignores
    int level = 0;       // 0…255
};

// At point P with unit normal N, light and view as rectangular positions.
DirectLevel directLevelAt(Vec3 P, Vec3 N, Vec3 light, Vec3 view);
// The thesis's way for a facet: P = endpoint 1 and N̂ = P, the sphere's radius there, not the
// facet's own normal.
DirectLevel directLevel(const SphereFacet& f, Vec3 light, Vec3 view);

// New_System as printed, under row vectors, applied p · T1 · T2 · T3:
//   T1 = translate(−endpoint 1);
//   T2 = [[cos θ, −sin θ, 0, 0], [sin θ, cos θ, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] with
//        θ = the facet's azimuthDeg (−90 + 18·segment): it turns azimuth θ back to 0;
//   T3 = [[cos φ, 0, sin φ, 0], [0, 1, 0, 0], [−sin φ, 0, cos φ, 0], [0, 0, 0, 1]] with
//        φ = the facet's polarDeg (180 − 6·ring): it turns polar angle φ in the XZ plane to 0.
// So endpoint 1 goes to the origin and the radius through it to +Z.
struct NewSystem {
    Mat4 T1, T2, T3;
    Mat4 composite() const { return T1 * T2 * T3; }
};
NewSystem newSystem(const SphereFacet& f);
// The three as the thesis prints them: T1 with −point[i, 1…3], T2 with θ, T3 with φ.
Symbolic newSystemT1Symbolic();
Symbolic newSystemT2Symbolic();
Symbolic newSystemT3Symbolic();

} // namespace cg
