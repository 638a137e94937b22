// Viewing in three dimensions (§2.2.3, §2.2.4): the transform T = T1·T2·T3·T4 from world
// coordinates to the eye's, for an eye at distance D in the direction (θ, φ) looking at the
// world's origin; the central projection d·Xe/Ze; the normalised depth.
#pragma once

#include "core/matrix.hpp"

#include <optional>
#include <utility>

namespace cg {

struct ViewingTransform {
    Mat4 T1; // origin to the eye: translate(−D sinφ cosθ, −D sinφ sinθ, −D cosφ)
    Mat4 T2; // Rz(90° − θ)
    Mat4 T3; // Rx'(180° − φ)
    Mat4 T4; // x to the viewer's right: diag(−1, 1, 1, 1)
    Mat4 T;  // eyeFromWorld = T1·T2·T3·T4, bottom row (0, 0, D, 1)
};

ViewingTransform eyeFromWorld(double thetaDeg, double phiDeg, double D);

Symbolic viewT1Symbolic();
Symbolic viewT2Symbolic();
Symbolic viewT3Symbolic();
Symbolic viewT4Symbolic();
Symbolic viewTSymbolic();

// The eye's position in world coordinates, and its axes Xe, Ye, Ze as world directions.
struct EyeFrame {
    Vec3 at, xAxis, yAxis, zAxis;
};
EyeFrame eyeFrame(const ViewingTransform& v, double thetaDeg, double phiDeg, double D);

// The screen point (d·Xe/Ze, d·Ye/Ze); nothing for Ze ≤ 0, a point at or behind the eye.
std::optional<Vec2> project(Vec3 eye, double d);

// The part of the eye-space segment a–b with Ze ≥ near; nothing when all of it is nearer.
std::optional<std::pair<Vec3, Vec3>> clipNear(Vec3 a, Vec3 b, double near);

// §2.2.4: Z' = α − β/Ze with α = K2/(K2 − K1), β = K1·K2/(K2 − K1): 0 at K1, 1 at K2.
double normalisedDepth(double Ze, double K1, double K2);

} // namespace cg
