// L06 and L07: the viewing transform T = T1·T2·T3·T4 against its closed form (§2.2.3.2), its
// checks (eye to the origin, origin to (0, 0, D), det −1, an orthonormal 3×3), the central
// projection, points at and behind the eye, and the normalised depth (§2.2.4).
#include "transforms/viewing.hpp"

#include "core/angles.hpp"
#include "transforms/transform3d.hpp"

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
