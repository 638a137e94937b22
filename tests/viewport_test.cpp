// L03: window → viewport (§2.1.4.2), the y flip (§2.1.4.3) and the Screen Coordinate Factor,
// against mappings worked by hand.
#include "transforms/viewport.hpp"

#include <gtest/gtest.h>
#include <random>

namespace cg {

TEST(Viewport, DefaultMappingByHand)
{
    // Window [0, 0]–[10, 8] to viewport [40, 40]–[600, 440]: S1 = 560/10 = 56, S2 = 400/8 = 50.
    const auto m = viewportFromWindow({0, 0, 10, 8}, {40, 40, 600, 440});
    ASSERT_TRUE(m);
    EXPECT_DOUBLE_EQ(m->S1, 56);
    EXPECT_DOUBLE_EQ(m->S2, 50);
    const Vec2 c = apply(Vec2{5, 4}, m->W);
    EXPECT_DOUBLE_EQ(c.x, 320);
    EXPECT_DOUBLE_EQ(c.y, 240);
    EXPECT_EQ(m->W, (Mat3{{56, 0, 0, 0, 50, 0, 40, 40, 1}}));
}

TEST(Viewport, WindowNotAtTheOrigin)
{
    // [−5, 2]–[5, 6] to [0, 0]–[100, 200]: S1 = 10, S2 = 50; bottom row (0 + 50, 0 − 100).
    const auto m = viewportFromWindow({-5, 2, 5, 6}, {0, 0, 100, 200});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->Tw, (Mat3{{1, 0, 0, 0, 1, 0, 5, -2, 1}}));
    EXPECT_EQ(m->S, (Mat3{{10, 0, 0, 0, 50, 0, 0, 0, 1}}));
    EXPECT_EQ(m->W, (Mat3{{10, 0, 0, 0, 50, 0, 50, -100, 1}}));
    const Vec2 p = apply(Vec2{0, 4}, m->W);
    EXPECT_DOUBLE_EQ(p.x, 50);
    EXPECT_DOUBLE_EQ(p.y, 100);
}

TEST(Viewport, CornersGoToCorners)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-100, 100), size(0.5, 50);
    for (int i = 0; i < 300; ++i) {
        const double wx = u(rng), wy = u(rng), vx = u(rng), vy = u(rng);
        const Rect w{wx, wy, wx + size(rng), wy + size(rng)}, v{vx, vy, vx + size(rng), vy + size(rng)};
        const auto m = viewportFromWindow(w, v);
        ASSERT_TRUE(m);
        const Vec2 lo = apply(Vec2{w.xmin, w.ymin}, m->W), hi = apply(Vec2{w.xmax, w.ymax}, m->W);
        EXPECT_NEAR(lo.x, v.xmin, 1e-9);
        EXPECT_NEAR(lo.y, v.ymin, 1e-9);
        EXPECT_NEAR(hi.x, v.xmax, 1e-9);
        EXPECT_NEAR(hi.y, v.ymax, 1e-9);
    }
}

TEST(Viewport, WindowWithoutExtentIsRefused)
{
    EXPECT_FALSE(viewportFromWindow({3, 0, 3, 8}, {0, 0, 100, 100}));
    EXPECT_FALSE(viewportFromWindow({0, 5, 10, 2}, {0, 0, 100, 100}));
    // Regression: 4.9e-324 wide once gave S1 = 100 / 4.9e-324 = ∞.
    EXPECT_FALSE(viewportFromWindow({0, 0, 4.9e-324, 8}, {0, 0, 100, 100}));
    EXPECT_FALSE(viewportFromWindow({0, 0, 10, 8}, {0, 0, 100, 1e-10}));
    // 1e-9 of the coordinates' size: near 1000, a width of 1e-6 is the least.
    EXPECT_FALSE(viewportFromWindow({1000, 0, 1000 + 0.9e-6, 8}, {0, 0, 100, 100}));
    EXPECT_TRUE(viewportFromWindow({1000, 0, 1000 + 1.1e-6, 8}, {0, 0, 100, 100}));
}

TEST(Viewport, ZoomingInEndsAtTheSmallestWindow)
{
    // Each zoom keeps the middle fifth of the viewport: the window shrinks fivefold, to
    // 0.2^12 = 4.1e-9 in twelve zooms; the thirteenth would be 8.2e-10 wide, below 1e-9.
    const Rect v{0, 0, 100, 100};
    Rect w{0, 0, 1, 1};
    int zooms = 0;
    while (const auto next = windowFromViewportRect(w, v, {40, 40, 60, 60})) {
        w = *next;
        ++zooms;
        ASSERT_LT(zooms, 20);
    }
    EXPECT_EQ(zooms, 12);
    EXPECT_NEAR(w.width(), 4.096e-9, 1e-15); // coordinates near 0.5 round at 1e-16
}

TEST(Viewport, FlipAndOriginByHand)
{
    // xs = xv + L, ys = −yv + M with L = 0, M = 480: (100, 40) → (100, 440).
    const Vec2 s = apply(Vec2{100, 40}, flipY() * Mat3{{1, 0, 0, 0, 1, 0, 0, 480, 1}});
    EXPECT_DOUBLE_EQ(s.x, 100);
    EXPECT_DOUBLE_EQ(s.y, 440);
}

TEST(Viewport, ScreenCoordinateFactorOfEachDisplay)
{
    // SCF = (V/Nv)/(H/Nh) on a 4:3 tube, and on a 16:9 screen of square dots.
    std::map<std::string, double> want = {{"cga", (3.0 / 200) / (4.0 / 640)},      // 2.4
                                          {"hercules", (3.0 / 348) / (4.0 / 720)}, // 1.5517…
                                          {"digiimage", 0.75},
                                          {"square", 1.0}};
    ASSERT_EQ(displays().size(), 4u);
    for (const Display& d : displays()) EXPECT_NEAR(screenCoordinateFactor(d), want.at(d.id), 1e-12) << d.id;
    EXPECT_NEAR(screenCoordinateFactor(displays()[0]), 2.4, 1e-12);
}

} // namespace cg
