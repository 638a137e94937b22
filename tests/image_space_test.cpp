// Image space: the z-buffer frame against the ray-cast reference, on two squares worked by hand
// and on seeded random scenes (they may differ only on pixels whose centre lies on an edge).
#include "algorithms/image_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace cg {

namespace {

Face square(double x0, double x1, double z) { return {{{x0, x0, z}, {x1, x0, z}, {x1, x1, z}, {x0, x1, z}}}; }

Face rectangle(double x0, double y0, double x1, double y1, double z)
{
    return {{{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}}};
}

// The z-buffer by its definition: every face's own test at every pixel centre, the largest 1/Ze
// winning and ties keeping the earlier face. The frame and the buffer must be these to the bit.
void expectTheOneFaceTestAtEveryPixel(const std::vector<Face>& faces, const FrameSpec& f)
{
    std::vector<double> inverse;
    const FaceFrame frame = zbufferFrame(faces, f, &inverse);
    ASSERT_EQ(frame.size(), static_cast<std::size_t>(f.width) * f.height);
    ASSERT_EQ(inverse.size(), frame.size());
    int mismatches = 0;
    for (int r = 0; r < f.height; ++r)
        for (int c = 0; c < f.width; ++c) {
            int want = -1;
            double nearest = 0;
            for (std::size_t i = 0; i < faces.size(); ++i)
                if (const auto inv = inverseDepthAt(faces[i], f.pixelCentre(c, r), f.d); inv && *inv > nearest)
                    nearest = *inv, want = static_cast<int>(i);
            const std::size_t k = static_cast<std::size_t>(r) * f.width + c;
            if (frame[k] != want || inverse[k] != nearest) {
                if (++mismatches <= 5)
                    ADD_FAILURE() << "pixel (" << c << ", " << r << "): face " << frame[k] << " at " << inverse[k]
                                  << ", want " << want << " at " << nearest;
            }
        }
    EXPECT_EQ(mismatches, 0);
}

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

TEST(ImageSpace, ACentreOnAnEdgeIsInsideAndASharedEdgeGoesToTheEarlierFace)
{
    // 4 × 4 pixels at d = 1, Ze = 1: centres at ±0.25, ±0.75. The left face's right edge and the
    // right face's left edge both run through the centres of column 2 (x = 0.25) at the same
    // depth: the earlier face keeps them. Their top and bottom edges run through rows 0 and 3.
    const std::vector<Face> faces = {rectangle(-0.75, -0.75, 0.25, 0.75, 1), rectangle(0.25, -0.75, 0.75, 0.75, 1)};
    const FrameSpec f{4, 4, 1, 1};
    const FaceFrame want = {0, 0, 0, 1, //
                            0, 0, 0, 1, //
                            0, 0, 0, 1, //
                            0, 0, 0, 1};
    EXPECT_EQ(zbufferFrame(faces, f), want);
    // The other order: the face listed first keeps the shared column.
    const std::vector<Face> swapped = {faces[1], faces[0]};
    const FaceFrame wantSwapped = {1, 1, 0, 0, //
                                   1, 1, 0, 0, //
                                   1, 1, 0, 0, //
                                   1, 1, 0, 0};
    EXPECT_EQ(zbufferFrame(swapped, f), wantSwapped);
    expectTheOneFaceTestAtEveryPixel(faces, f);
}

TEST(ImageSpace, TheFrameIsEachFacesOwnTestAtEveryPixel)
{
    const FrameSpec f{40, 30, 1, 2};
    // A frame's centres: x = −1 + (c + ½)/20, y = (15 − (r + ½))/20; at Ze = d they are the face's own.
    const double h = 1.0 / 40;
    const std::vector<std::vector<Face>> scenes = {
        // Edges through rows and columns of centres, a diagonal through centres, a face partly off
        // each side of the frame.
        {rectangle(-1 + 5 * h, -0.5 + h, 0.5 + 3 * h, 0.25 + h, 2),
         Face{{{-1 + h, -0.7 + h, 2}, {0.5 + h, -0.7 + h, 2}, {-1 + h, 0.7 + h, 2}}}, rectangle(-3, -0.2, -0.6, 0.1, 3),
         rectangle(0.8, -0.1, 4, 0.2, 3), rectangle(-0.2, 0.6, 0.1, 5, 3), rectangle(-0.3, -6, 0.3, -0.5, 3)},
        // A face seen edge-on (its plane through the eye), one whose box misses the frame, and one
        // too small to hold a centre.
        {Face{{{0, -1, 2}, {0, 1, 2}, {0, 1, 4}, {0, -1, 4}}}, rectangle(5, 5, 6, 6, 2),
         rectangle(0.001, 0.001, 0.002, 0.002, 2)},
        // A huge face, 10¹¹ pixels past the frame on every side (more than an int counts), and a
        // tilted one through it.
        {Face{{{-1e12, -1e12, 2}, {1e12, -1e12, 2}, {1e12, 1e12, 2}, {-1e12, 1e12, 2}}},
         Face{{{-1, -1, 1}, {1, -1, 3}, {1, 1, 3}, {-1, 1, 1}}}},
    };
    for (const auto& faces : scenes) expectTheOneFaceTestAtEveryPixel(faces, f);
    // A 100-gon about the line of sight.
    Face round;
    for (int k = 0; k < 100; ++k) {
        const double a = 2 * 3.141592653589793 * k / 100;
        round.vertices.push_back({std::cos(a), std::sin(a), 3 + 0.5 * std::cos(a)});
    }
    expectTheOneFaceTestAtEveryPixel({round}, f);
}

TEST(ImageSpace, SeededScenesAreEachFacesOwnTestAtEveryPixel)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> xy(-4, 4), z(3, 12), tilt(-0.9, 0.9), size(0.05, 3);
    for (int scene = 0; scene < 20; ++scene) {
        std::vector<Face> faces;
        for (int k = 0; k < 15; ++k) {
            const Vec3 c{xy(rng), xy(rng), z(rng)}, u{size(rng), size(rng) * tilt(rng), tilt(rng)},
                v{size(rng) * tilt(rng), size(rng), tilt(rng)};
            faces.push_back(k % 3 ? Face{{c - u - v, c + u - v, c + u + v, c - u + v}} : Face{{c - u, c + u, c + v}});
        }
        expectTheOneFaceTestAtEveryPixel(faces, {57, 43, 1.5, 2});
    }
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
