// L04: spherical ↔ rectangular coordinates (§2.2, fig 2.8) and each 4×4 matrix of §2.2.1
// against a case worked by hand.
#include "transforms/spherical.hpp"
#include "transforms/transform3d.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace cg {

namespace {
void expectNear(Vec3 a, Vec3 b, double tol = 1e-12)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}
} // namespace

TEST(Spherical, HandWorkedPoints)
{
    expectNear(toRectangular({2, 90, 90}), {0, 2, 0});
    expectNear(toRectangular({2, 0, 90}), {2, 0, 0});
    expectNear(toRectangular({3, 123, 0}), {0, 0, 3}); // the north pole, whatever θ
    expectNear(toRectangular({3, 0, 180}), {0, 0, -3});
    // D = 6, θ = 60°, φ = 30°: (6·½·½, 6·½·√3/2, 6·√3/2).
    expectNear(toRectangular({6, 60, 30}), {1.5, 1.5 * std::sqrt(3.0), 3 * std::sqrt(3.0)});
}

TEST(Spherical, RoundTripsIncludingThePoles)
{
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> d(0.1, 50), th(-179.9, 179.9), ph(0.01, 179.99);
    for (int i = 0; i < 2000; ++i) {
        const Spherical s{d(rng), th(rng), ph(rng)};
        const SphericalResult back = toSpherical(toRectangular(s));
        ASSERT_TRUE(back.thetaDefined && back.phiDefined);
        EXPECT_NEAR(back.s.D, s.D, 1e-12 * s.D);
        EXPECT_NEAR(back.s.thetaDeg, s.thetaDeg, 1e-9);
        EXPECT_NEAR(back.s.phiDeg, s.phiDeg, 1e-9);
    }
    // At the poles θ is not determined: said so, and D and φ still right.
    for (double phi : {0.0, 180.0}) {
        const SphericalResult r = toSpherical(toRectangular({5, 77, phi}));
        EXPECT_FALSE(r.thetaDefined);
        EXPECT_TRUE(r.phiDefined);
        EXPECT_NEAR(r.s.D, 5, 1e-12);
        EXPECT_NEAR(r.s.phiDeg, phi, 1e-12);
    }
    const SphericalResult o = toSpherical({0, 0, 0});
    EXPECT_FALSE(o.phiDefined);
    EXPECT_EQ(o.s.D, 0);
}

TEST(Transform3d, TranslationAndScaling)
{
    expectNear(apply(Vec3{1, 2, 3}, translate3(2, 3, 1)), {3, 5, 4});
    EXPECT_EQ(translate3(2, 3, 1)(3, 2), 1);
    expectNear(apply(Vec3{4, 3, 2}, scale3(1.5, 1, 0.5)), {6, 3, 1});
}

TEST(Transform3d, ReflectionsInThePlanes)
{
    expectNear(apply(Vec3{1, 2, 3}, reflectXY()), {1, 2, -3});
    expectNear(apply(Vec3{1, 2, 3}, reflectYZ()), {-1, 2, 3});
    expectNear(apply(Vec3{1, 2, 3}, reflectXZ()), {1, -2, 3});
    EXPECT_DOUBLE_EQ(determinant(reflectXY()), -1);
}

TEST(Transform3d, RotationsAboutEachAxisByHand)
{
    // 90° about Z takes X to Y; about X, Y to Z; about Y, Z to X (the cyclic order).
    expectNear(apply(Vec3{4, 0, 0}, rotateZ(90)), {0, 4, 0});
    expectNear(apply(Vec3{0, 3, 0}, rotateX(90)), {0, 0, 3});
    expectNear(apply(Vec3{0, 0, 2}, rotateY(90)), {2, 0, 0});
    expectNear(apply(Vec3{1, 0, 0}, rotateY(90)), {0, 0, -1});
    // 30° about Z: (1, 0, 5) → (cos30, sin30, 5).
    expectNear(apply(Vec3{1, 0, 5}, rotateZ(30)), {std::sqrt(3.0) / 2, 0.5, 5}, 1e-15);
    EXPECT_EQ(rotateZ(90), (Mat4{{0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}));
    EXPECT_EQ(rotateY(90), (Mat4{{0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1}}));
}

TEST(Transform3d, SequenceIsOneMatrix)
{
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int i = 0; i < 200; ++i) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        const double a = u(rng) * 36;
        const Mat4 Rz = rotateZ(a), Rx = rotateX(a), Tt = translate3(u(rng), u(rng), u(rng));
        expectNear(apply(p, Rz * Rx * Tt), apply(apply(apply(p, Rz), Rx), Tt), 1e-10);
    }
    EXPECT_DOUBLE_EQ(determinant(scale3(2, 3, 4)), 24);
}

} // namespace cg
