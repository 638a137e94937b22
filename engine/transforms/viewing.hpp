// Viewing in three dimensions (§2.2.3, §2.2.4): the transform T = T1·T2·T3·T4 from world
// coordinates to the eye's, for an eye at distance D in the direction (θ, φ) looking at the
// world's origin; the central projection d·Xe/Ze; the normalised depth.
#pragma once

#include "core/matrix.hpp"

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace cg {

struct ViewingTransform {
    Mat4 T1; // origin to the eye: translate(−D sinφ cosθ, −D sinφ sinθ, −D cosφ)
    // T2 and T3 turn the axes in opposite senses (L05: the axes turn by minus the points' angle).
    Mat4 T2; // L04's Rz(90° − θ): turns points by +(90° − θ), so the axes by θ − 90° (clockwise for θ < 90°)
    Mat4 T3; // L04's Rx(φ − 180°): turns points by φ − 180°, so the axes by +(180° − φ)
    Mat4 T4; // x to the viewer's right: diag(−1, 1, 1, 1)
    Mat4 T;  // eyeFromWorld = T1·T2·T3·T4, bottom row (0, 0, D, 1)
};

ViewingTransform eyeFromWorld(double thetaDeg, double phiDeg, double D);

Symbolic viewT1Symbolic();
Symbolic viewT2Symbolic();
Symbolic viewT3Symbolic();
Symbolic viewT4Symbolic();
Symbolic viewTSymbolic();
// The products on the way: T1·T2 (bottom row 0, −D sinφ, −D cosφ) and T1·T2·T3 (bottom row 0, 0, D).
Symbolic viewT12Symbolic();
Symbolic viewT123Symbolic();

// The points of an arc about the line through `centre` along the unit `axis`: `start` (a unit
// vector across the axis) turned by 0…`degrees` counter-clockwise seen from the axis's tip,
// `radius` out; n + 1 points. The θ and φ of the eye, and the turn of T2 and T3.
std::vector<Vec3> arcAbout(Vec3 centre, Vec3 axis, Vec3 start, double degrees, double radius, int n = 32);

// The eye's position in world coordinates, and its axes Xe, Ye, Ze as world directions.
struct EyeFrame {
    Vec3 at, xAxis, yAxis, zAxis;
};
EyeFrame eyeFrame(const ViewingTransform& v);

// The world directions of the axes a point's coordinates are measured along after C = T1·…·Tk:
// axis j is column j of C's 3×3 part (fig 2.13's axes moving to the eye one matrix at a time).
std::array<Vec3, 3> frameAxes(const Mat4& C);

// The point (xs, ys) of the screen at distance d in front of the eye, in world coordinates; and
// the screen's corners ±S.
Vec3 worldOfScreenPoint(const EyeFrame& f, double d, Vec2 s);
std::vector<Vec3> screenCorners(const EyeFrame& f, double d, double S);

// The screen point (d·Xe/Ze, d·Ye/Ze); nothing for Ze ≤ 0, a point at or behind the eye.
std::optional<Vec2> project(Vec3 eye, double d);

// The part of the eye-space segment a–b with Ze ≥ near; nothing when all of it is nearer.
std::optional<std::pair<Vec3, Vec3>> clipNear(Vec3 a, Vec3 b, double near);

// Eye-space segments (pairs a, b, a, b, …) cut at Ze = near and projected at distance d.
std::vector<Vec2> projectSegments(const std::vector<Vec3>& eyePairs, double d, double near);

// The parallel projection that perspective tends to as D and d grow together: (k·Xe, k·Ye).
Vec2 parallelProject(Vec3 eye, double k);

// §2.2.3.3, fig 2.14: a screen point counted in dots from the screen's centre, (xs, ys) with y
// up, to the pixel (X, Y) = (L + PCF·xs, M − ys) of a screen with its centre at (L, M) and y
// down: [xs ys 1]·[[PCF, 0, 0], [0, −1, 0], [L, M, 1]]. PCF corrects x for dots that are not
// square (L03's SCF).
Mat3 pixelsFromScreen(double L, double M, double pcf);
Symbolic pixelsFromScreenSymbolic();
// What fig 2.14 prints instead, xs = PCF·[xs + L], ys = −[ys + M]: the centre goes to (PCF·L, −M),
// above the screen's top edge.
Vec2 printedPixels(Vec2 s, double L, double M, double pcf);

// §2.2.4: eye-space depth Ze in [K1, K2] to the normalised depth Z' = α − β/Ze, with
// α = K2/(K2 − K1) and β = K1·K2/(K2 − K1): 0 at K1, 1 at K2, a function of 1/Ze.
struct DepthMap {
    double K1 = 1, K2 = 10;
    bool valid() const { return K1 > 0 && K1 < K2; }
    double alpha() const { return K2 / (K2 - K1); }
    double beta() const { return K1 * K2 / (K2 - K1); }
    double normalised(double Ze) const { return alpha() - beta() / Ze; }
    // The way back: the depth at which Z' is reached, Ze = β / (α − Z').
    double depthAt(double zPrime) const { return beta() / (alpha() - zPrime); }
    // The depth that level k of `levels` equal steps of Z' covers, [depthAt(k/n), depthAt((k+1)/n)].
    double levelSpan(int k, int levels) const;
    // The depth where level k of `levels` begins: K1 for k = 0, K2 for k = levels.
    double levelStart(int k, int levels) const;
    // The level Z' is stored as with `levels` equal steps: floor(n·Z'), K2 itself in the last.
    int level(double Ze, int levels) const;

    // What is wrong with a range that is not valid(), in the order it is checked.
    enum class Fault {
        None,
        BehindEye,   // K1 ≤ 0: the near end at or behind the eye, where β/Ze breaks down
        NoThickness, // K1 = K2: the formulas divide by K2 − K1 = 0
        Reversed,    // K1 > K2: the nearer end gets 1 and the farther 0
    };
    Fault fault() const;
};

// The depth of the point of an eye-space edge, from depth za to depth zb, whose image is the
// fraction s of the way along the edge's image on the screen: 1/Ze, not Ze, is linear there, so
// 1/Ze = (1 − s)/za + s/zb.
double depthAlongImage(double za, double zb, double s);

} // namespace cg
