// L06 and L07: the viewing transform T = T1·T2·T3·T4 against its closed form (§2.2.3.2), its
// checks (eye to the origin, origin to (0, 0, D), det −1, an orthonormal 3×3), the central
// projection, points at and behind the eye, and the normalised depth (§2.2.4).
#include "transforms/viewing.hpp"

#include "core/angles.hpp"
#include "transforms/transform3d.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace cg {

namespace {

// §2.2.3.2's T written out from Xe, Ye, Ze as the thesis expands them, with the +D of Ze.
Mat4 closedForm(double theta, double phi, double D)
{
    const double t = theta * pi / 180, f = phi * pi / 180;
    const double st = std::sin(t), ct = std::cos(t), sf = std::sin(f), cf = std::cos(f);
    return Mat4{{-st, -ct * cf, -ct * sf, 0, ct, -st * cf, -st * sf, 0, 0, sf, -cf, 0, 0, 0, D, 1}};
}

double maxAbsDiff(const Mat4& a, const Mat4& b)
{
    double m = 0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(a(r, c) - b(r, c)));
    return m;
}

void expectNear(Vec3 a, Vec3 b, double tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace

TEST(Viewing, CompositeAgreesWithTheClosedForm)
{
    std::mt19937 rng(1988);
    std::uniform_real_distribution<double> th(-360, 360), ph(0, 180), dist(0.5, 100);
    for (int i = 0; i < 1000; ++i) {
        const double theta = th(rng), phi = ph(rng), D = dist(rng);
        const Mat4 T = eyeFromWorld(theta, phi, D).T, want = closedForm(theta, phi, D);
        for (std::size_t k = 0; k < 16; ++k) ASSERT_NEAR(T.m[k], want.m[k], 1e-12 * (1 + D)) << "entry " << k;
    }
}

TEST(Viewing, EyeToOriginAndOriginToD)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> th(-360, 360), ph(0, 180), dist(0.5, 100);
    for (int i = 0; i < 500; ++i) {
        const double theta = th(rng), phi = ph(rng), D = dist(rng);
        const ViewingTransform v = eyeFromWorld(theta, phi, D);
        const Vec3 eye{D * std::sin(phi * pi / 180) * std::cos(theta * pi / 180),
                       D * std::sin(phi * pi / 180) * std::sin(theta * pi / 180), D * std::cos(phi * pi / 180)};
        expectNear(apply(eye, v.T), {0, 0, 0}, 1e-10 * D);
        expectNear(apply(Vec3{0, 0, 0}, v.T), {0, 0, D}, 1e-12 * D);
    }
}

TEST(Viewing, DeterminantIsMinusOneAndTheTurnIsOrthonormal)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> th(-360, 360), ph(0, 180), dist(0.5, 100);
    for (int i = 0; i < 500; ++i) {
        const Mat4 T = eyeFromWorld(th(rng), ph(rng), dist(rng)).T;
        EXPECT_NEAR(determinant(T), -1, 1e-12); // T4 flips handedness
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                double dot = 0;
                for (int k = 0; k < 3; ++k) dot += T(a, k) * T(b, k);
                EXPECT_NEAR(dot, a == b ? 1 : 0, 1e-12);
            }
    }
}

TEST(Viewing, EachFactorAsPrinted)
{
    // θ = 30°, φ = 60°, D = 10: eye at (10·(√3/2)·(√3/2), 10·(√3/2)·½, 10·½) = (7.5, 4.33…, 5).
    const ViewingTransform v = eyeFromWorld(30, 60, 10);
    EXPECT_NEAR(v.T1(3, 0), -7.5, 1e-12);
    EXPECT_NEAR(v.T1(3, 1), -10 * std::sqrt(3.0) / 4, 1e-12);
    EXPECT_NEAR(v.T1(3, 2), -5, 1e-12);
    // T2 = Rz(90° − θ): first row (sinθ, cosθ) = (½, √3/2).
    EXPECT_DOUBLE_EQ(v.T2(0, 0), 0.5);
    EXPECT_NEAR(v.T2(0, 1), std::sqrt(3.0) / 2, 1e-15);
    // T3: (0, −cosφ, −sinφ) in the second row = (0, −½, −√3/2).
    EXPECT_DOUBLE_EQ(v.T3(1, 1), -0.5);
    EXPECT_NEAR(v.T3(1, 2), -std::sqrt(3.0) / 2, 1e-15);
    EXPECT_EQ(v.T4, scale3(-1, 1, 1));
}

// Issue 12: T2 is L04's Rz(90° − θ), turning points by +(90° − θ), so the axes turn the other
// way, by θ − 90°; T3 is Rx(φ − 180°), so its axes turn by +(180° − φ): opposite senses.
TEST(Viewing, T2AndT3TurnTheAxesInOppositeSenses)
{
    for (double theta : {20.0, 35.0, 110.0, -60.0})
        for (double phi : {30.0, 70.0, 150.0}) {
            const ViewingTransform v = eyeFromWorld(theta, phi, 10);
            EXPECT_LT(maxAbsDiff(v.T2, rotateZ(90 - theta)), 1e-15);
            EXPECT_LT(maxAbsDiff(v.T3, rotateX(phi - 180)), 1e-15);
            // X′ after T2 is X turned about Z by θ − 90°: (cos(θ − 90°), sin(θ − 90°)) = (sinθ, −cosθ).
            const auto afterT2 = frameAxes(v.T1 * v.T2);
            const double a = (theta - 90) * pi / 180;
            expectNear(afterT2[0], {std::cos(a), std::sin(a), 0}, 1e-15);
            // Y′ after T3 is Y′ after T2 turned about X′ by +(180° − φ), counter-clockwise from X′'s tip.
            const auto afterT3 = frameAxes(v.T1 * v.T2 * v.T3);
            const double b = (180 - phi) * pi / 180;
            const Vec3 up = cross(afterT2[0], afterT2[1]); // the turn's second direction, here +Z
            expectNear(afterT3[1], std::cos(b) * afterT2[1] + std::sin(b) * up, 1e-15);
            // The arc drawn for the turn ends on the turned axis.
            expectNear(arcAbout({0, 0, 0}, afterT2[0], afterT2[1], 180 - phi, 1).back(), afterT3[1], 1e-12);
        }
}

// The products on the way, written out: T1·T2's bottom row (0, −D sinφ, −D cosφ), T1·T2·T3's (0, 0, D).
TEST(Viewing, PartialProductsHaveTheirClosedForms)
{
    // θ = 30°, φ = 60°, D = 10: −D sinφ = −5√3, −D cosφ = −5.
    const ViewingTransform v = eyeFromWorld(30, 60, 10);
    const Mat4 a = v.T1 * v.T2, b = a * v.T3;
    EXPECT_NEAR(a(3, 0), 0, 1e-12);
    EXPECT_NEAR(a(3, 1), -5 * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(a(3, 2), -5, 1e-12);
    EXPECT_NEAR(b(3, 0), 0, 1e-12);
    EXPECT_NEAR(b(3, 1), 0, 1e-12);
    EXPECT_NEAR(b(3, 2), 10, 1e-12);
    // The 3×3 part of T1·T2·T3 is T's with the first column negated (T4 undone).
    const Mat4 T = closedForm(30, 60, 10);
    for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(b(r, 0), -T(r, 0), 1e-12);
        EXPECT_NEAR(b(r, 1), T(r, 1), 1e-12);
        EXPECT_NEAR(b(r, 2), T(r, 2), 1e-12);
    }
    EXPECT_EQ(viewT12Symbolic().size(), 16u);
    EXPECT_EQ(viewT123Symbolic().size(), 16u);
    EXPECT_EQ(viewT12Symbolic()[13], "\u2212D sin\u03c6");
    EXPECT_EQ(viewT123Symbolic()[14], "D");
}

// Fig 2.14 with the thesis's L = 320, M = 240: right is X = L + PCF·xs, Y = M − ys; the printed
// xs = PCF[xs + L], ys = −[ys + M] sends the centre above the screen.
TEST(Viewing, PixelsOfFigure214)
{
    const Mat3 P = pixelsFromScreen(320, 240, 1);
    const Vec2 centre = apply(Vec2{0, 0}, P), q = apply(Vec2{100, 50}, P);
    EXPECT_DOUBLE_EQ(centre.x, 320);
    EXPECT_DOUBLE_EQ(centre.y, 240);
    EXPECT_DOUBLE_EQ(q.x, 420);
    EXPECT_DOUBLE_EQ(q.y, 190);
    // PCF = 2 doubles x about the centre only: (100, 50) → (520, 190).
    const Vec2 w = apply(Vec2{100, 50}, pixelsFromScreen(320, 240, 2));
    EXPECT_DOUBLE_EQ(w.x, 520);
    EXPECT_DOUBLE_EQ(w.y, 190);
    const Vec2 printed = printedPixels({0, 0}, 320, 240, 1), printed2 = printedPixels({100, 50}, 320, 240, 2);
    EXPECT_DOUBLE_EQ(printed.x, 320);
    EXPECT_DOUBLE_EQ(printed.y, -240);
    EXPECT_DOUBLE_EQ(printed2.x, 840);
    EXPECT_DOUBLE_EQ(printed2.y, -290);
    EXPECT_EQ(pixelsFromScreenSymbolic(), (Symbolic{"PCF", "0", "0", "0", "\u22121", "0", "L", "M", "1"}));
}

TEST(Viewing, EyeOnTheXAxisWorkedByHand)
{
    // θ = 0, φ = 90°, D = 10: the eye at (10, 0, 0) looking back along −X. Then Xe = Y,
    // Ye = Z, Ze = 10 − X; (0, 2, 3) → (2, 3, 10), on a screen at d = 5: (1, 1.5).
    const Mat4 T = eyeFromWorld(0, 90, 10).T;
    expectNear(apply(Vec3{0, 2, 3}, T), {2, 3, 10}, 1e-12);
    const auto s = project(apply(Vec3{0, 2, 3}, T), 5);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->x, 1, 1e-12);
    EXPECT_NEAR(s->y, 1.5, 1e-12);
}

TEST(Viewing, CentralProjectionIsTheSimpleCase)
{
    // §2.2.3.1: θ = −90°, φ = 0 put the eye at (0, 0, D) with Xe = X, Ye = Y, Ze = D − Z.
    const Mat4 T = eyeFromWorld(-90, 0, 20).T;
    expectNear(apply(Vec3{4, 1.5, 4}, T), {4, 1.5, 16}, 1e-12);
    const auto s = project({4, 1.5, 16}, 6); // ys = d·ye/ze = 6·1.5/16
    EXPECT_NEAR(s->y, 0.5625, 1e-15);
}

TEST(Viewing, NoDivideAtOrBehindTheEye)
{
    EXPECT_FALSE(project({1, 1, 0}, 5));
    EXPECT_FALSE(project({1, 1, -2}, 5));
    EXPECT_FALSE(project({1, 1, -0.0}, 5));
    EXPECT_TRUE(project({1, 1, 1e-300}, 5));
}

TEST(Viewing, EdgesAreCutAtTheNearPlane)
{
    const auto both = clipNear({0, 0, 2}, {1, 1, 3}, 0.5);
    ASSERT_TRUE(both);
    EXPECT_EQ(both->first, (Vec3{0, 0, 2}));
    // From Ze = −1 to Ze = 3: the near plane 0.5 is 3/8 of the way.
    const auto cut = clipNear({0, 0, -1}, {8, 0, 3}, 0.5);
    ASSERT_TRUE(cut);
    expectNear(cut->first, {3, 0, 0.5}, 1e-12);
    expectNear(cut->second, {8, 0, 3}, 0);
    EXPECT_FALSE(clipNear({0, 0, -1}, {1, 1, 0.2}, 0.5));
}

TEST(Depth, ZeroAtK1OneAtK2AndIncreasing)
{
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> k(0.01, 50), u(0, 1);
    for (int i = 0; i < 500; ++i) {
        const double K1 = k(rng), K2 = K1 + k(rng);
        const DepthMap m{K1, K2};
        EXPECT_NEAR(m.normalised(K1), 0, 1e-12);
        EXPECT_NEAR(m.normalised(K2), 1, 1e-12);
        const double a = K1 + (K2 - K1) * u(rng), b = K1 + (K2 - K1) * u(rng);
        if (a < b) EXPECT_LT(m.normalised(a), m.normalised(b));
        // The other form of the same formula: K2 (Ze − K1) / ((K2 − K1) Ze).
        EXPECT_NEAR(m.normalised(a), K2 * (a - K1) / ((K2 - K1) * a), 1e-12);
        // And the way back.
        EXPECT_NEAR(m.depthAt(m.normalised(a)), a, 1e-9 * a);
    }
    // K1 = 1, K2 = 10: Z′ = ½ at 2·K1·K2/(K1 + K2) = 20/11.
    const DepthMap m{1, 10};
    EXPECT_NEAR(m.normalised(20.0 / 11), 0.5, 1e-15);
    // 16 levels, α = β = 10/9: the first covers Ze(1/16) − K1, Ze(1/16) = (10/9)/(10/9 − 1/16) = 160/151.
    EXPECT_NEAR(m.levelSpan(0, 16), 160.0 / 151 - 1, 1e-12);
    // The last level: from Ze(15/16) = (10/9) / (10/9 − 15/16) = 160/25 = 6.4 to 10.
    EXPECT_NEAR(m.levelSpan(15, 16), 10 - 6.4, 1e-12);
}

// Two surfaces in the last of 16 levels, worked by hand: K1 = 1, K2 = 10, α = β = 10/9. Ze = 7.3
// gives Z′ = (10/9)(1 − 1/7.3) = 0.9589 and Ze = 9.1 gives 0.9890; 16·Z′ = 15.34 and 15.82, both
// level 15. The same gap of 1.8 near the eye, 1.45 and 3.25: Z′ = 0.3448 and 0.7692, levels 5 and 12.
TEST(Depth, TwoFarSurfacesShareALevelAndTwoNearOnesDoNot)
{
    const DepthMap m{1, 10};
    EXPECT_EQ(m.level(7.3, 16), 15);
    EXPECT_EQ(m.level(9.1, 16), 15);
    EXPECT_EQ(m.level(1.45, 16), 5);
    EXPECT_EQ(m.level(3.25, 16), 12);
    EXPECT_EQ(m.level(1, 16), 0);
    EXPECT_EQ(m.level(10, 16), 15); // K2 is in the last level, not a 17th
    EXPECT_DOUBLE_EQ(m.levelStart(0, 16), 1);
    EXPECT_NEAR(m.levelStart(15, 16), 6.4, 1e-12);
    EXPECT_DOUBLE_EQ(m.levelStart(16, 16), 10);
}

TEST(Depth, WhatIsWrongWithARange)
{
    EXPECT_EQ((DepthMap{1, 10}.fault()), DepthMap::Fault::None);
    EXPECT_EQ((DepthMap{10, 5}.fault()), DepthMap::Fault::Reversed);
    EXPECT_EQ((DepthMap{4, 4}.fault()), DepthMap::Fault::NoThickness);
    EXPECT_EQ((DepthMap{0, 4}.fault()), DepthMap::Fault::BehindEye);
    EXPECT_EQ((DepthMap{-1, -4}.fault()), DepthMap::Fault::BehindEye);
    // Backwards, the formulas still give 0 at K1 and 1 at K2, but K2 is now the nearer end:
    // K1 = 10, K2 = 5, α = 5/(−5) = −1, β = 50/(−5) = −10, Z′(5) = −1 + 10/5 = 1.
    const DepthMap back{10, 5};
    EXPECT_DOUBLE_EQ(back.alpha(), -1);
    EXPECT_DOUBLE_EQ(back.beta(), -10);
    EXPECT_DOUBLE_EQ(back.normalised(5), 1);
    EXPECT_DOUBLE_EQ(back.normalised(10), 0);
}

// Along an edge seen in a side view: the ray from the eye through the screen point at distance
// d meets the edge from (xa, za) to (xb, zb); its depth there, found by intersecting the two lines,
// is depthAlongImage of the fraction of the way along the edge's image. For an edge from depth 1
// to 10, halfway along its image is at 20/11, not 5.5.
TEST(Depth, DepthAlongAnEdgesImageIsHarmonic)
{
    const double d = 1, xa = -0.5, za = 1, xb = 5, zb = 10;
    const double sa = d * xa / za, sb = d * xb / zb;
    for (int i = 0; i <= 10; ++i) {
        const double s = i / 10.0, xs = sa + s * (sb - sa);
        // The ray x = xs·z/d and the edge x = xa + t (xb − xa), z = za + t (zb − za).
        const double t = (xs * za / d - xa) / ((xb - xa) - xs * (zb - za) / d);
        const double z = za + t * (zb - za);
        EXPECT_NEAR(depthAlongImage(za, zb, s), z, 1e-12) << s;
        // And Z′ of that point is s itself: Z′ is linear along the image.
        EXPECT_NEAR((DepthMap{za, zb}.normalised(z)), s, 1e-12) << s;
    }
    EXPECT_NEAR(depthAlongImage(1, 10, 0.5), 20.0 / 11, 1e-15);
}

} // namespace cg
