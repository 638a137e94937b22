// Image space: the z-buffer frame against the ray-cast reference, on two squares worked by hand
// and on seeded random scenes (they may differ only on pixels whose centre lies on an edge).
#include "algorithms/image_space.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace cg {

namespace {

Face square(double x0, double x1, double z) { return {{{x0, x0, z}, {x1, x0, z}, {x1, x1, z}, {x0, x1, z}}}; }

} // namespace

TEST(ImageSpace, PixelCentresByHand)
{
    // 4 × 4 pixels over −1 ≤ x ≤ 1: steps of 0.5, centres at ±0.25 and ±0.75.
    const FrameSpec f{4, 4, 1, 2};
    EXPECT_EQ(f.pixelCentre(0, 0), (Vec2{-0.75, 0.75}));
    EXPECT_EQ(f.pixelCentre(3, 3), (Vec2{0.75, -0.75}));
}

TEST(ImageSpace, TwoSquaresByHand)
{
    // At d = 2: the far square (Ze = 8, x, y in [0, 4]) covers screen [0, 1]², the near one (Ze = 4,
    // x, y in [−1, 1]) covers [−0.5, 0.5]². Rows from the top: y = 0.75, 0.25, −0.25, −0.75.
    const std::vector<Face> faces = {square(0, 4, 8), square(-1, 1, 4)};
    const FrameSpec f{4, 4, 1, 2};
    const FaceFrame want = {-1, -1, 0,  0,  //
                            -1, 1,  1,  0,  //
                            -1, 1,  1,  -1, //
                            -1, -1, -1, -1};
    EXPECT_EQ(raycastFrame(faces, f), want);
    EXPECT_EQ(zbufferFrame(faces, f), want);
}

TEST(ImageSpace, TheBufferAndOneFacesTestByHand)
{
    // The same two squares: the near one at Ze = 4 covers the screen's centre, the far one (Ze = 8)
    // its top right pixel; the buffer keeps 1/Ze, 0 where no face is.
    const std::vector<Face> faces = {square(0, 4, 8), square(-1, 1, 4)};
    const FrameSpec f{4, 4, 1, 2};
    std::vector<double> inverse;
    zbufferFrame(faces, f, &inverse);
    ASSERT_EQ(inverse.size(), 16u);
    EXPECT_DOUBLE_EQ(inverse[3], 1.0 / 8);
    EXPECT_DOUBLE_EQ(inverse[5], 1.0 / 4);
    EXPECT_EQ(inverse[0], 0);
    EXPECT_DOUBLE_EQ(inverseDepthAt(faces[1], {0.25, 0.25}, 2).value(), 1.0 / 4);
    EXPECT_DOUBLE_EQ(inverseDepthAt(faces[0], {0.25, 0.25}, 2).value(), 1.0 / 8);
    EXPECT_FALSE(inverseDepthAt(faces[1], {0.75, 0.75}, 2));
}

TEST(ImageSpace, SeededScenesAgreeWithTheReference)
{
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> xy(-3, 3), z(3, 12), tilt(-0.6, 0.6), size(0.5, 2.5);
    const FrameSpec f{96, 72, 1, 2};
    std::size_t differ = 0, total = 0, covered = 0;
    for (int scene = 0; scene < 10; ++scene) {
        std::vector<Face> faces;
        for (int k = 0; k < 12; ++k) {
            // A tilted quad about a random centre: flat and convex by construction.
            const Vec3 c{xy(rng), xy(rng), z(rng)}, u{size(rng), 0, tilt(rng)}, v{0, size(rng), tilt(rng)};
            faces.push_back(Face{{c - u - v, c + u - v, c + u + v, c - u + v}});
        }
        const FaceFrame zb = zbufferFrame(faces, f), rc = raycastFrame(faces, f);
        for (std::size_t i = 0; i < zb.size(); ++i) differ += zb[i] != rc[i], covered += rc[i] >= 0;
        total += zb.size();
    }
    // Seen here: none of 69,120 pixels differ; a centre exactly on an edge might.
    EXPECT_LE(differ, total / 10000);
    EXPECT_GT(covered, total / 3); // the scenes fill the frame well
}

} // namespace cg
