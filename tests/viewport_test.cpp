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

TEST(Viewport, LessonDefaultsByHand)
{
    // L03's defaults: window (−1, −1)–(11, 9), viewport (20, 40)–(620, 440).
    // S1 = (620 − 20)/(11 − (−1)) = 600/12 = 50, S2 = (440 − 40)/(9 − (−1)) = 400/10 = 40;
    // Tw = translate(1, 1); W's bottom row (20 − 50·(−1), 40 − 40·(−1)) = (70, 80).
    const Rect w{-1, -1, 11, 9}, v{20, 40, 620, 440};
    const auto m = viewportFromWindow(w, v);
    ASSERT_TRUE(m);
    EXPECT_DOUBLE_EQ(m->S1, 50);
    EXPECT_DOUBLE_EQ(m->S2, 40);
    EXPECT_EQ(m->Tw, (Mat3{{1, 0, 0, 0, 1, 0, 1, 1, 1}}));
    EXPECT_EQ(m->W, (Mat3{{50, 0, 0, 0, 40, 0, 70, 80, 1}}));
    // The house's base corner (1, 1): (50·2 + 20, 40·2 + 40) = (120, 120); on the IBM PC screen
    // with L = 0, M = 480: (120, 480 − 120) = (120, 360). Ws's bottom row (70 + 0, 480 − 80).
    const Mat3 Ws = m->W * flipY() * Mat3{{1, 0, 0, 0, 1, 0, 0, 480, 1}};
    EXPECT_EQ(apply(Vec2{1, 1}, m->W), (Vec2{120, 120}));
    EXPECT_EQ(apply(Vec2{1, 1}, Ws), (Vec2{120, 360}));
    EXPECT_EQ(Ws, (Mat3{{50, 0, 0, 0, -40, 0, 70, 400, 1}}));
    // The zoom window (4, 3.5)–(10, 7.5): S1 = 600/6 = S2 = 400/4 = 100, bottom row (20 − 400, 40 − 350).
    const auto z = viewportFromWindow({4, 3.5, 10, 7.5}, v);
    ASSERT_TRUE(z);
    EXPECT_EQ(z->W, (Mat3{{100, 0, 0, 0, 100, 0, -380, -310, 1}}));
}

TEST(Viewport, TheThesisLettersAsPrintedAndCorrected)
{
    // §2.1.4.2 names the picture's bounds Xmin…Xmax (our window) and the screen's Xwmin…Xwmax
    // (our viewport). As printed, S1 = (Xwmax − Xwmin)/(Xwmax − Xwmin) = 1 and the first translate
    // is by the screen's −Xwmin: the chain translate(−20, −40)·I·translate(20, 40) moves nothing.
    const Rect picture{-1, -1, 11, 9}, screen{20, 40, 620, 440};
    const Mat3 printed = Mat3{{1, 0, 0, 0, 1, 0, -screen.xmin, -screen.ymin, 1}} *
                         Mat3{{(screen.xmax - screen.xmin) / (screen.xmax - screen.xmin), 0, 0, 0,
                               (screen.ymax - screen.ymin) / (screen.ymax - screen.ymin), 0, 0, 0, 1}} *
                         Mat3{{1, 0, 0, 0, 1, 0, screen.xmin, screen.ymin, 1}};
    EXPECT_EQ(apply(Vec2{11, 9}, printed), (Vec2{11, 9}));
    // Corrected, in the thesis's letters: [S1(X − Xmin) + Xwmin, S2(Y − Ymin) + Ywmin] with
    // S1 = (Xwmax − Xwmin)/(Xmax − Xmin): the final +Xwmin and the numerator stay as printed.
    const double S1 = (screen.xmax - screen.xmin) / (picture.xmax - picture.xmin),
                 S2 = (screen.ymax - screen.ymin) / (picture.ymax - picture.ymin);
    const auto m = viewportFromWindow(picture, screen);
    ASSERT_TRUE(m);
    for (Vec2 p : {Vec2{-1, -1}, Vec2{11, 9}, Vec2{3.5, 6.5}, Vec2{8.2, 7.4}}) {
        const Vec2 q = apply(p, m->W);
        EXPECT_NEAR(q.x, S1 * (p.x - picture.xmin) + screen.xmin, 1e-12);
        EXPECT_NEAR(q.y, S2 * (p.y - picture.ymin) + screen.ymin, 1e-12);
    }
}

TEST(Viewport, OneFactorCentredByHand)
{
    // s = min(50, 40) = 40; the picture 40·12 = 480 wide in 600: 60 spare on each side, so
    // (Xc, Yc) = (20 + 60, 40 + 0) = (80, 40); Wu's bottom row (80 − 40·(−1), 40 − 40·(−1)) = (120, 80).
    const auto u = uniformViewportFromWindow({-1, -1, 11, 9}, {20, 40, 620, 440});
    EXPECT_DOUBLE_EQ(u.s, 40);
    EXPECT_EQ(u.corner, (Vec2{80, 40}));
    EXPECT_EQ(u.Su, (Mat3{{40, 0, 0, 0, 40, 0, 0, 0, 1}}));
    EXPECT_EQ(u.Tvu, (Mat3{{1, 0, 0, 0, 1, 0, 80, 40, 1}}));
    EXPECT_EQ(u.Wu, (Mat3{{40, 0, 0, 0, 40, 0, 120, 80, 1}}));
    // The sun, radius 1 about (8.2, 6.4), stays a circle of radius s: its top (8.2, 7.4) at (448, 376).
    const Vec2 top = apply(Vec2{8.2, 7.4}, u.Wu);
    EXPECT_NEAR(top.x, 40 * 8.2 + 120, 1e-9);
    EXPECT_NEAR(top.y, 40 * 7.4 + 80, 1e-9);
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
