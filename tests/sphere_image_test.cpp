// The exact shaded sphere: its centre pixel and its outline worked by hand, and every pixel
// against a ray traced again in world coordinates, written here apart from the engine's.
#include "algorithms/sphere_image.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cg {

namespace {

// The eye on the Z axis at (0, 0, 5), looking at the origin: θ = −90°, φ = 0 give Xe = X,
// Ye = Y, Ze = 5 − Z (L06).
ViewingTransform onTheZAxis() { return eyeFromWorld(-90, 0, 5); }

} // namespace

// Light at the eye, the centre pixel of an odd frame straight at the sphere's nearest point
// (0, 0, 1): every cosine 1, r = 4, I = Ia·ka + Ip·(kd + ks)/(r + k) = 0.2 + 10·0.9/5 = 2.
TEST(SphereImage, TheCentrePixelHeadOn)
{
    const LightCoefficients c{1, 0.2, 10, 0.6, 0.3, 10, 1};
    const FrameSpec frame{65, 65, 1.5, 5};
    const SphereImage im = exactSphereImage(onTheZAxis(), {0, 0, 5}, c, frame);
    const std::size_t centre = 32 * 65 + 32;
    ASSERT_TRUE(im.covered[centre]);
    EXPECT_NEAR(im.total[centre], 2.0, 1e-12);
    EXPECT_NEAR(im.specular[centre], 10 * 0.3 / 5, 1e-12);
    EXPECT_FALSE(im.covered[0]); // a corner misses
}

// The outline is a circle of radius d/√(D² − 1) = 5/√24 on the screen: the covered pixels count
// its area, within half its perimeter in pixels.
TEST(SphereImage, TheOutlineIsTheSilhouettesCircle)
{
    const FrameSpec frame{201, 201, 1.5, 5};
    const SphereImage im = exactSphereImage(onTheZAxis(), {0, 0, 5}, {}, frame);
    int covered = 0;
    for (bool b : im.covered) covered += b;
    const double pixel = 2 * frame.S / frame.width, r = 5 / std::sqrt(24.0), pi = std::acos(-1.0);
    EXPECT_NEAR(covered, pi * r * r / (pixel * pixel), pi * r / pixel);
}

// Every pixel's diffuse term against a ray from (0, 0, 5) along (x, y, −d) in world
// coordinates, the sphere met where |e + t·u| = 1, its normal the point itself.
TEST(SphereImage, EveryPixelAgreesWithARayTracedInTheWorld)
{
    const LightCoefficients c{0, 0, 7, 0.8, 0, 1, 0.5};
    const FrameSpec frame{41, 31, 1.2, 5};
    const Vec3 light{3, -2, 4}, eye{0, 0, 5};
    const SphereImage im = exactSphereImage(onTheZAxis(), light, c, frame);
    for (int row = 0; row < frame.height; ++row)
        for (int col = 0; col < frame.width; ++col) {
            const Vec2 s = frame.pixelCentre(col, row);
            const Vec3 u{s.x, s.y, -frame.d};
            const double a = dot(u, u), b = dot(u, eye), e = dot(eye, eye) - 1, disc = b * b - a * e;
            const std::size_t i = static_cast<std::size_t>(row * frame.width + col);
            ASSERT_EQ(im.covered[i], disc >= 0) << col << ", " << row;
            if (disc < 0) continue;
            const Vec3 p = eye + ((-b - std::sqrt(disc)) / a) * u, l = light - p;
            const double cosine = dot(l, p) / length(l), r = length(eye - p);
            const double want = cosine > 0 ? 7 * 0.8 * cosine / (r + 0.5) : 0;
            EXPECT_NEAR(im.diffuse[i], want, 1e-12) << col << ", " << row;
        }
}

// A ray that starts inside the sphere, or whose sphere is behind the eye, meets nothing.
TEST(SphereImage, NoImageFromInsideOrBehind)
{
    EXPECT_FALSE(rayMeetsSphere({0, 0}, 1, {0, 0, 0.5}, 1));
    EXPECT_FALSE(rayMeetsSphere({0, 0}, 1, {0, 0, -5}, 1));
    const auto p = rayMeetsSphere({0, 0}, 1, {0, 0, 5}, 1);
    ASSERT_TRUE(p);
    EXPECT_DOUBLE_EQ(p->z, 4);
}

} // namespace cg
