// Routines 2–7 of the sphere experiment's shading (§3.2, figs 3.10–3.12): Reflect_Z_Axis,
// Vector_Reflect, Viewpoint, Find_Angle, Viewpoint_Rotate_X_and_Z_New and
// Projection_and_Adjust, for one facet, a light and a viewpoint given as world rectangular
// positions. Find_Angle comes twice: as printed (θ1 from the printed branches, T4 applied
// first, then θ2 and T5), and corrected so that the turns really take R onto +Y. Both are kept
// so a lesson can show where the printed reading goes wrong; directLevel is the yardstick.
#pragma once

#include "algorithms/sphere_level.hpp"
#include "core/matrix.hpp"
#include "models/sphere_facets.hpp"

namespace cg {

// Reflect_Z_Axis: the light in the facet's system (p · T1 · T2 · T3; the OCR prints "T1 · T3"),
// reflected about the Z axis, the facet's normal: (x, y, z) → (−x, −y, z).
Vec3 reflectZAxis(const SphereFacet& f, Vec3 light);
// Vector_Reflect: the reflected vector R, from the new origin (endpoint 1) to that point.
Vec3 vectorReflect(Vec3 reflectedLightPoint);
// Viewpoint: the viewpoint in the facet's system, p · T1 · T2 · T3.
Vec3 viewpointInFacet(const SphereFacet& f, Vec3 view);

// T4 as printed: the YZ plane turned about X, [[1,0,0,0], [0,c,−s,0], [0,s,c,0], [0,0,0,1]].
// Under row vectors it takes (0, cos θ1, sin θ1) to +Y.
Mat4 thesisT4(double theta1Deg);
// T5 as printed: the XY plane turned about Z, [[c,s,0,0], [−s,c,0,0], [0,0,1,0], [0,0,0,1]].
// Under row vectors it takes (sin θ2, cos θ2, 0) to +Y.
Mat4 thesisT5(double theta2Deg);
// T4 and T5 as printed, with θ1 and θ2.
Symbolic thesisT4Symbolic();
Symbolic thesisT5Symbolic();

// Find_Angle's answer: the two angles, their matrices, and the chain in the order applied.
struct FindAngle {
    double theta1Deg = 0, theta2Deg = 0;
    Mat4 T4, T5;
    Mat4 chain; // thesis: T4 · T5 (θ1 first); corrected: T5 · T4 (θ2 first)
};

// Find_Angle read literally, both angles from R = (x, y, z), h = |R projected on XY|:
//   θ1 = arctan(z/h) for y > 0, π − arctan(z/h) for y < 0; 0 on +Y, π on −Y, π/2 for y = 0
//   (the print's "on Z"; a y = 0 off the Z axis is not covered and takes π/2 too);
//   θ2 = arctan(x/y) for y > 0, −arctan(x/y) for y < 0; 0 for x = 0 (in the YZ plane),
//   ±π/2 for y = 0 (the print's "on ±X", taken by the sign of x);
// then T4 first, T5 second, as routine 6.3 orders them.
FindAngle findAngleThesis(Vec3 R);
// The corrected chain: θ2 = atan2(x, y) about Z first, which takes R into the YZ plane on the
// +Y side (y' = h ≥ 0), then θ1 = atan2(z, h) about X, which takes it onto +Y. Corrected, and
// why: (1) the order: T4 by θ1 = arctan(z/h) takes onto Y only a vector already in the YZ
// plane (T4 leaves x alone, so an R with x ≠ 0 cannot land on Y), so the Z turn must come
// first; (2) with the Z turn first, θ2's y < 0 branch −arctan(x/y) gives cos θ2 = −y/h and
// turns R to x' = −2xy/h instead of 0: atan2(x, y) is the angle whose turn clears x, on either
// side of y; (3) after it y' = h ≥ 0, so θ1's y < 0 branch π − arctan is not needed, and
// atan2(z, h) also covers h = 0 (R on ±Z), where the print says π/2 whatever the sign of z.
FindAngle findAngleCorrected(Vec3 R);

// Viewpoint_Rotate_X_and_Z_New: the viewpoint in the facet's system turned by the chain.
Vec3 viewpointRotateXAndZNew(Vec3 viewInFacet, const FindAngle& a);

// Projection_and_Adjust: the viewpoint vector's component on the new Y axis over its length,
// level = round(255 · max(0, cosine)), rounding half away from zero (std::lround) as
// directLevel does; a viewpoint at the origin gives cosine 0, level 0.
struct Projection {
    double cosine = 0;
    int level = 0;
};
Projection projectionAndAdjust(Vec3 viewFinal);

// Whether v points along +Y: its unit vector's x and z within tol of 0 and its y positive.
bool landsOnY(Vec3 v, double tol);

// One chain's outcome: the angles and matrices, R and the viewpoint after it, and the level.
struct FindAngleChain {
    FindAngle angles;
    Vec3 R;    // R · chain
    Vec3 view; // the viewpoint after T1 · T2 · T3 · chain
    Projection projection;
    bool landsOnY(double tol = 1e-9) const { return cg::landsOnY(R, tol); }
};

// Routines 2–7 for one facet, both readings, and the direct level to compare them with.
struct FindAngleResult {
    Vec3 reflectedLight; // Reflect_Z_Axis
    Vec3 R;              // Vector_Reflect
    Vec3 view;           // Viewpoint, in the facet's system
    FindAngleChain thesis, corrected;
    DirectLevel direct;
};
FindAngleResult findAngleSteps(const SphereFacet& f, Vec3 light, Vec3 view);

} // namespace cg
